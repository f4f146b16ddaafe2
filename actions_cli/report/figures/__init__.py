"""The figures of the calculation sheets, drawn by matplotlib: one module per figure family.

* :mod:`.style`: the house style (matplotlib settings, colours, :func:`~.style.new_figure`,
  deterministic :func:`~.style.to_svg`, :func:`~.style.label_point`, axis-limit guards);
* :mod:`.impact`: the impact action diagram and the 2DOF time history (also drawn for piers);
* :mod:`.sweep`: the design-chart sweep of the impact command;
* :mod:`.pier`: the pier-collision action diagram and design chart;
* :mod:`.seismic`: the four spectrum formats of the paper's Figure 1 and the unified view;
* :mod:`.cache`: figures kept between runs (each figure function is decorated with
  :func:`~.cache.kept`), read back instead of drawn again when data, code and drawing
  environment are the same.

Import a figure from
its module; the names below are re-exported so that ``from actions_cli.report.figures import
NAME`` keeps working for the names other modules used before the package existed.
"""

from __future__ import annotations

from actions_cli.constants import STANDARD_GRAVITY as G
from actions_cli.report.figures.impact import (
    ActionDiagramData,
    TimeHistoryData,
    demand_curve,
    impact_action_diagram,
    time_history_figure,
)
from actions_cli.report.figures.style import (
    CAPACITY,
    DEMAND,
    GREY,
    SOFT,
    STYLE,
    FigureRangeError,
    add_g_axis,
    label_point,
    new_figure,
    set_limits,
    styled,
    to_svg,
)

__all__ = [
    "CAPACITY",
    "DEMAND",
    "GREY",
    "SOFT",
    "STYLE",
    "ActionDiagramData",
    "FigureRangeError",
    "G",
    "TimeHistoryData",
    "add_g_axis",
    "demand_curve",
    "impact_action_diagram",
    "label_point",
    "new_figure",
    "set_limits",
    "styled",
    "time_history_figure",
    "to_svg",
]
