"""Figures of the seismic sheets: the four formats of the paper's Figure 1 and the unified view.

House style from :mod:`actions_cli.report.figures` (``styled``, ``new_figure``, ``to_svg``,
``label_point``, ``demand_curve``, ``add_g_axis``). Each function takes the curves computed
by :func:`actions_cli.commands.seismic.figures.curves` (numpy arrays in SI,
accelerations in m/s², shown in g here: g is only a display unit) and returns deterministic
SVG text; nothing here computes code values.

The curves are a :class:`SpectrumCurves` (SI; periods in s).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from actions_cli.constants import STANDARD_GRAVITY as G
from actions_cli.mechanics.spectrum import rsa_from_rsd, rsd_from_rsa
from actions_cli.report.figures.impact import demand_curve
from actions_cli.report.figures.cache import kept
from actions_cli.report.figures.style import (
    CAPACITY,
    DEMAND,
    GREY,
    add_g_axis,
    label_point,
    literal,
    new_figure,
    period_line,
    plain_log_ticks,
    styled,
    to_svg,
)

if TYPE_CHECKING:
    from actions_cli.commands.seismic.unified import UnifiedView

IMPACT = "#8e44ad"


@dataclass(frozen=True)
class ComparisonCurves:
    """Table 6.4 at the same kpZ, drawn beside the paper's tri-linear construct."""

    label: str
    rsa: np.ndarray  # m/s² on SpectrumCurves.lin
    rsv_log: np.ndarray  # m/s on SpectrumCurves.log
    rsd: np.ndarray  # m on SpectrumCurves.lin
    adrs: tuple[np.ndarray, np.ndarray]  # (RSD m, RSA m/s²) along the spectrum


@dataclass(frozen=True)
class SpectrumCurves:
    """What the seismic figures draw (SI: periods s, accelerations m/s², velocities m/s, displacements m)."""

    standard: bool  # Table 6.4 (True) or the paper's construct
    subsoil_class: str
    t1: float  # corner period T_c1 (the paper's T1; not the structure's period)
    t2: float  # corner period T_c2
    amax: float
    vmax: float
    dmax: float
    lin: np.ndarray  # period grid of the linear plots
    log: np.ndarray  # period grid of the log–log RSV plot
    rsa: np.ndarray  # on lin (Table 6.4 with its 0–0.1 s ramp)
    rsa_esa: np.ndarray | None  # on lin, the plateau carried to T = 0 (Table 6.4 only)
    rsv_log: np.ndarray  # on log
    rsd: np.ndarray  # on lin
    adrs: tuple[np.ndarray, np.ndarray]  # (RSD, RSA) along the spectrum to long periods
    compare: ComparisonCurves | None  # Table 6.4 beside the paper's construct
    point: tuple[float, float, float, float] | None  # (T, RSA, RSV, RSD) at the structure's period
    label: str | None = None  # the spectrum's name (a pluggable code's); None: AS 1170.4 or the paper's


#: Labels of the corner periods (mathtext): T_c1, T_c2 (the paper's T1, T2).
CORNER_LABELS = (r"$T_{c1}$", r"$T_{c2}$")


def _label(c: SpectrumCurves) -> str:
    if c.label is not None:
        return c.label
    if c.standard:
        return f"AS 1170.4 Table 6.4, class {c.subsoil_class} (0–0.1 s ramp)"
    return "paper's tri-linear construct (used)"


def _corners(ax, c: SpectrumCurves) -> None:
    for name, t in zip(CORNER_LABELS, (c.t1, c.t2), strict=True):
        period_line(ax, t, f"{name} = {t:.4g} s")


def _compare(ax, c: SpectrumCurves, key: str, x, scale: float = 1.0) -> None:
    cmp = c.compare
    if cmp is not None:
        ax.plot(x, getattr(cmp, key) * scale, color=GREY, ls="--", lw=1.1, label=literal(cmp.label))


@kept
def rsa_figure(c: SpectrumCurves) -> str:
    """RSA(T) in g against period (paper Figure 1a)."""
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        t = c.lin
        ax.plot(t, c.rsa / G, color=DEMAND, lw=1.8, label=_label(c))
        if c.rsa_esa is not None:
            mask = t <= 0.15
            ax.plot(
                t[mask],
                c.rsa_esa[mask] / G,
                color=DEMAND,
                ls="--",
                lw=1.0,
                label="equivalent static: plateau to T = 0",
            )
        _compare(ax, c, "rsa", t, 1 / G)
        _corners(ax, c)
        if c.point is not None:
            T, a, _, _ = c.point
            label_point(ax, T, a / G, f"structure T = {T:.4g} s\nRSA = {a / G:.4g} g", CAPACITY)
        ax.set_xlim(0, t[-1])
        ax.set_ylim(0, 1.2 * max(np.nanmax(c.rsa), c.amax) / G)
        ax.set_xlabel("natural period T (s)")
        ax.set_ylabel("spectral acceleration RSA (g)")
        ax.legend(loc="upper right")
        return to_svg(fig)


@kept
def rsv_figure(c: SpectrumCurves) -> str:
    """RSV(T) in mm/s on log–log axes (paper Figure 1b): three straight segments."""
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        t = c.log
        ax.loglog(t, c.rsv_log * 1e3, color=DEMAND, lw=1.8, label=_label(c))
        _compare(ax, c, "rsv_log", t, 1e3)
        ax.axhline(c.vmax * 1e3, color=GREY, ls="-.", lw=0.8, label=f"Vmax = {c.vmax * 1e3:.4g} mm/s")
        _corners(ax, c)
        if c.point is not None:
            T, _, v, _ = c.point
            label_point(ax, T, v * 1e3, f"structure T = {T:.4g} s\nRSV = {v * 1e3:.4g} mm/s", CAPACITY, dy=-24)
        ax.set_xlim(t[0], t[-1])
        ax.set_ylim(np.nanmin(c.rsv_log[c.rsv_log > 0]) * 1e3, 3 * c.vmax * 1e3)
        ax.set_xlabel("natural period T (s)")
        ax.set_ylabel("spectral velocity RSV (mm/s)")
        ax.grid(True, which="both", lw=0.4)
        # plain numbers (0.1, 1, 10) rather than mathtext powers: easier to read, faster to draw
        plain_log_ticks(ax)
        ax.legend(loc="lower right")
        return to_svg(fig)


@kept
def rsd_figure(c: SpectrumCurves) -> str:
    """RSD(T) in mm against period (paper Figure 1c)."""
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        t = c.lin
        ax.plot(t, c.rsd * 1e3, color=DEMAND, lw=1.8, label=_label(c))
        _compare(ax, c, "rsd", t, 1e3)
        if c.dmax is not None:
            ax.axhline(c.dmax * 1e3, color=GREY, ls="-.", lw=0.8, label=f"Dmax = {c.dmax * 1e3:.4g} mm")
        else:
            ax.plot([], [], " ", label=r"no displacement plateau: RSD grows beyond $T_{c2}$")
        _corners(ax, c)
        if c.point is not None:
            T, _, _, d = c.point
            label_point(ax, T, d * 1e3, f"structure T = {T:.4g} s\nRSD = {d * 1e3:.4g} mm", CAPACITY, dy=-24)
        ax.set_xlim(0, t[-1])
        top = np.nanmax(c.rsd) if c.dmax is None else max(c.dmax, np.nanmax(c.rsd))
        if c.compare is not None:
            top = max(top, np.nanmax(c.compare.rsd))
        ax.set_ylim(0, 1.2 * top * 1e3)
        ax.set_xlabel("natural period T (s)")
        ax.set_ylabel("spectral displacement RSD (mm)")
        ax.legend(loc="lower right")
        return to_svg(fig)


def _radial(ax, period: float, x_end_m: float, color: str, label: str, ls: str = "--", lw: float = 1.0) -> None:
    """Radial line A = (2π/T)²·Δ (in g) from the origin to Δ = x_end_m."""
    x = np.array([0.0, x_end_m])
    ax.plot(x * 1e3, rsa_from_rsd(x, period) / G, color=color, ls=ls, lw=lw, label=label)


@kept
def action_diagram(c: SpectrumCurves) -> str:
    """RSA (g) against RSD (mm) along the spectrum, with radial lines for T_c1, T_c2 (Figure 1d)."""
    with styled():
        fig = new_figure(6.3, 3.9)
        ax = fig.add_subplot()
        d, a = c.adrs
        ax.plot(d * 1e3, a / G, color=DEMAND, lw=1.8, label=_label(c))
        x_max = 1.3 * (c.dmax if c.dmax is not None else float(np.nanmax(c.rsd)))
        y_max = 1.25 * c.amax / G
        cmp = c.compare
        if cmp is not None:
            ax.plot(cmp.adrs[0] * 1e3, cmp.adrs[1] / G, color=GREY, ls="--", lw=1.1, label=literal(cmp.label))
            x_max = max(x_max, 1.3 * float(np.nanmax(cmp.adrs[0])))
            y_max = max(y_max, 1.25 * float(np.nanmax(cmp.adrs[1])) / G)
        for name, t in zip(CORNER_LABELS, (c.t1, c.t2), strict=True):
            end = min(x_max, rsd_from_rsa(y_max * G, t))
            _radial(ax, t, end, GREY, f"radial line {name} = {t:.4g} s", ls=":", lw=1.2)
        if c.point is not None:
            T, acc, _, disp = c.point
            end = min(x_max, rsd_from_rsa(y_max * G, T))
            _radial(ax, T, end, CAPACITY, f"structure T = {T:.4g} s", ls="-", lw=1.4)
            label_point(ax, disp * 1e3, acc / G, f"RSD = {disp * 1e3:.4g} mm\nRSA = {acc / G:.4g} g", CAPACITY)
        ax.set_xlim(0, x_max * 1e3)
        ax.set_ylim(0, y_max)
        ax.set_xlabel("spectral displacement RSD (mm)")
        ax.set_ylabel("spectral acceleration RSA (g)")
        ax.legend(loc="upper right")
        return to_svg(fig)


@kept
def unified_diagram(
    c: SpectrumCurves, *, unified: UnifiedView, ductility: float, performance: float, base_label: str | None = None
) -> str:
    """One action diagram for an earthquake and an impact on the same structure (paper Table 2).

    ``unified`` holds the impact's target mass (kg), the seismic mass Wt/g (kg), the target
    velocity V (m/s), the projectile period Tm (s or None), the generalised model's design
    point (Δ m, A m/s²) and force (N), the 2DOF peak (Δ m, A m/s², F N) or None, the base
    shear (N) and the governing action. Accelerations in m/s² (F/M: each action's force over
    its own mass), with a g axis on the right.
    """
    with styled():
        fig = new_figure(6.3, 4.2)
        ax = fig.add_subplot()
        T, a_seis, _, disp = c.point
        mass = unified.mass
        d_imp, a_imp = unified.design
        v_base = unified.base_shear  # None: importance level 1, no earthquake design
        a_base = 0.0 if v_base is None else v_base / unified.seismic_mass
        th = unified.th
        x_max = 1.6 * max(disp, d_imp, th[0] if th else 0.0)
        y_max = 1.5 * max(a_seis, a_imp, a_base, th[1] if th else 0.0)
        d, a = c.adrs
        ax.plot(d * 1e3, a, color=DEMAND, lw=1.8, label="seismic demand (elastic spectrum)")
        demand_curve(
            ax,
            unified.V,
            x_max * 1e3,
            unified.Tm,
            color=IMPACT,
            label=(
                rf"impact demand $A\Delta = V^2$, V = {unified.V:.4g} m/s"
                + (" (capped)" if unified.Tm is not None else "")
            ),
        )
        x = np.array([0.0, x_max])
        ax.plot(x * 1e3, rsa_from_rsd(x, T), color=CAPACITY, lw=1.4, label=f"capacity line, T = {T:.4g} s")
        if v_base is not None:
            ax.axhline(
                a_base,
                color=DEMAND,
                ls="--",
                lw=1.0,
                label=base_label or f"design base shear V/M (Sp/μ = {performance:g}/{ductility:g})",
            )
        else:
            ax.plot([], [], " ", label="no design base shear: importance level 1 (AS 1170.4, Section 1)")
        label_point(ax, disp * 1e3, a_seis, f"earthquake (elastic)\nΔ = {disp * 1e3:.4g} mm", DEMAND)
        if v_base is not None:
            ax.annotate(
                f"{'design base shear V' if base_label is None else 'seismic force'} = {v_base / 1e3:.4g} kN",
                (0.0, a_base),
                xytext=(4, 3),
                textcoords="offset points",
                fontsize=7.5,
                color=DEMAND,
            )
        if not np.isclose(mass, unified.seismic_mass, rtol=1e-9):
            ax.plot(
                [],
                [],
                " ",
                label=f"A = F/M with M = {unified.seismic_mass / 1e3:.4g} t (earthquake), "
                f"{mass / 1e3:.4g} t (impact): compare the forces",
            )
        label_point(
            ax,
            d_imp * 1e3,
            a_imp,
            f"impact F = {unified.force / 1e3:.4g} kN\nΔ = {d_imp * 1e3:.4g} mm",
            IMPACT,
            dy=-26,
        )
        th = unified.th
        if th is not None:
            ax.plot(
                [th[0] * 1e3],
                [th[1]],
                "D",
                color=IMPACT,
                ms=5,
                zorder=6,
                label=f"impact, 2DOF peak reaction {th[2] / 1e3:.4g} kN",
            )
        ax.plot([], [], " ", label=f"governing: {unified.governing}")
        ax.set_xlim(0, x_max * 1e3)
        ax.set_ylim(0, y_max)
        ax.set_xlabel("displacement Δ (mm)")
        ax.set_ylabel("acceleration A = F/M (m/s²)")
        add_g_axis(ax)
        ax.legend(loc="upper right")
        return to_svg(fig)
