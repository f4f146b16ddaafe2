"""Figures of the impact sheet (paper Sections 4–5): the acceleration–displacement action
diagram (Figures 8 and 13) and the time history of the 2DOF model (Figures 10–11).

The demand curve (:func:`demand_curve`) is shared by the pier and seismic action diagrams,
the time history by the pier sheet. House style from :mod:`.style`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from actions_cli.mechanics.impact import capacity_acceleration, hard_acceleration, hard_displacement, inertia_force
from actions_cli.mechanics.spectrum import hyperbola_acceleration
from actions_cli.report.figures.cache import kept
from actions_cli.report.figures.style import (
    CAPACITY,
    DEMAND,
    GREY,
    SOFT,
    add_g_axis,
    callout,
    label_point,
    new_figure,
    set_limits,
    styled,
    to_svg,
)


def demand_curve(
    ax,
    V: float,
    dmax_mm: float,
    Tm: float | None,
    label: str | None = None,
    color: str = DEMAND,
    dmin_mm: float | None = None,
) -> None:
    """The demand hyperbola A·Δ = V² (Eq. 3), capped flat at 2πV/Tm for a soft projectile.

    Drawn from ``dmin_mm`` (geometrically spaced, for logarithmic axes) or from dmax/400.
    """
    if dmin_mm is None:
        d = np.linspace(dmax_mm / 400, dmax_mm, 400) / 1e3
    else:
        d = np.geomspace(dmin_mm, dmax_mm, 400) / 1e3
    a = hyperbola_acceleration(V, d)
    if Tm is not None:
        a_cap = hard_acceleration(V, Tm)  # the radial line for Tm meets the hyperbola
        ax.plot(d * 1e3, a, ls=":", lw=1.0, color=color, alpha=0.6)
        ax.plot(
            d * 1e3,
            np.minimum(a, a_cap),
            color=color,
            lw=1.8,
            label=label or rf"demand, capped at $2\pi V/T_m$ = {a_cap:.3g} m/s²",
        )
        dm = hard_displacement(V, Tm)
        rad = np.array([0 if dmin_mm is None else dmin_mm / 1e3, min(dm * 1.6, dmax_mm / 1e3)])
        ax.plot(
            rad * 1e3,
            capacity_acceleration(Tm, rad),
            ls="--",
            lw=1.0,
            color=SOFT,
            label=rf"radial line for $T_m$ = {Tm:.3g} s",
        )
    else:
        ax.plot(d * 1e3, a, color=color, lw=1.8, label=label or rf"demand $A\Delta = V^2$, V = {V:.3g} m/s")


@dataclass(frozen=True)
class ActionDiagramData:
    """What the impact action diagram draws (paper Figures 8 and 13), in SI units.

    Points are (Δ [m], A [m/s²]), A = F/M the target's acceleration.
    """

    V: float
    """Target velocity after the impact (Eq. 4a), m/s: the demand hyperbola A·Δ = V²."""
    T: float
    """Target natural period, s: the capacity line A = (2π/T)²Δ."""
    Tm: float | None
    """Projectile period (Eq. 5), s, whose radial line caps the demand; None for a hard projectile."""
    M: float
    """Target effective mass, kg (labels the design force F = M·A)."""
    design: tuple[float, float]
    """The design point."""
    hard: tuple[float, float]
    """The hard-projectile point (Section 4), labelled where it differs from the design point."""
    capacity: Sequence[tuple[float, float]] | None = None
    """A non-linear target's backbone as (Δ, F/M) points, or None."""
    nonlinear: tuple[float, float] | None = None
    """Where the backbone meets the demand hyperbola (Figure 8b), or None."""
    energy_displacement: float | None = None
    """Displacement (m) at which the area under the backbone equals ½MV², or None."""
    extra_points: Sequence[tuple[float, float, str]] = ()
    """Further markers (Δ, A, legend label), for example the 2DOF peak reaction."""


@kept
def impact_action_diagram(data: ActionDiagramData) -> str:
    """Action diagram of an impact case (paper Figures 8 and 13), as SVG text."""
    V, T, Tm, M, design, hard = data.V, data.T, data.Tm, data.M, data.design, data.hard
    capacity, nonlinear, energy_displacement = data.capacity, data.nonlinear, data.energy_displacement
    extra_points = data.extra_points
    with styled():
        fig = new_figure()
        ax = fig.add_subplot()
        xs = [design[0], hard[0]] + ([p[0] for p in capacity] if capacity else [])
        xs += [p[0] for p in extra_points]
        dmax = 1.5 * max(xs) * 1e3
        ys = [design[1], hard[1]] + [p[1] for p in extra_points]
        if Tm is not None:  # show where the radial line for Tm meets the hyperbola (Figure 13)
            xs.append(hard_displacement(V, Tm))
            ys.append(hard_acceleration(V, Tm) / 1.3)
        amax = 1.5 * max(ys)
        set_limits(ax, x=(0, dmax), y=(0, amax))  # before drawing: no arithmetic on infinite limits
        demand_curve(ax, V, dmax, Tm)
        d = np.array([0.0, dmax / 1e3])
        ax.plot(d * 1e3, capacity_acceleration(T, d), color=CAPACITY, lw=1.4, label=rf"capacity line, T = {T:.3g} s")
        if capacity:
            cd, ca = zip(*capacity, strict=True)
            ax.plot(np.array(cd) * 1e3, ca, color=CAPACITY, lw=1.6, ls="-.", marker=".", label="capacity backbone F/M")
        F = inertia_force(M, design[1])
        label_point(ax, design[0] * 1e3, design[1], f"F = {F / 1e3:.3g} kN\nΔ = {design[0] * 1e3:.3g} mm", DEMAND)
        if abs(hard[1] - design[1]) > 1e-9 * max(1.0, hard[1]):
            label_point(ax, hard[0] * 1e3, hard[1], f"hard model\nF = {inertia_force(M, hard[1]) / 1e3:.3g} kN", GREY)
        if nonlinear:
            label_point(
                ax,
                nonlinear[0] * 1e3,
                nonlinear[1],
                f"backbone ∩ demand\nΔ = {nonlinear[0] * 1e3:.3g} mm",
                CAPACITY,
                dx=8,
                dy=-22,
            )
        if energy_displacement:
            ax.axvline(
                energy_displacement * 1e3,
                color=CAPACITY,
                ls=":",
                lw=1.0,
                label=f"energy balance Δ = {energy_displacement * 1e3:.3g} mm",
            )
        for x, y, text in extra_points:
            ax.plot([x * 1e3], [y], "D", color=SOFT, ms=5, zorder=6, label=text)
        ax.set_xlabel("displacement Δ (mm)")
        ax.set_ylabel("acceleration A = F/M (m/s²)")
        add_g_axis(ax)
        ax.legend(loc="upper right")
        return to_svg(fig)


@dataclass(frozen=True, eq=False)
class TimeHistoryData:
    """What the time-history figure draws (paper Figures 10–11), in SI units (s, N, m).

    Peaks are (time [s], force [N]) of the exact extremes, not of the sampled curves.
    """

    t: np.ndarray
    """Sample times, s (ascending from 0)."""
    contact_force: np.ndarray | None
    """Contact force at ``t``, N; None for a rigid contact (impulses: no contact force drawn)."""
    reaction_force: np.ndarray
    """Support reaction K·x + c·ẋ at ``t``, N (spring and dashpot)."""
    displacement: np.ndarray
    """Struck body's displacement at ``t``, m (right-hand axis)."""
    peak_reaction: tuple[float, float]
    """The largest support reaction."""
    peak_contact: tuple[float, float] | None = None
    """The largest contact force, or None."""
    rebound: tuple[float, float] | None = None
    """The largest reverse (negative) reaction; drawn only if negative."""
    body: str = "target"
    """Name of the struck body in the labels ("target", "pier")."""


def proportional_stiffness(reaction: np.ndarray, displacement: np.ndarray) -> float | None:
    """K where the reaction is K times the displacement at every sample (a linear spring), else None."""
    r, x = np.asarray(reaction, dtype=float), np.asarray(displacement, dtype=float)
    xx = float(x @ x)
    if xx <= 0.0:
        return None
    K = float(r @ x) / xx
    scale = float(np.max(np.abs(r)))
    return K if K > 0 and float(np.max(np.abs(r - K * x))) <= 1e-9 * scale else None


@kept
def time_history_figure(data: TimeHistoryData) -> str:
    """Contact and reaction force against time, the struck body's displacement on a second
    axis (paper Figures 10–11), as SVG text.

    For an undamped support the reaction K·x is the displacement scaled by K: it is drawn once,
    its right-hand axis reading the displacement x = R/K. The peak labels sit in separate
    corners of the plot (the earlier peak on the left), with leaders to their points.
    """
    t, contact_force, reaction_force, displacement = data.t, data.contact_force, data.reaction_force, data.displacement
    peak_reaction, peak_contact, rebound, body = data.peak_reaction, data.peak_contact, data.rebound, data.body
    K = proportional_stiffness(reaction_force, displacement)
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        t_ms = np.asarray(t, dtype=float) * 1e3
        reaction = np.asarray(reaction_force, dtype=float) / 1e3
        contact = reaction[:0] if contact_force is None else np.asarray(contact_force, dtype=float) / 1e3
        if contact_force is not None:
            ax.plot(t_ms, contact, color=DEMAND, lw=1.5, label="contact force")
        reaction_label = (
            "support reaction K·x + c·ẋ"
            if K is None
            else f"support reaction R = K·x (right axis: {body} displacement x)"
        )
        ax.plot(t_ms, reaction, color=CAPACITY, lw=1.5, label=reaction_label)
        tr, fr = peak_reaction
        peaks = [(tr, fr, f"peak reaction\n{fr / 1e3:.4g} kN at {tr * 1e3:.4g} ms", CAPACITY)]
        if peak_contact is not None:
            tc, fc = peak_contact
            peaks.append((tc, fc, f"peak contact\n{fc / 1e3:.4g} kN at {tc * 1e3:.4g} ms", DEMAND))
        peaks.sort(key=lambda p: p[0])
        for (tp, fp, text, color), corner in zip(peaks, ("upper left", "upper right"), strict=False):
            callout(ax, tp * 1e3, fp / 1e3, text, color, corner if len(peaks) > 1 else "upper right")
        if rebound is not None and rebound[1] < 0.0:
            tb, fb = rebound
            callout(
                ax,
                tb * 1e3,
                fb / 1e3,
                f"largest reverse reaction {fb / 1e3:.4g} kN at {tb * 1e3:.4g} ms",
                CAPACITY,
                "lower right",
            )
        lo = min(0.0, float(contact.min(initial=0.0)), float(reaction.min()))
        hi = max(float(contact.max(initial=0.0)), float(reaction.max()))
        set_limits(ax, x=(0, t_ms[-1]), y=(1.15 * lo - 0.25 * hi * (lo < 0), 1.45 * hi))
        ax.set_xlabel("time (ms)")
        ax.set_ylabel("force (kN)")
        if K is not None:  # one curve, two readings: R (kN) and x = R/K (mm)
            sec = ax.secondary_yaxis("right", functions=(lambda f: f * 1e6 / K, lambda x: x * K / 1e6))
            sec.set_ylabel(f"{body} displacement x = R/K (mm)")
        else:
            ax2 = ax.twinx()
            x_mm = np.asarray(displacement, dtype=float) * 1e3
            ax2.plot(t_ms, x_mm, color=SOFT, lw=1.0, ls="--", label=f"{body} displacement")
            x_lo, x_hi = min(0.0, float(x_mm.min())), max(float(x_mm.max()), 1e-9)
            set_limits(ax2, y=(1.15 * x_lo - 0.25 * x_hi * (x_lo < 0), 1.45 * x_hi))
            ax2.set_ylabel(f"{body} displacement (mm)")
            ax2.grid(False)
            ax2.spines["right"].set_visible(True)
        axes = [ax] + ([] if K is not None else [ax2])
        lines = [ln for a in axes for ln in a.get_lines() if not ln.get_label().startswith("_")]
        fig.legend(lines, [ln.get_label() for ln in lines], loc="outside lower center", ncols=3)
        return to_svg(fig)
