"""The house style of every figure: matplotlib settings, colours, figure creation, SVG output.

Every figure is built on its own :class:`matplotlib.figure.Figure` (Agg/SVG, no pyplot state)
and returned as SVG text with a fixed hash salt and no date metadata, so the same input gives
the same bytes. The figure modules (:mod:`.impact`, :mod:`.sweep`, :mod:`.pier` and
:mod:`actions_cli.report.figures.seismic`) take their settings, colours and helpers from here
only.
"""

from __future__ import annotations

import io
import math
from contextlib import contextmanager
from typing import TYPE_CHECKING

import numpy as np
from cycler import cycler

from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.errors import CalculationError

if TYPE_CHECKING:
    from matplotlib.figure import Figure

SVG_DPI = 72
"""Resolution of the figures while they are built: that of SVG output, so that what the
layout measures is what is drawn."""

STYLE = {
    "svg.hashsalt": "actions-cli",
    "svg.fonttype": "none",
    "font.family": "DejaVu Sans",
    "font.size": 8.5,
    "axes.grid": True,
    "grid.color": "#d9d9d9",
    "grid.linewidth": 0.6,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.prop_cycle": cycler(color=["#1f4e79", "#c0392b", "#27864a", "#8e44ad", "#d68910", "#5d6d7e"]),
    "legend.frameon": False,
    "legend.fontsize": 7.5,
    "path.simplify": False,
}
"""matplotlib rcParams of every figure (``svg.hashsalt`` fixes the SVG ids)."""

DEMAND = "#c0392b"
"""Colour of demand curves and of the design point."""
CAPACITY = "#1f4e79"
"""Colour of capacity lines and backbones."""
SOFT = "#27864a"
"""Colour of the soft projectile's radial line and of 2DOF results."""
GREY = "#7f8c8d"
"""Colour of reference-only values (the hard model where it does not govern)."""
EN_COLOR = "#8e44ad"
"""Colour of the EN 1991-1-7 Annex C force on the pier action diagram."""
CURVE_COLORS = ("#1f4e79", "#27864a", "#8e44ad", "#d68910", "#5d6d7e", "#17a2b8", "#6e2c00")
"""Colours of a family of curves (the design chart's other vehicle masses), in turn."""
CODE_STYLES = (
    ("#000000", "--"),
    ("#7f8c8d", "-."),
    ("#000000", ":"),
    ("#7f8c8d", "--"),
    ("#000000", "-."),
    ("#7f8c8d", ":"),
)
"""(colour, line style) of horizontal code-load lines, in turn."""
CURVE_DASHES = ((0, (7, 2)), (0, (2, 1.5)), (0, (9, 2, 2, 2)), (0, (1, 1.2)), (0, (12, 2, 2, 2, 2, 2)), (0, (4, 4)))
"""Dash patterns of a family of curves (with :data:`CURVE_COLORS`), so that they read in black
and white too; the highlighted curve of the family is solid."""


def literal(text: str) -> str:
    """Text from the input (a case or code-load name) as a figure is to draw it, as written:
    matplotlib reads text between two ``$`` as mathtext (``Option $2M vs $3M`` would be drawn
    as math, and ``$\\sqrt{$`` would not draw at all), so every ``$`` is escaped. Every label,
    title or annotation holding such text passes through here."""
    return text.replace("$", r"\$")


def sequential_colours(n: int) -> list:
    """``n`` colours of a sequential family (viridis, its light and dark ends left out)."""
    from matplotlib import colormaps

    cmap = colormaps["viridis"]
    return [cmap(x) for x in np.linspace(0.05, 0.85, n)]


@contextmanager
def styled():
    """The house style, applied to figures created inside the block (matplotlib is imported
    here, when a figure is first drawn, not with the figure modules: a figure read from the
    cache needs none of it)."""
    from matplotlib import rc_context

    with rc_context(STYLE):
        yield


def new_figure(width_in: float = 6.3, height_in: float = 3.9) -> Figure:
    """An empty figure of the given size (inches) on an SVG canvas, at the SVG resolution of 72
    dots per inch; :func:`to_svg` lays it out (:func:`.layout.fit`)."""
    from matplotlib.backends.backend_svg import FigureCanvasSVG
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width_in, height_in), dpi=SVG_DPI)
    FigureCanvasSVG(fig)
    return fig


def to_svg(fig: Figure) -> str:
    """SVG text of a figure, laid out by :func:`.layout.fit`, deterministic (no date, fixed ids)."""
    from matplotlib import rc_context

    from actions_cli.report.figures import layout

    buf = io.StringIO()
    with rc_context(STYLE):
        if fig.get_layout_engine() is None:
            layout.fit(fig)
        with layout.shared_text_metrics():
            fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": "actions-cli"})
    return buf.getvalue()


class FigureRangeError(CalculationError):
    """An axis of a figure would not have finite limits: the values are beyond what can be drawn
    (a calculation failure the inputs cause, exit 1)."""


def set_limits(ax, *, x: tuple[float, float] | None = None, y: tuple[float, float] | None = None) -> None:
    """Set the axis limits of the house style, refusing limits that are not finite numbers
    (matplotlib's own "Axis limits cannot be NaN or Inf" names neither axis nor value)."""
    for axis, limits, setter in (("horizontal", x, ax.set_xlim), ("vertical", y, ax.set_ylim)):
        if limits is None:
            continue
        lo, hi = (float(v) for v in limits)
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise FigureRangeError(
                f"the {axis} axis would run from {lo:.4g} to {hi:.4g}: the values are too large to draw"
            )
        setter(lo, hi)


def plain_log_ticks(ax, *, minor_ticks: bool = True) -> None:
    """Plain numbers (0.1, 1, 10) on both log axes of ``ax`` rather than mathtext powers (easier
    to read, faster to draw); unlabelled minor ticks at 2 and 5 of each decade unless
    ``minor_ticks`` is False."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        if minor_ticks:
            axis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
        axis.set_minor_formatter(NullFormatter())


def add_g_axis(ax) -> None:
    """Secondary y axis in standard gravities for an axis in m/s²."""
    sec = ax.secondary_yaxis("right", functions=(lambda a: a / STANDARD_GRAVITY, lambda g: g * STANDARD_GRAVITY))
    sec.set_ylabel("acceleration (g)")


def label_point(ax, x: float, y: float, text: str, color: str, dx: int = 8, dy: int = 8, ha: str = "left") -> None:
    """Mark a point and label it (offset in points)."""
    ax.plot([x], [y], "o", color=color, ms=5, zorder=5)
    ax.annotate(
        text,
        (x, y),
        xytext=(dx, dy),
        textcoords="offset points",
        fontsize=7.5,
        color=color,
        ha=ha,
        bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.85},
    )


def callout(ax, x: float, y: float, text: str, color: str, corner: str) -> None:
    """Mark a point and label it in a corner of the axes ("upper left", "upper right",
    "lower right"), with an arrow to the point: labels in different corners never overlap."""
    ax.plot([x], [y], "o", color=color, ms=5, zorder=5)
    vertical, horizontal = corner.split()
    ax.annotate(
        text,
        (x, y),
        xytext=(0.02 if horizontal == "left" else 0.98, 0.97 if vertical == "upper" else 0.04),
        textcoords="axes fraction",
        fontsize=7.5,
        color=color,
        ha=horizontal,
        va="top" if vertical == "upper" else "bottom",
        arrowprops={"arrowstyle": "-", "color": color, "lw": 0.6, "alpha": 0.7},
        bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.85},
    )


def period_line(ax, period: float, text: str) -> None:
    """A vertical dotted line at a (corner) period, labelled along it at the top of the axes."""
    ax.axvline(period, color=GREY, ls=":", lw=1.0)
    ax.annotate(
        text,
        (period, 1.0),
        xycoords=("data", "axes fraction"),
        xytext=(3, -10),
        textcoords="offset points",
        fontsize=7,
        color=GREY,
        rotation=90,
        va="top",
        # legible where the label crosses the spectrum (T_c1 runs across the plateau's end)
        bbox={"boxstyle": "square,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.85},
        zorder=5,
    )
