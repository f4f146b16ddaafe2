"""The member target's shapes along its length: the static deflected shape under the impact
load and the fundamental mode, both normalised at the impact point — the two shapes behind
the Rayleigh and modal effective masses (Unified model, Section 6). Where they differ, one
shape does not represent the response and higher modes matter.

Input SI floats/arrays; returns deterministic SVG text. House style from :mod:`.style`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from actions_cli.mechanics import members
from actions_cli.report.figures.cache import kept
from actions_cli.report.figures.style import CAPACITY, DEMAND, GREY, SOFT, new_figure, set_limits, styled, to_svg


@dataclass(frozen=True, eq=False)
class MemberShapesData:
    """What the figure draws, in SI (m): the mechanics support name, L, a, the mode's node
    positions and shape (normalised at a), and the lumped masses (x, kg)."""

    support: str
    L: float
    a: float
    mode_x: np.ndarray
    mode_shape: np.ndarray
    lumped: Sequence[tuple[float, float]] = ()


@kept
def member_shapes_figure(data: MemberShapesData) -> str:
    """ψ(x) (static, Rayleigh) and φ₁(x)/φ₁(a) (fundamental mode) along the member, as SVG."""
    x = np.linspace(0.0, data.L, 241)
    psi = members.normalised_shape(data.support, data.L, data.a, x)
    with styled():
        fig = new_figure(6.3, 3.2)
        ax = fig.add_subplot()
        ax.plot(x, psi, color=CAPACITY, lw=1.6, label="static deflected shape ψ(x) (Rayleigh)")
        ax.plot(data.mode_x, data.mode_shape, color=SOFT, lw=1.6, ls="--", label="fundamental mode φ₁(x)/φ₁(a)")
        ax.axhline(0.0, color=GREY, lw=0.8)
        ax.plot([data.a], [1.0], "o", color=DEMAND, ms=6, zorder=5, label=f"impact point, a = {data.a:g} m")
        for i, (xm, m) in enumerate(data.lumped):
            ax.plot([xm], [0.0], "s", color=GREY, ms=6, zorder=4, label="lumped mass" if i == 0 else None)
            ax.annotate(
                f"{m / 1e3:.3g} t" if m >= 1e3 else f"{m:.3g} kg",
                (xm, 0.0),
                xytext=(0, -14),
                textcoords="offset points",
                ha="center",
                fontsize=7.5,
                color=GREY,
            )
        values = np.concatenate([psi, data.mode_shape, [0.0, 1.0]])
        lo, hi = float(values.min()), float(values.max())
        pad = 0.12 * (hi - lo)
        set_limits(ax, x=(0.0, data.L), y=(lo - pad, hi + pad))
        ax.set_xlabel("position along the member from the first support, x (m)")
        ax.set_ylabel("shape, 1 at the impact point")
        ax.legend(loc="best")
        return to_svg(fig)
