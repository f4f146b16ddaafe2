"""Figures of the pier-collision sheet, in the house style of :mod:`.style`.

- :func:`pier_action_diagram`: a sibling of :func:`.impact.impact_action_diagram` — it shares
  the demand curve and style helpers, but marks several models' forces on the capacity line,
  each with its own marker and legend entry, and leaves a hard-model point (reference only, not
  part of the design) out of the axes when it is beyond :data:`HARD_IN_VIEW` times the design
  models' forces, on linear and logarithmic axes alike, naming it in the legend as off scale
  and not plotted, instead of squashing the figure.
- the 2DOF time history is drawn by the shared :func:`.impact.time_history_figure`.
- :func:`design_chart`: design force against impact speed for several vehicle masses, code
  loads as horizontal lines, this case marked.

Inputs are SI floats/arrays; every function returns deterministic SVG text.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from actions_cli.mechanics.impact import capacity_acceleration, hard_acceleration, hard_displacement
from actions_cli.report.figures.impact import demand_curve
from actions_cli.report.figures.cache import kept
from actions_cli.report.figures.style import (
    CAPACITY,
    CODE_STYLES,
    CURVE_COLORS,
    CURVE_DASHES,
    DEMAND,
    EN_COLOR,
    GREY,
    SOFT,
    add_g_axis,
    label_point,
    literal,
    new_figure,
    set_limits,
    styled,
    to_svg,
)
from actions_cli.units import format_number

HARD_IN_VIEW = 3.0  # show the hard-model point only if it is within this multiple of the others
LOG_AXES_BEYOND = 5.0
"""Logarithmic axes when the demand's knee (the cap meeting the hyperbola) lies beyond this
multiple of a linear plot's width: the whole demand curve then stays within the axes."""


def kn(F: float) -> str:
    """A force in N as 'xxxx kN' (4 significant figures, no exponent for everyday values)."""
    return f"{format_number(F / 1e3, 4)} kN"


@dataclass(frozen=True)
class PierDiagramData:
    """What the pier action diagram draws, in SI units (m/s, s, kg, N/m, N).

    Each model's force F is drawn as the point (F/K, F/M) on the capacity line.
    """

    V: float
    """Pier velocity after the impact (Eq. 4a), m/s: the demand hyperbola A·Δ = V²."""
    T: float
    """Pier natural period, s: the capacity line A = (2π/T)²Δ."""
    Tm: float
    """Vehicle period (Eq. 5), s: the demand is capped at 2πV/Tm."""
    M: float
    """Pier effective mass, kg."""
    K: float
    """Pier stiffness at the impact point, N/m."""
    hard: float
    """Hard-model force (Section 4), N: reference only, left off the axes if far off scale."""
    generalised: float
    """Generalised-model force (Section 5), N."""
    en_annex_c: float
    """EN 1991-1-7 Annex C force, N."""
    th_reaction: float
    """2DOF peak support reaction, N."""
    governing: Literal["generalised", "en", "th"]
    """The model labelled as the design point."""


@kept
def pier_action_diagram(data: PierDiagramData) -> str:
    """Action diagram of a pier collision: demand (Eq. 3 capped at 2πV/Tm), capacity line
    A = (2π/T)²Δ, and each model's force F as the point (F/K, F/M) on the capacity line."""
    V, T, Tm, M, K, hard = data.V, data.T, data.Tm, data.M, data.K, data.hard
    generalised, en_annex_c, th_reaction, governing = (
        data.generalised,
        data.en_annex_c,
        data.th_reaction,
        data.governing,
    )
    points = {
        "generalised": ("generalised model (Section 5)", generalised, DEMAND, "o"),
        "en": ("EN 1991-1-7 Annex C", en_annex_c, EN_COLOR, "s"),
        "th": ("2DOF support reaction", th_reaction, SOFT, "D"),
    }
    with styled():
        fig = new_figure()
        ax = fig.add_subplot()
        f_max = max(p[1] for p in points.values())
        show_hard = hard <= HARD_IN_VIEW * f_max
        f_top = max(f_max, hard) if show_hard else f_max
        dmax = 1.5 * f_top / K * 1e3  # mm
        amax = 1.5 * f_top / M
        knee = hard_displacement(V, Tm) * 1e3  # mm: where the cap 2πV/Tm meets the hyperbola
        logarithmic = knee > LOG_AXES_BEYOND * dmax
        if logarithmic:  # the hyperbola is off a linear plot of the points: log–log axes show it all
            f_min = min(p[1] for p in points.values())
            dmin, dmax = 0.3 * f_min / K * 1e3, 3.0 * max(knee, f_top / K * 1e3)
            amin, amax = 0.3 * f_min / M, 3.0 * max(hard_acceleration(V, Tm), f_top / M)
            ax.set_xscale("log")
            ax.set_yscale("log")
            demand_curve(ax, V, dmax, Tm, dmin_mm=dmin)
            d = np.array([dmin, dmax]) / 1e3
        else:
            dmin, amin = 0.0, 0.0
            demand_curve(ax, V, dmax, Tm)
            d = np.array([0.0, dmax / 1e3])
        ax.plot(d * 1e3, capacity_acceleration(T, d), color=CAPACITY, lw=1.4, label=f"capacity line, T = {T:.3g} s")
        for label, F, color, marker in points.values():
            ax.plot([F / K * 1e3], [F / M], marker, color=color, ms=6, zorder=6, label=f"{label}: {kn(F)}")
        label, F, color, _ = points[governing]
        dx, dy = (10, -24) if logarithmic else (-80, 6)
        label_point(ax, F / K * 1e3, F / M, f"design force\n{kn(F)}", color, dx=dx, dy=dy)
        if show_hard:
            ax.plot(
                [hard / K * 1e3],
                [hard / M],
                "v",
                color=GREY,
                ms=6,
                zorder=5,
                label=f"hard model (reference only): {kn(hard)}",
            )
        else:
            ax.plot(
                [],
                [],
                "v",
                color=GREY,
                ms=6,
                label=f"hard model (reference only): {kn(hard)}, off scale, not plotted",
            )
        set_limits(ax, x=(dmin, dmax), y=(amin, amax))
        ax.set_xlabel("pier displacement Δ (mm)" + (", logarithmic" if logarithmic else ""))
        ax.set_ylabel("acceleration A = F/M (m/s²)")
        add_g_axis(ax)
        if logarithmic:
            fig.legend(loc="outside lower center", ncols=2)
        else:
            ax.legend(loc="lower right")
        return to_svg(fig)


@dataclass(frozen=True, eq=False)
class DesignChartData:
    """What the design chart draws: design force against impact speed, one curve per vehicle
    mass, in SI units (kg, m/s, N)."""

    masses: np.ndarray
    """Vehicle masses of the curves, kg (nm,)."""
    speeds: np.ndarray
    """Impact speeds at the pier, m/s, ascending, > 0 (nv,)."""
    forces: np.ndarray
    """Design force at each mass (rows) and speed (columns), N (nm, nv)."""
    case_mass: float
    """This vehicle's mass, kg: its curve is highlighted."""
    case_point: tuple[float, float] | None
    """(speed m/s, force N) of this case; None if the vehicle stops before the pier."""
    code_loads: Sequence[tuple[str, float]]
    """(label, force N) of the code loads, drawn as horizontal lines."""
    covered: Sequence[tuple[float, float]]
    """(speed m/s, force N) where this vehicle's curve meets a code load."""


@kept
def design_chart(data: DesignChartData) -> str:
    """Design force against impact speed, one curve per vehicle mass, code loads as lines."""
    masses, speeds, forces, case_mass = data.masses, data.speeds, data.forces, data.case_mass
    case_point, code_loads, covered = data.case_point, data.code_loads, data.covered
    speeds_kmh = np.concatenate([[0.0], np.asarray(speeds) * 3.6])
    forces = np.asarray(forces, dtype=float)
    with styled():
        fig = new_figure()
        ax = fig.add_subplot()
        top = float(forces.max())
        others = 0
        for mass, row in zip(masses, forces, strict=True):
            this = bool(np.isclose(mass, case_mass))
            color = DEMAND if this else CURVE_COLORS[others % len(CURVE_COLORS)]
            dashes = "-" if this else CURVE_DASHES[others % len(CURVE_DASHES)]
            others += not this
            ax.plot(
                speeds_kmh,
                np.concatenate([[0.0], row]) / 1e3,
                lw=2.2 if this else 1.2,
                ls=dashes,
                color=color,
                zorder=4 if this else 3,
                label=f"m = {mass / 1e3:g} t" + (" (this vehicle)" if this else ""),
            )
        for i, (label, F) in enumerate(code_loads):
            color, ls = CODE_STYLES[i % len(CODE_STYLES)]
            ax.axhline(F / 1e3, color=color, ls=ls, lw=1.0, label=literal(label))
            top = max(top, F)
        for v, F in covered:
            ax.plot([v * 3.6], [F / 1e3], "o", mfc="white", color=DEMAND, ms=5, zorder=5)
        if case_point is not None:
            label_point(
                ax,
                case_point[0] * 3.6,
                case_point[1] / 1e3,
                f"this case\n{case_point[0] * 3.6:.3g} km/h, {kn(case_point[1])}",
                DEMAND,
                dx=10,
                dy=-28,
            )
        set_limits(ax, x=(0, speeds_kmh[-1]), y=(0, 1.1 * top / 1e3))
        ax.set_xlabel("impact speed at the pier (km/h)")
        ax.set_ylabel("design force (kN)")
        ax.legend(loc="upper left", ncols=2)
        return to_svg(fig)
