"""Little helpers shared by the pier-collision modules: how a quantity and a formula are
shown on the sheet (no clause of their own)."""

from __future__ import annotations

import dataclasses

from actions_cli.sheet import Quantity


def shown(f, **show):
    """A formula whose arguments are shown in the units ``show`` names (e.g. K="MN/m") on this
    sheet. Equation and reference unchanged."""
    return dataclasses.replace(f, show={**f.show, **show})


def q(value: float, si_unit: str, display: str | None = None) -> str:
    """The text of a quantity given in SI units (in the ``display`` unit if named)."""
    return Quantity.from_si(value, si_unit, display).text()
