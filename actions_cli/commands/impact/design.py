"""The impact's design values: the envelope of its models, or the case's design_model."""

from __future__ import annotations

from dataclasses import dataclass

from actions_cli.cases.impact import ImpactCase
from actions_cli.commands import design_value
from actions_cli.mechanics import impact as mech
from actions_cli.sheet import CaseSheet, Quantity

from .time_history import contact_note


@dataclass(frozen=True)
class Design:
    """The design values (SI) and how they were chosen."""

    models: tuple[design_value.ModelValue, ...]  # (the paper's simplified model, the time history)
    chosen: design_value.ModelValue
    A: float  # [m/s²]
    D: float  # [m]
    F: float  # [N]
    D_models: tuple[float, float]  # the two models' displacements [m] (the envelope's arguments)

    @property
    def governing_model(self) -> str:
        return self.chosen.name


def design_values(case: ImpactCase, *, simplified, run) -> Design:
    """Design values: the envelope of the simplified model and the time history, or the case's choice."""
    A_s, D_s, F_s = simplified
    M = case.target.mass
    hard = not case.projectile.is_soft
    paper = design_value.ModelValue(
        "simplified",
        "Section 4 hard model" if hard else "Section 5 generalised model",
        "F_h" if hard else "F_{gen}",
        F_s,
    )
    history = design_value.ModelValue("time-history", contact_note(case)[0], "F_{TH}", run.reaction_force)
    chosen, _ = design_value.choose([paper, history], case.design_model)
    # A = F/M (mech.pseudo_acceleration), each model's own: A_s = F_s/M, F_TH/M
    if case.design_model == design_value.ENVELOPE:
        A, D = max(A_s, run.reaction_force / M), max(D_s, run.displacement)
    else:
        A, D = (A_s, D_s) if chosen is paper else (run.reaction_force / M, run.displacement)
    return Design((paper, history), chosen, A, D, chosen.force, (D_s, run.displacement))


def force_name(case: ImpactCase) -> str:
    """What the design force is: the support reaction of a lumped target, or the equivalent static
    force at the impact point of a member (its support reactions follow from it by statics)."""
    return (
        "Design equivalent static force at the impact point"
        if case.target.member is not None
        else ("Design reaction force")
    )


def record_design(sheet: CaseSheet, case: ImpactCase, design: Design) -> None:
    """The design-force step, the design displacement's (for the envelope), the design
    pseudo-acceleration's, and their warnings."""
    paper = design.models[0]
    design_value.record_choice(sheet, list(design.models), design.chosen, case.design_model, title=force_name(case))
    if case.design_model == design_value.ENVELOPE:
        _record_envelope(sheet, case, design, paper)
    sheet.step(
        "Design pseudo-acceleration F/M (the action diagram's ordinate; not the target's physical acceleration)",
        mech.pseudo_acceleration,
        value=design.A,
        F=design.F,
        M=case.target.mass,
    )


def _record_envelope(sheet: CaseSheet, case: ImpactCase, design: Design, paper) -> None:
    why = (
        "the paper's model assumes a light projectile (m ≪ M) that transfers its momentum in one instant."
        if not case.projectile.is_soft
        else "the generalised model's cap does not cover this combination of masses, periods and restitution."
    )
    if case.projectile.is_downward:
        why = why[:-1] + "; and the paper's models neglect the projectile's weight, which the time history includes."
    design_value.warn_if_paper_model_below(sheet, paper, design.chosen, why)
    shown = ", ".join(Quantity.from_si(x, "m", "mm").latex() for x in design.D_models)
    sheet.record(  # a rule: the envelope of the two models' displacements
        "Design displacement",
        "Design rule of this sheet: the envelope of the models it runs",
        r"\Delta = \max(\Delta_s,\ \Delta_{TH})",
        Quantity.from_si(design.D, "m", "mm"),
        substituted=rf"\max({shown})",
    )
