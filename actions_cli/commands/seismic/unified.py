"""Step 4, the unified view: an impact on the same structure, against the earthquake.

Unified model, Sec. 6 and Table 2 (one action diagram for both actions): the structure's
effective mass (Wt/g by default) and period T1 become the impact target; the impact command's
generalised model (Sec. 4, Figure 13) and, where it runs, the 2DOF time history (Sec. 5,
Figure 9) give the reaction force, which is compared with the base shear V.
"""

from __future__ import annotations

from dataclasses import dataclass

import math

from actions_cli.citations import PAPER, Ref, Refs
from actions_cli.cases.base import validate_si
from actions_cli.cases.impact import ImpactCase
from actions_cli.commands.impact.solve import ImpactResult
from actions_cli.cases.seismic import SeismicCase
from actions_cli.mechanics.spectrum import mass_from_weight
from actions_cli.provisions import as1170_4
from actions_cli.sheet import CaseSheet, Quantity
from actions_cli.commands.seismic.results import RESULTS


@dataclass(frozen=True)
class UnifiedView:
    """The impact and the earthquake on one action diagram (paper Table 2), SI units."""

    sub_case: ImpactCase  # the impact on the structure (target: M and T1)
    impact: ImpactResult  # its solution
    mass: float  # the impact target's effective mass [kg]
    seismic_mass: float  # Wt/g [kg]
    t: float  # the structure's period T1 [s]
    base_shear: float | None  # V of the earthquake [N] (None: importance level 1)
    governing: str  # the governing action

    @property
    def V(self) -> float:
        return self.impact.V

    @property
    def Tm(self) -> float | None:
        return self.impact.Tm

    @property
    def force(self) -> float:
        """The impact's design reaction [N]."""
        return self.impact.design.F

    @property
    def design(self) -> tuple[float, float]:
        """The impact's design point (Δ [m], A = F/M [m/s²])."""
        return self.impact.design.D, self.force / self.mass

    @property
    def th(self) -> tuple[float, float, float]:
        """The time history's peak (Δ [m], A [m/s²], F [N])."""
        run = self.impact.run
        return run.displacement, run.reaction_force / self.mass, run.reaction_force


def solve_unified(case: SeismicCase, t: float, v_base: float | None) -> UnifiedView:
    """The impact on the structure (the impact command's solve, on SI values) and the governing
    action. ``v_base`` is None for an importance level 1 structure (exempt from earthquake
    design): the impact is then the only design action of the two."""
    from actions_cli.commands import impact as impact_command

    imp, wt = case.impact, case.structure.total_weight
    seismic_mass = float(mass_from_weight(wt=wt))
    mass = imp.target_mass if imp.target_mass is not None else seismic_mass
    # the impact case, validated: the projectile as validated, the target's M and T in SI
    sub_case = validate_si(
        ImpactCase, {"name": case.name, "projectile": imp.projectile, "target": {"mass": mass, "period": t}}
    )
    result = impact_command.solve(sub_case)  # SI values; design values: the envelope of its models
    force = result.design.F
    if v_base is None:
        governing = "impact (no earthquake design: importance level 1)"
    elif math.isclose(force, v_base, rel_tol=1e-9):
        governing = "earthquake and impact (equal)"
    else:
        governing = "impact" if force > v_base else "earthquake"
    return UnifiedView(sub_case, result, mass, seismic_mass, t, v_base, governing)


def record_unified(sheet: CaseSheet, case: SeismicCase, view: UnifiedView, base_note: str | None = None) -> None:
    """Step 4 on the sheet: the impact's steps (prefixed "Impact:") and the governing action.
    ``base_note`` says what the seismic force compared is (default: AS 1170.4's V with Sp/μ)."""
    from actions_cli.commands import impact as impact_command

    _effective_mass(sheet, case, view)
    # a rule of the unified view: the target's period is T1
    sheet.record(
        "Impact: the target's period is the structure's period",
        Ref(PAPER, "Sec. 6 (Table 2)"),
        "T = T_1",
        Quantity(view.t, "s"),
    )
    sub = impact_command.record(sheet.section("impact", "Impact"), view.sub_case, view.impact)
    source = view.impact.design.governing_model
    sheet.report(RESULTS["impact_reaction_force"], view.force)
    sheet.report(RESULTS["impact_displacement"], view.impact.design.D)
    compared = _governing(sheet, view, source, base_note)
    sheet.report(RESULTS["governing_action"], view.governing)
    sheet.notes.append(f"Unified view (paper Table 2): {sub.model}; impact force from the {source}. {compared}.")


def _effective_mass(sheet: CaseSheet, case: SeismicCase, view: UnifiedView) -> None:
    """The impact target's effective mass: given, or the seismic weight as mass (with a warning)."""
    imp, wt, mass = case.impact, case.structure.total_weight, view.mass
    if imp.target_mass is not None:
        # a given value
        sheet.record(
            "Impact: effective mass of the structure: value given by user",
            "Value given by user",
            "M",
            Quantity.from_si(mass, "kg", "t"),
        )
    else:
        sheet.step(
            "Impact: effective mass of the structure (default: the seismic weight as mass)",
            mass_from_weight,
            value=mass,
            wt=wt,
            note="the whole seismic mass moves with the impact: check the effective mass",
        )
        sheet.warn(
            "Impact: the structure's effective mass is taken as Wt/g (default). For an impact on "
            "a member, use the effective mass at the point of impact (impact.target_mass)."
        )


def _governing(sheet: CaseSheet, view: UnifiedView, source: str, base_note: str | None = None) -> str:
    """The governing action's step, the base shear V against the impact reaction F (paper Table 2);
    returns the sentence that compares them."""
    force, v_base, governing = view.force, view.base_shear, view.governing
    if v_base is None:
        # a rule: with no earthquake design the impact governs
        sheet.record(
            "Governing action: the impact (importance level 1 is exempt from earthquake design)",
            Refs(Ref(PAPER, "Sec. 6, Table 2"), as1170_4.SCOPE),
            r"F",
            governing,
            note=f"the impact force ({source}) is the only design action of the two",
        )
        return f"The impact reaction F = {force / 1e3:.4g} kN is the only design action of the two"
    # a rule: the larger of V and F governs
    sheet.record(
        "Governing action: base shear against the impact reaction force",
        Ref(PAPER, "Sec. 6, Table 2 (one action diagram for both)"),
        r"\max(V,\ F)",
        governing,
        substituted=rf"\max({Quantity.from_si(v_base, 'N').latex()},\ {Quantity.from_si(force, 'N').latex()})",
        note=f"V includes Sp/μ; the impact force ({source}) is elastic" if base_note is None else base_note,
    )
    return (
        f"The base shear V = {v_base / 1e3:.4g} kN and the impact reaction F = {force / 1e3:.4g} kN act on "
        f"the same structure (T = {view.t:.3g} s): {governing} governs"
    )
