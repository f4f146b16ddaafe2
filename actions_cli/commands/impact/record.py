"""The impact sheet laid out from an :class:`~.solve.ImpactResult`: inputs, steps, results, notes.

Every step shows the formula and the arguments ``solve`` evaluated it with, and the value
``solve`` computed (:meth:`actions_cli.sheet.CaseSheet.step` with ``value``); nothing here
computes a value the sheet reports.
"""

from __future__ import annotations

from actions_cli.citations import PAPER, Ref
from actions_cli.cases.impact import ImpactCase, Projectile
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.mechanics import impact as mech
from actions_cli.sheet import CaseSheet, Quantity

from .design import record_design
from .figures import add_figures
from .results import MEMBER_FORCE_LABEL, RESULTS
from .solve import LIGHT_PROJECTILE_RATIO, ImpactResult
from .time_history import record_time_history


def record(sheet: CaseSheet, case: ImpactCase, result: ImpactResult) -> CaseSheet:
    """Lay the solved impact case out on ``sheet``."""
    p, t = case.projectile, case.target
    _inputs(sheet, case)
    _momentum(sheet, case, result)
    _target_stiffness(sheet, case, result)
    sheet.report(RESULTS["target_period"], result.target.T)
    _projectile_period(sheet, p, result)
    _hard_model(sheet, case, result)
    _simplified(sheet, case, result)
    sheet.report(RESULTS["simplified_force"], result.simplified.F)
    record_time_history(sheet, case, result)
    _design(sheet, case, result)
    if result.nonlinear is not None:
        _nonlinear(sheet, case, result)
        sheet.model += "; non-linear target by its capacity backbone (Figure 8b)"
    if p.mass > LIGHT_PROJECTILE_RATIO * t.mass:
        sheet.notes.append(
            f"m/M = {p.mass / t.mass:.3g}: the projectile is not small compared with the target. Eq. (4a) still "
            "holds, but the paper's simplified models were derived for m ≪ M (Sections 4 and 5); the time "
            "history, which does not assume it, is part of the design envelope."
        )
    add_figures(sheet, case, result)
    sheet.solution = result
    return sheet


def projectile_inputs(sheet: CaseSheet, p: Projectile, prefix: str = "") -> None:
    """The projectile's given values in the inputs table (``prefix`` labels them, e.g. "impact: ")."""
    sheet.given("m", f"{prefix}projectile mass", p.mass, "kg")
    if p.velocity is not None:
        sheet.given("V_o", f"{prefix}projectile velocity at impact", p.velocity, "m/s")
    else:
        sheet.given("h", f"{prefix}drop height", p.drop_height, "m")
    sheet.given(r"\nu", f"{prefix}coefficient of restitution", p.restitution, "")
    if p.stiffness is not None:
        sheet.given("k", f"{prefix}projectile contact stiffness", p.stiffness, "N/m")
    if p.period is not None:
        sheet.given("T_m", f"{prefix}projectile period", p.period, "s")


def _inputs(sheet: CaseSheet, case: ImpactCase) -> None:
    t, p = case.target, case.projectile
    projectile_inputs(sheet, p)
    if p.is_downward or p.direction is not None:  # the time history honours it (its weight)
        source = "given" if p.direction is not None else "default (drop height given)"
        sheet.given_text(r"\text{direction}", "direction of the projectile's motion", p.direction or "downward", source)
    if t.member is None:  # a member's M and K are derived on the sheet (commands.member_target)
        sheet.given("M", "target effective mass", t.mass, "kg")
        if t.period is not None:
            sheet.given("T", "target natural period", t.period, "s")
        if t.stiffness is not None:
            sheet.given("K", "target stiffness", t.stiffness, "N/m")
    if t.lever_arm is not None:
        sheet.given("h", "lever arm: height of the impact above the target's base", t.lever_arm, "m")
    sheet.given(
        r"\zeta", "target damping ratio", t.damping, "", "given" if t.given("damping") else "default", display="%"
    )
    if t.capacity is not None:
        points = "; ".join(
            f"({Quantity.from_si(d, 'm', 'mm').text(6, True)}, {Quantity.from_si(f, 'N').text(6, True)})"
            for d, f in t.capacity
        )
        sheet.given_text("F(\\Delta)", "capacity backbone (Δ, F)", points)


def _momentum(sheet: CaseSheet, case: ImpactCase, result: ImpactResult) -> None:
    """Impact velocity V0 (given, or from the drop height) and the target's velocity V (Eq. 4a)."""
    p, M, momentum = case.projectile, case.target.mass, result.momentum
    if p.velocity is None:
        sheet.step(
            "Impact velocity of the falling object",
            mech.drop_velocity,
            value=momentum.v0,
            h=p.drop_height,
            g=STANDARD_GRAVITY,
        )
    sheet.report(RESULTS["impact_velocity"], momentum.v0)
    sheet.step(
        "Velocity of the target after impact (momentum transfer)",
        mech.target_velocity,
        value=momentum.V,
        m=p.mass,
        nu=p.restitution,
        v0=momentum.v0,
        M=M,
    )
    if momentum.V_light is not None:
        sheet.step(
            "Simplified momentum transfer (m ≪ M, no rebound) — for comparison only",
            mech.target_velocity_light_projectile,
            value=momentum.V_light,
            m=p.mass,
            M=M,
            v0=momentum.v0,
            note="Eq. (4b) applies; the design uses Eq. (4a)",
        )
    sheet.report(RESULTS["target_velocity"], momentum.V)


def _target_stiffness(sheet: CaseSheet, case: ImpactCase, result: ImpactResult) -> None:
    t, target = case.target, result.target
    if target.source == "period":
        sheet.step("Target stiffness from its period", mech.stiffness_from_period, value=target.K, M=t.mass, T=target.T)
        return
    if target.source == "capacity":
        d, f = t.capacity[1]  # type: ignore[index]
        sheet.step(
            "Target stiffness: initial slope of the capacity backbone",
            mech.initial_stiffness,
            value=target.K,
            F1=f,
            D1=d,
            note="no period or stiffness given",
        )
    sheet.step("Target natural period", mech.natural_period, value=target.T, M=t.mass, K=target.K)


def _projectile_period(sheet: CaseSheet, p: Projectile, result: ImpactResult) -> None:
    """Tm of a soft projectile (Eq. 5)."""
    if result.Tm is None:
        return
    if p.stiffness is not None:
        sheet.step("Natural period of the projectile", mech.projectile_period, value=result.Tm, m=p.mass, k=result.k)
    else:
        sheet.step(
            "Contact stiffness of the projectile (from its period)",
            mech.stiffness_from_period,
            value=result.k,
            M=p.mass,
            T=result.Tm,
            ref=Ref(PAPER, "Eq. (5) rearranged"),
        )
    sheet.report(RESULTS["projectile_period"], result.Tm)


def _hard_model(sheet: CaseSheet, case: ImpactCase, result: ImpactResult) -> None:
    """Section 4: the capacity line meets the demand hyperbola (A, Δ, F)."""
    (A_h, D_h, F_h), V, T = result.hard, result.V, result.target.T
    sheet.step(
        "Hard-projectile acceleration (capacity line meets the demand hyperbola)",
        mech.hard_acceleration,
        value=A_h,
        V=V,
        T=T,
    )
    sheet.step("Hard-projectile displacement", mech.hard_displacement, value=D_h, V=V, T=T)
    sheet.step("Hard-projectile reaction force", mech.inertia_force, value=F_h, M=case.target.mass, A=A_h)
    sheet.report(RESULTS["hard_acceleration"], A_h)
    sheet.report(RESULTS["hard_displacement"], D_h)
    sheet.report(RESULTS["hard_force"], F_h)


def _simplified(sheet: CaseSheet, case: ImpactCase, result: ImpactResult) -> None:
    """The paper's simplified model: Section 4 (hard) or the generalised model of Section 5 (soft)."""
    M, V, T, Tm, s = case.target.mass, result.V, result.target.T, result.Tm, result.simplified
    if Tm is None:
        sheet.model = "Hard projectile (Section 4) and the rigid-contact time history"
    else:
        sheet.step(
            "Force cap of the soft projectile (radial line for T_m meets the hyperbola)",
            mech.peak_force_cap,
            value=s.F_cap,
            M=M,
            V=V,
            Tm=Tm,
        )
        sheet.report(RESULTS["peak_force_cap"], s.F_cap)
        sheet.step(
            "Generalised model: the force capped where T ≤ T_m, the hard-model force where T > T_m",
            mech.generalised_force,
            value=s.F,
            M=M,
            V=V,
            T=T,
            Tm=Tm,
        )
        if s.capped:
            sheet.step("Displacement under the capped force", mech.capped_displacement, value=s.D, F=s.F_cap, M=M, T=T)
            sheet.model = "Generalised model (Section 5, T ≤ Tm: flat cap) and the 2DOF time history"
        else:
            sheet.model = "Generalised model (Section 5, T > Tm: hard-model values) and the 2DOF time history"
    sheet.step("Kinetic energy delivered to the target", mech.kinetic_energy, value=s.energy, M=M, V=V)
    if s.strain_energy is not None:
        sheet.step(
            "Energy check: strain energy at the simplified model's point",
            mech.strain_energy,
            value=s.strain_energy,
            F=s.F,
            D=s.D,
            note="equals ½MV² for a linear target (Eq. 3 is A·Δ = V²)",
        )


def _design(sheet: CaseSheet, case: ImpactCase, result: ImpactResult) -> None:
    design = result.design
    record_design(sheet, case, design)
    sheet.report(RESULTS["acceleration"], design.A)
    sheet.report(RESULTS["displacement"], design.D)
    sheet.report(RESULTS["reaction_force"], design.F, label=MEMBER_FORCE_LABEL if case.target.member else None)
    sheet.report(RESULTS["governing_model"], design.governing_model)
    if not case.target.given("damping"):
        sheet.notes.append("Damping ζ = 5 % (default): used by the time history, not by the simplified models.")


def _nonlinear(sheet: CaseSheet, case: ImpactCase, result: ImpactResult) -> None:
    M, V, nl = case.target.mass, result.V, result.nonlinear
    mv2 = Quantity.from_si(M * V**2, "J", "J").latex()
    sheet.record(  # a solve on the given backbone (mechanics.backbone_demand_intersection): no closed form
        "Non-linear target: displacement where the backbone meets the demand hyperbola",
        Ref(PAPER, "Section 4, Figure 8b (linearisation)"),
        rf"F(\Delta)\,\Delta = M V^2 = {mv2}",
        Quantity.from_si(nl.D, "m", "mm"),
        symbol=r"\Delta",
        note="the paper's linearisation: the secant through the point meets Eq. (3)",
    )
    sheet.record(  # a look-up on the given backbone
        "Non-linear target: force on the backbone at that displacement",
        "Capacity backbone (given), interpolated",
        r"F(\Delta)",
        Quantity.from_si(nl.F, "N"),
        symbol="F",
    )
    half = Quantity.from_si(0.5 * M * V**2, "J", "J").latex()
    sheet.record(  # a solve on the given backbone (mechanics.backbone_energy_displacement)
        "Non-linear target: displacement at which the area under the backbone equals ½MV²",
        "Energy balance (work of the backbone = kinetic energy)",
        rf"\int_0^{{\Delta}} F\,d\Delta = \tfrac{{1}}{{2}} M V^2 = {half}",
        Quantity.from_si(nl.D_energy, "m", "mm"),
        symbol=r"\Delta_E",
        note="an alternative estimate; for a softening (concave) backbone it is the smaller of the two",
    )
    sheet.report(RESULTS["nonlinear_displacement"], nl.D)
    sheet.report(RESULTS["nonlinear_force"], nl.F)
    sheet.report(RESULTS["energy_displacement"], nl.D_energy)
