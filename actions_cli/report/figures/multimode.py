"""The multi-mode analysis of a struck member: the envelopes of bending moment and shear along
the member, and the time histories of the contact force and the support reactions.

Input SI arrays; returns deterministic SVG text. House style from :mod:`.style`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actions_cli.report.figures.cache import kept
from actions_cli.report.figures.style import CAPACITY, CURVE_COLORS, DEMAND, GREY, new_figure, styled, to_svg


@dataclass(frozen=True, eq=False)
class EnvelopesData:
    """Envelopes (N·m at the nodes ``x``, N at the element ends ``shear_x``), the equivalent
    static diagrams of the design force, and the impact point a (m)."""

    x: np.ndarray
    moment_max: np.ndarray
    moment_min: np.ndarray
    shear_x: np.ndarray
    shear_max: np.ndarray
    shear_min: np.ndarray
    static_moment: np.ndarray
    static_shear: np.ndarray
    a: float
    x_label: str = "position along the member from the first support, x (m)"


@kept
def envelopes_figure(data: EnvelopesData) -> str:
    """Two panels: M(x) and V(x), the multi-mode envelope (band) and the equivalent static diagram."""
    with styled():
        fig = new_figure(6.3, 5.2)
        top, bottom = fig.subplots(2, 1, sharex=True)
        panels = (
            (top, data.x, data.moment_max, data.moment_min, data.static_moment, "bending moment M (kN·m)"),
            (bottom, data.shear_x, data.shear_max, data.shear_min, data.static_shear, "shear V (kN)"),
        )
        for ax, x, hi, lo, static, label in panels:
            ax.fill_between(x, lo / 1e3, hi / 1e3, color=CAPACITY, alpha=0.18, lw=0)
            ax.plot(x, hi / 1e3, color=CAPACITY, lw=1.4, label="multi-mode envelope (largest, smallest)")
            ax.plot(x, lo / 1e3, color=CAPACITY, lw=1.4)
            ax.plot(x, static / 1e3, color=DEMAND, lw=1.3, ls="--", label="equivalent static (design force at a)")
            ax.axhline(0.0, color=GREY, lw=0.8)
            ax.axvline(data.a, color=GREY, lw=0.8, ls=":")
            ax.set_ylabel(label)
            ax.set_xlim(float(data.x[0]), float(data.x[-1]))
        top.legend(loc="best")
        bottom.set_xlabel(data.x_label)
        return to_svg(fig)


@dataclass(frozen=True, eq=False)
class HistoriesData:
    """Times (s), the contact force (N) and the reactions (support × time, N)."""

    t: np.ndarray
    contact_force: np.ndarray
    reactions: np.ndarray
    supports: tuple[str, ...] = ()  # the supports' names, from the first ("base", "top"); default "support j"


@kept
def histories_figure(data: HistoriesData) -> str:
    """The contact force and every support reaction against time."""
    with styled():
        fig = new_figure(6.3, 3.4)
        ax = fig.add_subplot()
        ax.plot(data.t * 1e3, data.contact_force / 1e3, color=DEMAND, lw=1.5, label="contact force N")
        for j, r in enumerate(np.atleast_2d(data.reactions)):
            ax.plot(
                data.t * 1e3,
                r / 1e3,
                color=CURVE_COLORS[j % len(CURVE_COLORS)],
                lw=1.3,
                ls="-" if j == 0 else "--",  # equal reactions (a symmetric case) stay both visible
                label=f"reaction R{j + 1} ({data.supports[j] if j < len(data.supports) else f'support {j + 1}'})",
            )
        ax.axhline(0.0, color=GREY, lw=0.8)
        ax.set_xlim(0.0, float(data.t[-1]) * 1e3)
        ax.set_xlabel("time from first contact, t (ms)")
        ax.set_ylabel("force (kN)")
        ax.legend(loc="best")
        return to_svg(fig)
