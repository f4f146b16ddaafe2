"""An impact on a member target (``target: {member: …}``): the member's stiffness and effective
mass at the impact point (:mod:`actions_cli.commands.member_target`), the impact solved with
each idealisation the case asks for (Rayleigh, modal, or both: the design values are their
envelope), and the static action effects of the design force.

:func:`solve` → :class:`MemberImpactResult` (SI, no sheet) → :func:`record`.
"""

from __future__ import annotations

from dataclasses import dataclass

from actions_cli.citations import Cite, PAPER, Ref
from actions_cli.cases.impact import ImpactCase
from actions_cli.commands import member_target
from actions_cli.mechanics.member_target import Idealisation, MemberSolution
from actions_cli.sheet import CaseSheet, Quantity

from . import multimode as multimode_impact
from .record import record as record_lumped
from .solve import ImpactResult
from .solve import solve as solve_lumped
from .design import force_name
from .results import MEMBER_FORCE_LABEL, RESULTS


@dataclass(frozen=True)
class MemberImpactResult:
    """The member, the impact with each idealisation, the envelope and the action effects (SI)."""

    member: MemberSolution
    runs: tuple[tuple[Idealisation, ImpactResult], ...]
    governing: int  # index of the run whose design force governs
    A: float  # envelope design acceleration [m/s²]
    D: float  # envelope design displacement [m]
    F: float  # envelope design reaction [N]
    effects: member_target.Effects
    multimode: multimode_impact.MultiModeResult | None = None  # member.analysis: multi-mode

    @property
    def governing_run(self) -> tuple[Idealisation, ImpactResult]:
        return self.runs[self.governing]


def lumped_case(case: ImpactCase, ideal: Idealisation) -> ImpactCase:
    """The case with the member's idealisation as the target's mass and stiffness (the member
    kept, so that the sheet shows M and K as derived, not given)."""
    target = case.target.model_copy(update={"mass": ideal.M, "stiffness": ideal.K})
    return case.model_copy(update={"target": target})


def solve(case: ImpactCase) -> MemberImpactResult:
    """The member and the impact with each of its idealisations (pure: no sheet)."""
    member = case.target.member
    assert member is not None
    solution = member_target.solve(member)
    runs = tuple((ideal, solve_lumped(lumped_case(case, ideal))) for ideal in solution.idealisations)
    governing = max(range(len(runs)), key=lambda i: runs[i][1].design.F)
    A = max(r.design.A for _, r in runs)
    D = max(r.design.D for _, r in runs)
    F = runs[governing][1].design.F
    m = solution.model
    effects = member_target.solve_effects(m.support, F, m.L, m.a)
    multi = None
    if member.analysis == "multi-mode":
        v0 = runs[governing][1].momentum.v0
        multi = multimode_impact.solve(case, solution, effects, v0)
    return MemberImpactResult(solution, runs, governing, A, D, F, effects, multi)


def record(sheet: CaseSheet, case: ImpactCase, result: MemberImpactResult) -> CaseSheet:
    """The member's steps, the impact with the governing idealisation, the envelope, the effects."""
    member = case.target.member
    assert member is not None
    member_target.record_member(sheet, member, result.member)
    ideal, run = result.governing_run
    record_lumped(sheet, lumped_case(case, ideal), run)
    sheet.model += f"; member target, {member_target.NAMES[ideal.name]} idealisation"
    if len(result.runs) > 1:
        _envelope(sheet, case, result)
    sheet.report(member_target.RESULTS["target_mass"], ideal.M)
    member_target.record_effects(sheet, result.effects)
    if result.multimode is not None:
        multimode_impact.record(sheet, result.multimode)
    sheet.solution = result
    return sheet


def _envelope(sheet: CaseSheet, case: ImpactCase, result: MemberImpactResult) -> None:
    """Both idealisations: each one's design values, and the envelope the design uses (each
    design value its own step)."""
    runs = [
        member_target.IdealisationRun(
            ideal,
            run.design.F,
            f"Δ = {Quantity.from_si(run.design.D, 'm', 'mm').text()}, governed by {run.design.governing_model}",
        )
        for ideal, run in result.runs
    ]
    member_target.record_runs(
        sheet,
        runs,
        result.governing,
        what=force_name(case),
        symbol="F",
        mass_unit="kg",
        rule=r"F = \max(F_{Rayleigh},\ F_{modal})",
    )
    rule = Cite("Design rule of this sheet: the envelope of the idealisations it runs (", Ref(PAPER, "Section 6"), ")")
    displacements = ", ".join(Quantity.from_si(run.design.D, "m", "mm").latex() for _, run in result.runs)
    sheet.record(  # a rule: the envelope of the idealisations' design displacements
        "Design displacement: the envelope of the two idealisations",
        rule,
        r"\Delta = \max(\Delta_{Rayleigh},\ \Delta_{modal})",
        Quantity.from_si(result.D, "m", "mm"),
        substituted=rf"\max({displacements})",
    )
    accelerations = ", ".join(Quantity(run.design.A, "m/s^2").latex() for _, run in result.runs)
    sheet.record(  # a rule: the envelope of the idealisations' pseudo-accelerations F/M
        "Design pseudo-acceleration F/M: the envelope of the two idealisations",
        rule,
        r"A = \max(A_{Rayleigh},\ A_{modal})",
        Quantity(result.A, "m/s^2"),
        substituted=rf"\max({accelerations})",
    )
    sheet.report(RESULTS["reaction_force"], result.F, label=MEMBER_FORCE_LABEL)
    sheet.report(RESULTS["displacement"], result.D)
    sheet.report(RESULTS["acceleration"], result.A)
