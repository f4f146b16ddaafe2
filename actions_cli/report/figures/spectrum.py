"""Figures of the spectrum sheet (paper Section 3): the excitation's time histories (Figures 2
and 4), its spectra in the four formats (Figures 3 and 5: RSA, RSV on log–log axes, RSD, the
acceleration–displacement diagram with radial period lines), each with the fitted tri-linear
model and, with a site, the AS 1170.4 spectrum; and the comparison of a ground and a
collision pulse (Figure 6). Inputs are typed dataclasses in SI; accelerations are drawn in
m/s² with a g axis, velocities in mm/s, displacements in mm. House style from :mod:`.style`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actions_cli.mechanics.spectrum import TrilinearSpectrum, rsa_from_rsd, rsd_from_rsa, rsv_from_rsa
from actions_cli.report.figures.cache import kept
from actions_cli.report.figures.style import (
    CAPACITY,
    DEMAND,
    GREY,
    SOFT,
    add_g_axis,
    literal,
    new_figure,
    period_line,
    plain_log_ticks,
    set_limits,
    styled,
    to_svg,
)

CODE = "#000000"
"""Colour of the AS 1170.4 spectrum."""
FIT = GREY
"""Colour of the fitted tri-linear model."""
RADIAL_PERIODS = (0.1, 0.2, 0.5, 1.0, 2.0, 5.0)
"""Radial period lines of the A–D diagram (those inside the grid are drawn)."""


@dataclass(frozen=True)
class TimeHistory:
    """Ground acceleration (m/s²), velocity (m/s) and displacement (m) at times t (s)."""

    t: np.ndarray
    acceleration: np.ndarray
    velocity: np.ndarray
    displacement: np.ndarray
    title: str


@dataclass(frozen=True)
class SpectrumCurves:
    """One spectrum on its period grid (SI) with its fitted tri-linear model.

    ``fit`` is the model of Eq. (1a)–(1c) fitted to it (infinite T2 and Dmax without a
    displacement plateau); ``code_rsa`` the AS 1170.4 spectral acceleration on the same grid
    (m/s²) or None, labelled ``code_label``.
    """

    label: str
    periods: np.ndarray
    sd: np.ndarray
    psv: np.ndarray
    psa: np.ndarray
    fit: TrilinearSpectrum
    code_rsa: np.ndarray | None = None
    code_label: str = ""


@kept
def time_history_figure(h: TimeHistory) -> str:
    """Acceleration, velocity and displacement of the excitation against time (Figures 2, 4)."""
    with styled():
        fig = new_figure(6.3, 5.4)
        axes = fig.subplots(3, 1, sharex=True)
        rows = (
            (h.acceleration, 1.0, "acceleration (m/s²)", DEMAND),
            (h.velocity, 1e3, "velocity (mm/s)", CAPACITY),
            (h.displacement, 1e3, "displacement (mm)", SOFT),
        )
        for ax, (y, scale, label, colour) in zip(axes, rows, strict=True):
            ax.plot(h.t, y * scale, color=colour, lw=1.2)
            ax.axhline(0.0, color=GREY, lw=0.6)
            ax.set_ylabel(label)
        set_limits(axes[-1], x=(float(h.t[0]), float(h.t[-1])))
        axes[0].set_title(literal(h.title), fontsize=8.5)
        axes[-1].set_xlabel("time t (s)")
        return to_svg(fig)


def _fit_label(c: SpectrumCurves) -> str:
    f = c.fit
    t2 = "T_c2 beyond the range" if np.isinf(f.t2) else f"T_c2 = {f.t2:.3g} s"
    return f"tri-linear fit (T_c1 = {f.t1:.3g} s, {t2})"


def _corners(ax, c: SpectrumCurves) -> None:
    for name, t in (("T_c1", c.fit.t1), ("T_c2", c.fit.t2)):
        if np.isfinite(t) and c.periods[0] <= t <= c.periods[-1]:
            period_line(ax, t, f"{name} = {t:.3g} s")


def _spectrum_axes(ax, c: SpectrumCurves, values, fit_values, code_values, scale: float) -> None:
    ax.plot(c.periods, values * scale, color=DEMAND, lw=1.6, label=literal(c.label))
    ax.plot(c.periods, fit_values * scale, color=FIT, ls="--", lw=1.2, label=_fit_label(c))
    if code_values is not None:
        ax.plot(c.periods, code_values * scale, color=CODE, ls="-.", lw=1.1, label=literal(c.code_label))
    _corners(ax, c)


def _code(c: SpectrumCurves, kind: str):
    if c.code_rsa is None:
        return None
    if kind == "rsa":
        return c.code_rsa
    if kind == "rsv":
        return rsv_from_rsa(c.code_rsa, c.periods)
    return rsd_from_rsa(c.code_rsa, c.periods)


def _top(*arrays) -> float:
    values = np.concatenate([np.asarray(a, dtype=float)[np.isfinite(a)] for a in arrays if a is not None])
    return float(values.max()) if values.size else 1.0


def _linear_figure(c: SpectrumCurves, kind: str, scale: float, ylabel: str, legend: str) -> str:
    """RSA or RSD against the period on linear axes, from zero."""
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        values = c.psa if kind == "rsa" else c.sd
        fit = np.asarray(getattr(c.fit, kind)(c.periods))
        code = _code(c, kind)
        _spectrum_axes(ax, c, values, fit, code, scale)
        set_limits(ax, x=(0.0, float(c.periods[-1])), y=(0.0, 1.2 * _top(values, fit, code) * scale))
        if kind == "rsa":
            add_g_axis(ax)
        ax.set_xlabel("natural period T (s)")
        ax.set_ylabel(ylabel)
        ax.legend(loc=legend)
        return to_svg(fig)


@kept
def rsa_figure(c: SpectrumCurves) -> str:
    """RSA(T) (paper Figures 3a, 5a)."""
    return _linear_figure(c, "rsa", 1.0, "spectral acceleration RSA (m/s²)", "upper right")


@kept
def rsv_figure(c: SpectrumCurves) -> str:
    """RSV(T) on log–log axes (paper Figures 3b, 5b): the tri-linear model is three lines."""
    with styled():
        fig = new_figure(6.3, 3.6)
        ax = fig.add_subplot()
        fit = np.asarray(c.fit.rsv(c.periods))
        code = _code(c, "rsv")
        _spectrum_axes(ax, c, c.psv, fit, code, 1e3)
        ax.set_xscale("log")
        ax.set_yscale("log")
        positive = c.psv[c.psv > 0]
        low = float(positive.min()) if positive.size else 1e-6
        set_limits(
            ax, x=(float(c.periods[0]), float(c.periods[-1])), y=(0.5 * low * 1e3, 3.0 * _top(c.psv, fit, code) * 1e3)
        )
        ax.grid(True, which="both", lw=0.4)
        plain_log_ticks(ax)
        ax.set_xlabel("natural period T (s)")
        ax.set_ylabel("spectral velocity RSV (mm/s)")
        ax.legend(loc="lower right")
        return to_svg(fig)


@kept
def rsd_figure(c: SpectrumCurves) -> str:
    """RSD(T) (paper Figures 3c, 5c)."""
    return _linear_figure(c, "rsd", 1e3, "spectral displacement RSD (mm)", "lower right")


def _ad_axes(ax, curves: list[tuple[SpectrumCurves, str]], code: SpectrumCurves | None) -> None:
    """A–D diagram: RSA against RSD along each spectrum, its fit, radial period lines."""
    xs, ys = [], []
    for c, colour in curves:
        fit_d, fit_a = np.asarray(c.fit.rsd(c.periods)), np.asarray(c.fit.rsa(c.periods))
        ax.plot(c.sd * 1e3, c.psa, color=colour, lw=1.6, label=literal(c.label))
        ax.plot(fit_d * 1e3, fit_a, color=colour, ls="--", lw=1.0, alpha=0.8, label=_fit_label(c))
        xs += [c.sd.max(), fit_d[np.isfinite(fit_d)].max()]
        ys += [c.psa.max(), c.fit.amax]
    if code is not None and code.code_rsa is not None:
        ax.plot(
            rsd_from_rsa(code.code_rsa, code.periods) * 1e3,
            code.code_rsa,
            color=CODE,
            ls="-.",
            lw=1.1,
            label=literal(code.code_label),
        )
    x_max, y_max = 1.25 * max(xs), 1.2 * max(ys)
    set_limits(ax, x=(0.0, x_max * 1e3), y=(0.0, y_max))
    grid = curves[0][0].periods
    for t in RADIAL_PERIODS:
        if grid[0] <= t <= grid[-1]:
            end = min(x_max, float(rsd_from_rsa(y_max, t)))
            x = np.array([0.0, end])
            ax.plot(x * 1e3, rsa_from_rsd(x, t), color=GREY, ls=":", lw=0.8)
            if end < 0.08 * x_max:  # too steep to label legibly near the origin
                continue
            ax.annotate(
                f"{t:g} s", (end * 1e3, float(rsa_from_rsd(end, t))), fontsize=6.5, color=GREY, ha="right", va="bottom"
            )
    ax.set_xlabel("spectral displacement RSD (mm)")
    ax.set_ylabel("spectral acceleration RSA (m/s²)")


@kept
def ad_figure(c: SpectrumCurves) -> str:
    """The acceleration–displacement diagram with radial period lines (Figures 3d, 5d)."""
    with styled():
        fig = new_figure(6.3, 3.9)
        ax = fig.add_subplot()
        _ad_axes(ax, [(c, DEMAND)], c)
        add_g_axis(ax)
        ax.legend(loc="upper right")
        return to_svg(fig)


@kept
def comparison_figure(ground: SpectrumCurves, collision: SpectrumCurves) -> str:
    """A ground and a collision pulse in the four formats on one page (the paper's Figure 6)."""
    with styled():
        fig = new_figure(6.3, 6.6)
        (a, v), (d, ad) = fig.subplots(2, 2)
        pairs = ((ground, CAPACITY), (collision, DEMAND))
        for c, colour in pairs:
            a.plot(c.periods, c.psa, color=colour, lw=1.4, label=literal(c.label))
            v.loglog(c.periods, c.psv * 1e3, color=colour, lw=1.4, label=literal(c.label))
            d.plot(c.periods, c.sd * 1e3, color=colour, lw=1.4, label=literal(c.label))
            for ax, values, scale in (
                (a, c.fit.rsa(c.periods), 1.0),
                (v, c.fit.rsv(c.periods), 1e3),
                (d, c.fit.rsd(c.periods), 1e3),
            ):
                ax.plot(c.periods, np.asarray(values) * scale, color=colour, ls="--", lw=0.9, alpha=0.8)
        _ad_axes(ad, list(pairs), None)
        a.set_ylabel("RSA (m/s²)")
        v.set_ylabel("RSV (mm/s)")
        d.set_ylabel("RSD (mm)")
        for ax in (a, v, d):
            ax.set_xlabel("T (s)")
        plain_log_ticks(v, minor_ticks=False)
        handles, labels = a.get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside upper center", fontsize=7)
        ad.set_xlabel("RSD (mm)")
        ad.set_ylabel("RSA (m/s²)")
        return to_svg(fig)
