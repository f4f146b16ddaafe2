"""`actions impact`: a projectile or falling object striking a target (paper Sections 4–5).

Turns a validated :class:`~actions_cli.cases.impact.ImpactCase` into a
:class:`~actions_cli.sheet.CaseSheet`: inputs, numbered steps, results, warnings, figures.

Layout: this module holds the command's contract (result keys, :data:`DEFINITION`), the
inputs, momentum transfer and the paper's simplified models (Sections 4 and 5); the time
history with contact honouring ν is :mod:`.time_history`, the design values (envelope or
``design_model``) :mod:`.design`, the figures :mod:`.figures`, design-chart sweeps :mod:`.sweep`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from actions_cli.cases.impact import ImpactCase, Projectile
from actions_cli.commands import TEXT, Command
from actions_cli.errors import CalculationError
from actions_cli.formula import formula
from actions_cli.mechanics import impact as mech
from actions_cli.sheet import CaseSheet, Quantity

from .design import design_values
from .figures import add_figures
from .time_history import run_time_history

COMMAND = "impact"

RESULT_KEYS = {  # result key → the unit it is reported in (commands.RESULT_KEYS_DOC)
    "impact_velocity": "m/s",
    "target_velocity": "m/s",
    "target_period": "s",
    "projectile_period": "s",
    "hard_acceleration": "m/s^2",
    "hard_displacement": "mm",
    "hard_force": "kN",
    "peak_force_cap": "kN",
    "simplified_force": "kN",
    "acceleration": "m/s^2",
    "displacement": "mm",
    "reaction_force": "kN",
    "governing_model": TEXT,
    "nonlinear_displacement": "mm",
    "nonlinear_force": "kN",
    "energy_displacement": "mm",
    "th_reaction_force": "kN",
    "th_displacement": "mm",
    "th_contact_force": "kN",
    "th_time_of_peak_reaction": "s",
    "th_reaction_force_min": "kN",
}

SUMMARY_KEYS = ("target_velocity", "acceleration", "displacement", "reaction_force")


@dataclass(frozen=True)
class ImpactSolution:
    """The impact case's values in SI units, for other commands (the seismic unified view)."""

    target_velocity: float  # V [m/s], Eq. (4a)
    projectile_period: float | None  # Tm [s] (None: a hard projectile)
    design_force: float  # the design reaction F [N]
    design_displacement: float  # Δ [m]
    th_force: float  # the time history's peak reaction [N]
    th_displacement: float  # [m]
    governing_model: str


LIGHT_PROJECTILE_RATIO = 0.1  # "an order of magnitude smaller" (Section 4, Eq. 4b)


@formula(
    ref="Kinetic energy of the target after impact",
    latex=r"E = \tfrac{1}{2} M V^2",
    subst=r"\tfrac{1}{2} \times <M> \times (<V>)^2",
    units={"M": "kg", "V": "m/s"},
    result_unit="J",
    display="J",
)
def kinetic_energy(M, V):
    """½MV²: the area of the triangle under the capacity line at the design point (Section 3)."""
    return 0.5 * M * V**2


@formula(
    ref="Strain energy of a linear target (Section 3, Figure 7)",
    latex=r"U = \tfrac{1}{2} F \Delta",
    subst=r"\tfrac{1}{2} \times <F> \times <D>",
    units={"F": "N", "D": "m"},
    result_unit="J",
    display="J",
    show={"D": "mm"},
)
def strain_energy(F, D):
    """½FΔ of a linear target at its peak displacement."""
    return 0.5 * F * D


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
    t = case.target
    projectile_inputs(sheet, case.projectile)
    sheet.given("M", "target effective mass", t.mass, "kg")
    if t.period is not None:
        sheet.given("T", "target natural period", t.period, "s")
    if t.stiffness is not None:
        sheet.given("K", "target stiffness", t.stiffness, "N/m")
    sheet.given(
        r"\zeta", "target damping ratio", t.damping, "", "given" if t.given("damping") else "default", display="%"
    )
    if t.capacity is not None:
        points = "; ".join(
            f"({Quantity.from_si(d, 'm', 'mm').text(6, True)}, {Quantity.from_si(f, 'N').text(6, True)})"
            for d, f in t.capacity
        )
        sheet.given_text("F(\\Delta)", "capacity backbone (Δ, F)", points)


def _target_stiffness(sheet: CaseSheet, case: ImpactCase) -> tuple[float, float]:
    t = case.target
    if t.period is not None:
        K = sheet.step("Target stiffness from its period", mech.stiffness_from_period, M=t.mass, T=t.period)
        return t.period, K
    if t.stiffness is not None:
        T = sheet.step("Target natural period", mech.natural_period, M=t.mass, K=t.stiffness)
        return T, t.stiffness
    d, f = t.capacity[1]  # type: ignore[index]
    K = sheet.step(
        "Target stiffness: initial slope of the capacity backbone",
        mech.initial_stiffness,
        F1=f,
        D1=d,
        note="no period or stiffness given",
    )
    T = sheet.step("Target natural period", mech.natural_period, M=t.mass, K=K)
    return T, K


def build(case: ImpactCase, sheet: CaseSheet | None = None) -> CaseSheet:
    """The calculation sheet of one impact case (recorded on ``sheet`` if one is given)."""
    p, t = case.projectile, case.target
    sheet = sheet if sheet is not None else CaseSheet(name=case.name, command=COMMAND)
    _inputs(sheet, case)
    v0, V = _momentum(sheet, case)
    T, K = _target_stiffness(sheet, case)
    sheet.result("target_period", "Target period T", T, "s")
    Tm = _projectile_period(sheet, p)
    hard = _hard_model(sheet, M=t.mass, V=V, T=T)
    A, D, F = _simplified(sheet, case, V=V, T=T, Tm=Tm, hard=hard)
    sheet.result("simplified_force", "Simplified model force", F, "N")
    th = run_time_history(sheet, case, v0=v0, K=K)
    A, D, F = design_values(sheet, case, simplified=(A, D, F), th=th)
    nonlinear = _nonlinear(sheet, case, V) if t.capacity is not None else None
    if nonlinear is not None:
        sheet.model += "; non-linear target by its capacity backbone (Figure 8b)"
    if p.mass > LIGHT_PROJECTILE_RATIO * t.mass:
        sheet.notes.append(
            f"m/M = {p.mass / t.mass:.3g}: the projectile is not small compared with the target. Eq. (4a) still "
            "holds, but the paper's simplified models were derived for m ≪ M (Sections 4 and 5); the time "
            "history, which does not assume it, is part of the design envelope."
        )
    add_figures(sheet, case, v0=v0, V=V, T=T, Tm=Tm, design=(D, A), hard=hard, nonlinear=nonlinear, th=th)
    governing = sheet.results["governing_model"].value
    sheet.solution = ImpactSolution(V, Tm, F, D, th.reaction_force, th.displacement, governing)  # type: ignore[arg-type]
    return sheet


def _momentum(sheet: CaseSheet, case: ImpactCase) -> tuple[float, float]:
    """Impact velocity V0 (given, or from the drop height) and the target's velocity V (Eq. 4a)."""
    p, M = case.projectile, case.target.mass
    if p.velocity is not None:
        v0 = p.velocity
    else:
        v0 = sheet.step(
            "Impact velocity of the falling object", mech.drop_velocity, h=p.drop_height, g=mech.STANDARD_GRAVITY
        )
    sheet.result("impact_velocity", "Impact velocity V_o", v0, "m/s")
    V = sheet.step(
        "Velocity of the target after impact (momentum transfer)",
        mech.target_velocity,
        m=p.mass,
        nu=p.restitution,
        v0=v0,
        M=M,
    )
    if p.restitution == 0 and p.mass <= LIGHT_PROJECTILE_RATIO * M:
        sheet.step(
            "Simplified momentum transfer (m ≪ M, no rebound) — for comparison only",
            mech.target_velocity_light_projectile,
            m=p.mass,
            M=M,
            v0=v0,
            note="Eq. (4b) applies; the design uses Eq. (4a)",
        )
    sheet.result("target_velocity", "Target velocity V", V, "m/s")
    return v0, V


def _projectile_period(sheet: CaseSheet, p: Projectile) -> float | None:
    """Tm of a soft projectile (Eq. 5), or None for a hard one."""
    if not p.is_soft:
        return None
    if p.stiffness is not None:
        Tm = sheet.step("Natural period of the projectile", mech.projectile_period, m=p.mass, k=p.stiffness)
    else:
        Tm = p.period
        sheet.step(
            "Contact stiffness of the projectile (from its period)",
            mech.stiffness_from_period,
            M=p.mass,
            T=Tm,
            ref="Unified model, Eq. (5) rearranged",
        )
    sheet.result("projectile_period", "Projectile period T_m", Tm, "s")
    return Tm


def _hard_model(sheet: CaseSheet, *, M, V, T) -> tuple[float, float, float]:
    """Section 4: the capacity line meets the demand hyperbola (A, Δ, F)."""
    A_h = sheet.step(
        "Hard-projectile acceleration (capacity line meets the demand hyperbola)", mech.hard_acceleration, V=V, T=T
    )
    D_h = sheet.step("Hard-projectile displacement", mech.hard_displacement, V=V, T=T)
    F_h = sheet.step("Hard-projectile reaction force", mech.inertia_force, M=M, A=A_h)
    sheet.result("hard_acceleration", "Hard model acceleration", A_h, "m/s^2")
    sheet.result("hard_displacement", "Hard model displacement", D_h, "m", "mm")
    sheet.result("hard_force", "Hard model force", F_h, "N")
    return A_h, D_h, F_h


def _simplified(sheet: CaseSheet, case: ImpactCase, *, V, T, Tm, hard) -> tuple[float, float, float]:
    """The paper's simplified model: Section 4 (hard) or the generalised model of Section 5 (soft)."""
    M = case.target.mass
    A, D, F = hard
    if Tm is None:
        sheet.model = "Hard projectile (Section 4) and the rigid-contact time history"
    else:
        F_cap = sheet.step(
            "Force cap of the soft projectile (radial line for T_m meets the hyperbola)",
            mech.peak_force_cap,
            M=M,
            V=V,
            Tm=Tm,
        )
        sheet.result("peak_force_cap", "Force cap F_peak", F_cap, "N")
        F = sheet.step(
            "Generalised model: the force capped where T ≤ T_m, the hard-model force where T > T_m",
            mech.generalised_force,
            M=M,
            V=V,
            T=T,
            Tm=Tm,
        )
        A = F / M
        if T <= Tm:
            D = sheet.step("Displacement under the capped force", mech.capped_displacement, F=F_cap, M=M, T=T)
            sheet.model = "Generalised model (Section 5, T ≤ Tm: flat cap) and the 2DOF time history"
        else:
            sheet.model = "Generalised model (Section 5, T > Tm: hard-model values) and the 2DOF time history"
    E = sheet.step("Kinetic energy delivered to the target", kinetic_energy, M=M, V=V)
    if Tm is None or T > Tm:
        U = sheet.step(
            "Energy check: strain energy at the simplified model's point",
            strain_energy,
            F=F,
            D=D,
            note="equals ½MV² for a linear target (Eq. 3 is A·Δ = V²)",
        )
        if not math.isclose(U, E, rel_tol=1e-9):  # pragma: no cover - guards the algebra above
            raise CalculationError(f"energy check failed: ½FΔ = {U} J but ½MV² = {E} J")
    return A, D, F


def _nonlinear(sheet: CaseSheet, case: ImpactCase, V: float) -> tuple[float, float, float]:
    t = case.target
    d = [p[0] for p in t.capacity]  # type: ignore[union-attr]
    f = [p[1] for p in t.capacity]  # type: ignore[union-attr]
    D_nl, F_nl = (float(x) for x in mech.backbone_demand_intersection(d, f, t.mass, V))
    D_e = float(mech.backbone_energy_displacement(d, f, t.mass, V))
    if math.isnan(D_nl) or math.isnan(D_e):
        raise CalculationError(
            f"the demand (½MV² = {0.5 * t.mass * V**2:.4g} J) exceeds the capacity "
            f"backbone, which ends at {d[-1] * 1e3:.4g} mm, {f[-1] / 1e3:.4g} kN: extend the curve, or the "
            "target does not survive the impact"
        )
    mv2 = Quantity.from_si(t.mass * V**2, "J", "J").latex()
    sheet.record(  # a solve on the given backbone (mechanics.backbone_demand_intersection): no closed form
        "Non-linear target: displacement where the backbone meets the demand hyperbola",
        "Unified model, Section 4, Figure 8b (linearisation)",
        rf"F(\Delta)\,\Delta = M V^2 = {mv2}",
        Quantity.from_si(D_nl, "m", "mm"),
        symbol=r"\Delta",
        note="the paper's linearisation: the secant through the point meets Eq. (3)",
    )
    sheet.record(  # a look-up on the given backbone
        "Non-linear target: force on the backbone at that displacement",
        "Capacity backbone (given), interpolated",
        r"F(\Delta)",
        Quantity.from_si(F_nl, "N"),
        symbol="F",
    )
    half = Quantity.from_si(0.5 * t.mass * V**2, "J", "J").latex()
    sheet.record(  # a solve on the given backbone (mechanics.backbone_energy_displacement)
        "Non-linear target: displacement at which the area under the backbone equals ½MV²",
        "Energy balance (work of the backbone = kinetic energy)",
        rf"\int_0^{{\Delta}} F\,d\Delta = \tfrac{{1}}{{2}} M V^2 = {half}",
        Quantity.from_si(D_e, "m", "mm"),
        symbol=r"\Delta_E",
        note="an alternative estimate; for a softening (concave) backbone it is the smaller of the two",
    )
    sheet.result("nonlinear_displacement", "Non-linear displacement (linearisation)", D_nl, "m", "mm")
    sheet.result("nonlinear_force", "Non-linear force (linearisation)", F_nl, "N")
    sheet.result("energy_displacement", "Displacement by energy balance", D_e, "m", "mm")
    return D_nl, F_nl, D_e


DEFINITION = Command(COMMAND, ImpactCase, RESULT_KEYS, SUMMARY_KEYS, build)
"""The command as the runner sees it (actions_cli.commands.Command)."""
