"""The declaration of `actions impact` (:class:`actions_cli.commands.Command`)."""

from __future__ import annotations

from dataclasses import replace

from actions_cli.citations import (
    AS3600,
    AS4100,
    BIGGS,
    CHOPRA,
    CLOUGH_PENZIEN,
    Cite,
    Document,
    PAPER,
    PRZEMIENIECKI,
    ROARK,
    Ref,
)
from actions_cli.cases.impact import ImpactCase
from actions_cli.commands import Command, Scope
from actions_cli.commands.impact import build, record, solve
from actions_cli.commands.impact.results import RESULTS, SUMMARY_KEYS
from actions_cli.sheet import CaseSheet


SCOPE = Scope(
    "impact",
    "Impact of a projectile or falling object",
    Cite(
        "Impact actions of a projectile or falling object on a target (",
        Ref(PAPER, "Sections 4–5"),
        "), with a two-degree-of-freedom time history.",
    ),
    (
        "The target is a single-degree-of-freedom oscillator: an effective mass on a linear spring "
        "(or a stated capacity backbone), with viscous damping in the time history.",
        Cite(
            "Momentum is transferred at the instant of contact with the stated coefficient of restitution (",
            Ref(PAPER, "Eq. (4a)"),
            "); the projectile is rigid unless a contact stiffness or period is given.",
        ),
        "The design values are the envelope of the models the sheet runs, unless the case names "
        "one model (design_model).",
    ),
    (
        "No local effects (penetration, punching, perforation, spalling) and no member capacity "
        "check: the sheet gives actions, not resistances.",
        "No strain-rate effects on the target's stiffness or strength. Higher modes are not analysed: a "
        "member target is idealised by its static shape (Rayleigh) or its first mode, and the sheet "
        "warns where the two differ enough for higher modes to matter.",
        "Load factors and load combinations are not applied.",
    ),
    ("reaction_force", "displacement"),
    "governing_model",
)

MULTI_MODE_SCOPE = replace(
    SCOPE,
    limitations=(
        SCOPE.limitations[0],
        "No strain-rate effects on the target's stiffness or strength. A member target with analysis: multi-mode "
        "is analysed with its modes (modal superposition of a linear elastic Euler–Bernoulli finite-element "
        "model, modal damping, no shear deformation); the design force and displacement are those of its "
        "single-mode idealisation (static shape or first mode), its reactions, moment and shear the envelope of both.",
        *SCOPE.limitations[2:],
    ),
)
"""The scope of a file with a member target analysed multi-mode (``analysis: multi-mode``)."""

REFS: tuple[Document, ...] = (PAPER, BIGGS, ROARK, PRZEMIENIECKI, AS4100, AS3600, CLOUGH_PENZIEN, CHOPRA)
"""The documents its sheets may cite (registered in actions_cli.citations)."""


def solve_case(case: ImpactCase):
    """The typed result of an impact case: an :class:`~actions_cli.commands.impact.ImpactResult`,
    or a member target's :class:`~actions_cli.commands.impact.member.MemberImpactResult`."""
    if case.target.member is not None:
        from actions_cli.commands.impact import member  # the member's finite-element model: only when there is one

        return member.solve(case)
    return solve(case)


def record_case(sheet: CaseSheet, case: ImpactCase, result) -> CaseSheet:
    """The solved case on ``sheet`` (a member target's steps, or the lumped target's)."""
    if case.target.member is not None:
        from actions_cli.commands.impact import member

        return member.record(sheet, case, result)
    return record(sheet, case, result)


COMMAND = Command(
    name="impact",
    case_model=ImpactCase,
    solve=solve_case,
    record=record_case,
    results=RESULTS,
    summary_keys=SUMMARY_KEYS,
    scope=SCOPE,
    references=REFS,
    build=build,  # a member target, or a lumped target's base shear and moment: actions_cli.commands.impact.build
    variants={"multi-mode": MULTI_MODE_SCOPE},
)
