"""The impact's design values: the envelope of its models, or the case's design_model."""

from __future__ import annotations

from actions_cli.cases.impact import ImpactCase
from actions_cli.sheet import CaseSheet, Quantity

from .time_history import contact_note


def design_values(sheet: CaseSheet, case: ImpactCase, *, simplified, th) -> tuple[float, float, float]:
    """Design values: the envelope of the simplified model and the time history, or the case's choice."""
    from actions_cli.commands import design_value

    A_s, D_s, F_s = simplified
    M = case.target.mass
    hard = not case.projectile.is_soft
    paper = design_value.ModelValue(
        "simplified",
        "Section 4 hard model" if hard else "Section 5 generalised model",
        "F_h" if hard else "F_{gen}",
        F_s,
    )
    history = design_value.ModelValue("time-history", contact_note(case)[0], "F_{TH}", th.reaction_force)
    chosen, F = design_value.record_design_force(
        sheet, [paper, history], case.design_model, title="Design reaction force"
    )
    if case.design_model == design_value.ENVELOPE:
        design_value.warn_if_paper_model_below(
            sheet,
            paper,
            chosen,
            "the paper's model assumes a light projectile (m ≪ M) that transfers its momentum in one instant."
            if hard
            else "the generalised model's cap does not cover this combination of masses, periods and restitution.",
        )
        A, D = max(A_s, th.reaction_force / M), max(D_s, th.displacement)
        D_step = r"\Delta = \max(\Delta_s,\ \Delta_{TH})"
        shown = ", ".join(Quantity.from_si(x, "m", "mm").latex() for x in (D_s, th.displacement))
        sheet.record(  # a rule: the envelope of the two models' displacements
            "Design displacement",
            "Design rule of this sheet: the envelope of the models it runs",
            D_step,
            Quantity.from_si(D, "m", "mm"),
            substituted=rf"\max({shown})",
        )
    else:
        A, D = (A_s, D_s) if chosen is paper else (th.reaction_force / M, th.displacement)
    sheet.result("acceleration", "Design acceleration A", A, "m/s^2")
    sheet.result("displacement", "Design displacement Δ", D, "m", "mm")
    sheet.result("reaction_force", "Design reaction force F", F, "N")
    sheet.result("governing_model", "Governing model", chosen.name)
    if not case.target.given("damping"):
        sheet.notes.append("Damping ζ = 5 % (default): used by the time history, not by the simplified models.")
    return A, D, F
