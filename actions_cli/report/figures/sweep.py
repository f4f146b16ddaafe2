"""Figures of a 2DOF design-chart sweep (paper Figures 12, 14a, 14b and 15), house style (:mod:`.style`)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from actions_cli.mechanics.impact import hard_acceleration, hard_displacement
from actions_cli.mechanics.spectrum import hyperbola_acceleration
from actions_cli.report.figures.cache import kept
from actions_cli.report.figures.style import (
    CAPACITY,
    DEMAND,
    GREY,
    add_g_axis,
    new_figure,
    sequential_colours,
    set_limits,
    styled,
    to_svg,
)

if TYPE_CHECKING:
    from actions_cli.commands.impact.sweep import SweepData


@kept
def action_diagram(data: SweepData) -> str:
    """2DOF points (Δ, R/M) per Tm against the simplified generalised line (Figure 12)."""
    with styled():
        fig = new_figure()
        ax = fig.add_subplot()
        dmax = 1.15 * max(float(data.displacement.max()), float(data.generalised_displacement.max()))
        d = np.linspace(dmax / 300, dmax, 300)
        ax.plot(
            d * 1e3,
            hyperbola_acceleration(data.V, d),
            color=DEMAND,
            lw=1.2,
            ls=":",
            label=r"hard demand $A\Delta = V^2$",
        )
        amax = 0.0
        for colour, tm, dd, rr, gd, gf in zip(
            sequential_colours(len(data.Tm)),
            data.Tm,
            data.displacement,
            data.reaction,
            data.generalised_displacement,
            data.generalised_force,
            strict=True,
        ):
            ax.plot(gd * 1e3, gf / data.M, color=colour, lw=1.2)
            ax.plot(dd * 1e3, rr / data.M, "o", color=colour, ms=3.5, label=f"2DOF, Tm = {tm:.3g} s")
            dm = hard_displacement(data.V, tm)  # the radial line for Tm meets the hyperbola
            ax.plot([dm * 1e3], [hyperbola_acceleration(data.V, dm)], "o", mfc="white", mec=colour, ms=6)
            amax = max(amax, float((rr / data.M).max()), float((gf / data.M).max()))
        set_limits(ax, x=(0, dmax * 1e3), y=(0, 1.15 * amax))
        ax.set_xlabel("displacement Δ (mm)")
        ax.set_ylabel("acceleration A = F/M (m/s²)")
        add_g_axis(ax)
        ax.legend(loc="upper right", title="lines: generalised model; ○ Tm radial ∩ hyperbola", title_fontsize=7)
        return to_svg(fig)


@kept
def acceleration_spectrum(data: SweepData) -> str:
    """Acceleration demand R/M against the target period for each Tm (Figure 14a)."""
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        for colour, tm, rr, gf in zip(
            sequential_colours(len(data.Tm)), data.Tm, data.reaction, data.generalised_force, strict=True
        ):
            ax.plot(data.T, rr / data.M, color=colour, lw=1.6, label=f"2DOF, Tm = {tm:.3g} s")
            ax.plot(data.T, gf / data.M, color=colour, lw=0.9, ls="--")
        ax.plot(data.T, hard_acceleration(data.V, data.T), color=GREY, lw=0.9, ls=":", label="hard model 2πV/T")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("target natural period T (s)")
        ax.set_ylabel("acceleration demand (m/s²)")
        ax.legend(loc="lower left", title="dashed: generalised model", title_fontsize=7)
        return to_svg(fig)


@kept
def force_ratio(data: SweepData) -> str:
    """Peak reaction / peak contact force against T/Tm (Figure 14b)."""
    with styled():
        fig = new_figure(6.3, 3.4)
        ax = fig.add_subplot()
        for colour, tm, rr, cc in zip(
            sequential_colours(len(data.Tm)), data.Tm, data.reaction, data.contact, strict=True
        ):
            ax.plot(data.T / tm, rr / cc, "o-", color=colour, lw=1.0, ms=2.5, label=f"Tm = {tm:.3g} s")
        ax.set_xscale("log")
        ax.axvline(1.0, color=GREY, lw=0.8, ls="--")
        ax.set_xlabel("period ratio T / Tm")
        ax.set_ylabel("force ratio: reaction / contact force")
        ax.legend(loc="upper right")
        return to_svg(fig)


@kept
def displacement_spectrum(data: SweepData) -> str:
    """Peak target displacement against T for each Tm, with Δ = V·T/2π (Figure 15)."""
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        for colour, tm, dd in zip(sequential_colours(len(data.Tm)), data.Tm, data.displacement, strict=True):
            ax.plot(data.T, dd * 1e3, color=colour, lw=1.6, label=f"2DOF, Tm = {tm:.3g} s")
        ax.plot(
            data.T,
            hard_displacement(data.V, data.T) * 1e3,
            color=CAPACITY,
            lw=1.0,
            ls="--",
            label="hard benchmark Δ = V·T/2π",
        )
        ax.set_xlabel("target natural period T (s)")
        ax.set_ylabel("displacement demand (mm)")
        set_limits(ax, x=(0, float(data.T.max())))
        ax.set_ylim(0, None)
        ax.legend(loc="upper left")
        return to_svg(fig)
