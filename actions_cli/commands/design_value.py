"""The design value of an action computed by several models: the envelope, or the user's choice.

Shared by `actions impact` and `actions pier-collision`. A sheet that runs more than one model
of the same action (the paper's simplified model, a time history, a code model) designs for
the largest unless the case's ``design_model`` says otherwise; the choice and its consequence
are stated on the sheet, and a warning is given whenever the design value is below another
model's — the sheet never under-reports the governing action silently. Two models within
round-off of each other (``math.isclose``, relative 1e-9) are a tie, not one above the other:
the first listed (the paper's model) governs and no warning is given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from actions_cli.sheet import CaseSheet, Quantity

ENVELOPE = "envelope"


@dataclass(frozen=True)
class ModelValue:
    """One model's value of the action: ``key`` is what ``design_model`` calls it."""

    key: str  # "simplified", "time-history", or a model that cannot be chosen alone (e.g. "en")
    name: str  # as written in the ``governing_model`` result
    symbol: str  # LaTeX symbol of its force on the sheet
    force: float  # [N]


def exceeds(force: float, other: float) -> bool:
    """Whether ``force`` is above ``other`` by more than round-off (a tie is not)."""
    return force > other and not math.isclose(force, other)


def choose(models: list[ModelValue], design_model: str) -> tuple[ModelValue, list[ModelValue]]:
    """The model whose value is the design value, and the models whose values exceed it.

    With ``envelope`` the largest force governs (the first listed of those tied with it within
    round-off); otherwise the model named by ``design_model``.
    """
    if design_model == ENVELOPE:
        largest = max(model.force for model in models)
        chosen = next(model for model in models if not exceeds(largest, model.force))
    else:
        chosen = next(model for model in models if model.key == design_model)
    return chosen, [model for model in models if exceeds(model.force, chosen.force)]


def record_design_force(
    sheet: CaseSheet,
    models: list[ModelValue],
    design_model: str,
    *,
    title: str,
    symbol: str = "F",
    display: str = "kN",
) -> tuple[ModelValue, float]:
    """Choose the design force and record it (:func:`record_choice`); return (chosen, F)."""
    chosen, _ = choose(models, design_model)
    record_choice(sheet, models, chosen, design_model, title=title, symbol=symbol, display=display)
    return chosen, chosen.force


def record_choice(
    sheet: CaseSheet,
    models: list[ModelValue],
    chosen: ModelValue,
    design_model: str,
    *,
    title: str,
    symbol: str = "F",
    display: str = "kN",
) -> None:
    """Record the design-force step of a choice made by :func:`choose`, and its warnings."""
    above = [model for model in models if exceeds(model.force, chosen.force)]
    forces = r",\ ".join(Quantity.from_si(model.force, "N", display).latex() for model in models)
    symbols = r",\ ".join(model.symbol for model in models)
    result = Quantity.from_si(chosen.force, "N", display)
    if design_model == ENVELOPE:
        sheet.record(  # a rule: the envelope of the models
            title,
            "Design rule of this sheet: the envelope of the models it runs",
            rf"{symbol} = \max({symbols})",
            result,
            substituted=rf"\max({forces})",
            note=f"governed by the {chosen.name}",
        )
    else:
        sheet.record(  # a rule: the model the case chose
            title,
            f"Design rule chosen by the case: design_model: {design_model}",
            rf"{symbol} = {chosen.symbol}",
            result,
            note=f"the {chosen.name}, as the case chose; the envelope of the models would be "
            f"{Quantity.from_si(max(m.force for m in models), 'N', display).text()}",
        )
    for model in above:
        sheet.warn(
            f"The design force ({result.text()}, {chosen.name}, chosen by design_model: {design_model}) is below "
            f"the {model.name} ({Quantity.from_si(model.force, 'N', display).text()}; ratio "
            f"{chosen.force / model.force:.3g}). Justify the choice or design for the envelope."
        )


def warn_if_paper_model_below(sheet: CaseSheet, paper: ModelValue, governing: ModelValue, why: str) -> None:
    """Say when the paper's simplified model is below the value the sheet designs for."""
    if governing is not paper and exceeds(governing.force, paper.force):
        sheet.warn(
            f"The {paper.name} ({Quantity.from_si(paper.force, 'N', 'kN').text()}) is below the {governing.name} "
            f"({Quantity.from_si(governing.force, 'N', 'kN').text()}; ratio {paper.force / governing.force:.3g}): "
            f"{why} The design values are taken from the {governing.name}."
        )
