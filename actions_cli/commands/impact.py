"""`actions impact`: a projectile or falling object striking a target (paper Sections 4–5).

Turns a validated :class:`~actions_cli.cases.impact.ImpactCase` into a
:class:`~actions_cli.sheet.CaseSheet`: inputs, numbered steps, results, warnings, figures.
"""

from __future__ import annotations

import math

from actions_cli.cases.impact import ImpactCase, Projectile
from actions_cli.errors import CalculationError
from actions_cli.formula import formula
from actions_cli.mechanics import impact as mech
from actions_cli.sheet import CaseSheet, FigureSpec, Quantity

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
    "acceleration": "m/s^2",
    "displacement": "mm",
    "reaction_force": "kN",
    "nonlinear_displacement": "mm",
    "nonlinear_force": "kN",
    "energy_displacement": "mm",
    "th_reaction_force": "kN",
    "th_displacement": "mm",
    "th_contact_force": "kN",
    "th_time_of_peak_reaction": "s",
}

SUMMARY_KEYS = ("target_velocity", "acceleration", "displacement", "reaction_force")

CASE_MODEL = ImpactCase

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
    K = f / d
    sheet.record(
        "Target stiffness: initial slope of the capacity backbone",
        "Capacity backbone, first segment",
        r"K = F_1/\Delta_1",
        Quantity.from_si(K, "N/m"),
        note="no period or stiffness given",
        symbol="K",
    )
    T = sheet.step("Target natural period", mech.natural_period, M=t.mass, K=K)
    return T, K


def build(case: ImpactCase) -> CaseSheet:
    """The calculation sheet of one impact case."""
    p, t = case.projectile, case.target
    sheet = CaseSheet(name=case.name, command=COMMAND)
    _inputs(sheet, case)
    m, M, nu = p.mass, t.mass, p.restitution

    if p.velocity is not None:
        v0 = p.velocity
    else:
        v0 = sheet.step(
            "Impact velocity of the falling object", mech.drop_velocity, h=p.drop_height, g=mech.STANDARD_GRAVITY
        )
    sheet.result("impact_velocity", "Impact velocity V_o", v0, "m/s")

    V = sheet.step(
        "Velocity of the target after impact (momentum transfer)", mech.target_velocity, m=m, nu=nu, v0=v0, M=M
    )
    if nu == 0 and m <= LIGHT_PROJECTILE_RATIO * M:
        sheet.step(
            "Simplified momentum transfer (m ≪ M, no rebound) — for comparison only",
            mech.target_velocity_light_projectile,
            m=m,
            M=M,
            v0=v0,
            note="Eq. (4b) applies; the design uses Eq. (4a)",
        )
    sheet.result("target_velocity", "Target velocity V", V, "m/s")

    T, K = _target_stiffness(sheet, case)
    sheet.result("target_period", "Target period T", T, "s")

    Tm = None
    if p.is_soft:
        if p.stiffness is not None:
            Tm = sheet.step("Natural period of the projectile", mech.projectile_period, m=m, k=p.stiffness)
        else:
            Tm = p.period
            sheet.step(
                "Contact stiffness of the projectile (from its period)",
                mech.stiffness_from_period,
                M=m,
                T=Tm,
                ref="Unified model, Eq. (5) rearranged",
            )
        sheet.result("projectile_period", "Projectile period T_m", Tm, "s")

    A_h = sheet.step(
        "Hard-projectile acceleration (capacity line meets the demand hyperbola)", mech.hard_acceleration, V=V, T=T
    )
    D_h = sheet.step("Hard-projectile displacement", mech.hard_displacement, V=V, T=T)
    F_h = sheet.step("Hard-projectile reaction force", mech.inertia_force, M=M, A=A_h)
    sheet.result("hard_acceleration", "Hard model acceleration", A_h, "m/s^2")
    sheet.result("hard_displacement", "Hard model displacement", D_h, "m", "mm")
    sheet.result("hard_force", "Hard model force", F_h, "N")

    A, D, F = A_h, D_h, F_h
    if Tm is not None:
        F_cap = sheet.step(
            "Force cap of the soft projectile (radial line for T_m meets the hyperbola)",
            mech.peak_force_cap,
            M=M,
            V=V,
            Tm=Tm,
        )
        sheet.result("peak_force_cap", "Force cap F_peak", F_cap, "N")
        if T <= Tm:
            F = F_cap
            A = F_cap / M
            D = sheet.step("Displacement under the capped force", mech.capped_displacement, F=F_cap, M=M, T=T)
            sheet.record(
                "Governing branch: T ≤ T_m, the force is capped",
                "Unified model, Section 5, Figure 13",
                r"F = F_{peak}",
                Quantity.from_si(F, "N"),
            )
            sheet.model = "Generalised model, soft projectile with T ≤ Tm (Section 5): flat cap governs"
            sheet.warn(
                f"T = {T:.3g} s ≤ Tm = {Tm:.3g} s: the force is capped by the projectile's softness "
                "(Section 5). The paper derived the cap from 2DOF analyses with m ≪ M; check it "
                "against a time history when the projectile is not light."
            )
        else:
            sheet.record(
                "Governing branch: T > T_m, the hard-projectile values govern",
                "Unified model, Section 5, Figure 13",
                r"F = M \frac{2\pi}{T} V",
                Quantity.from_si(F, "N"),
            )
            sheet.model = "Generalised model, soft projectile with T > Tm (Section 5): hard-model values govern"
    else:
        sheet.model = "Hard projectile (Section 4): instantaneous momentum transfer"

    E = sheet.step("Kinetic energy delivered to the target", kinetic_energy, M=M, V=V)
    if Tm is None or T > Tm:
        U = sheet.step(
            "Energy check: strain energy at the design point",
            strain_energy,
            F=F,
            D=D,
            note="equals ½MV² for a linear target (Eq. 3 is A·Δ = V²)",
        )
        if not math.isclose(U, E, rel_tol=1e-9):  # pragma: no cover - guards the algebra above
            raise CalculationError(f"energy check failed: ½FΔ = {U} J but ½MV² = {E} J")

    sheet.result("acceleration", "Design acceleration A", A, "m/s^2")
    sheet.result("displacement", "Design displacement Δ", D, "m", "mm")
    sheet.result("reaction_force", "Design reaction force F", F, "N")

    th = _time_history(sheet, case, v0=v0, K=K, F=F) if Tm is not None else None
    if Tm is None:
        sheet.notes.append(
            "Hard projectile: the two-degree-of-freedom time history needs a contact "
            "stiffness (the hard model is its k → ∞ limit) and is not run."
        )

    nonlinear = _nonlinear(sheet, case, V) if t.capacity is not None else None
    if nonlinear is not None:
        sheet.model += "; non-linear target by its capacity backbone (Figure 8b)"

    if m > LIGHT_PROJECTILE_RATIO * M:
        sheet.warn(
            f"m/M = {m / M:.3g}: the projectile is not small compared with the target. Eq. (4a) "
            "still holds, but the generalised model's cap can be unconservative for a heavy "
            "projectile on a stiff target (provisions: applicability of the generalised model)."
        )
    if not t.given("damping"):
        sheet.notes.append("Damping ζ = 5 % (default) is not used by the simplified models.")

    extra = [] if th is None else [(float(th.displacement), float(th.reaction_force) / M, "2DOF peak reaction")]
    sheet.figures.append(
        FigureSpec(
            "action-diagram",
            "Acceleration–displacement action diagram: demand hyperbola A·Δ = V², capacity line, design point",
            lambda: _figure(
                V=V, M=M, T=T, Tm=Tm, design=(D, A), hard=(D_h, A_h), case=case, nonlinear=nonlinear, extra=extra
            ),
        )
    )
    if case.sweep is not None:
        from actions_cli.commands import impact_sweep

        impact_sweep.add_to_sheet(sheet, case, v0)
    if th is not None:
        sheet.figures.append(
            FigureSpec(
                "time-history",
                "Two-degree-of-freedom time history: contact force, reaction force and target displacement",
                lambda: _time_history_figure(case, v0=v0, K=K, peaks=th),
            )
        )
    return sheet


@formula(
    ref="Comparison of the generalised model with the 2DOF time history",
    latex=r"r = F / F_{2DOF}",
    subst=r"<F> / <F2>",
    units={"F": "N", "F2": "N"},
    result_unit="",
)
def force_ratio(F, F2):
    """Ratio of the generalised model's force to the 2DOF peak reaction (> 1: conservative)."""
    return F / F2


def _time_history(sheet: CaseSheet, case: ImpactCase, *, v0: float, K: float, F: float):
    """The two-degree-of-freedom time history of a soft projectile (Section 5, Figure 9)."""
    from actions_cli.mechanics import twodof

    p, t = case.projectile, case.target
    k = p.stiffness if p.stiffness is not None else mech.stiffness_from_period(p.mass, p.period)
    sheet.step(
        "Dashpot of the target's support (2DOF model)", twodof.dashpot_coefficient, zeta=t.damping, K=K, M=t.mass
    )
    peaks = twodof.peaks(p.mass, k, t.mass, K, t.damping, v0, case.time_history.duration)
    ref = "Unified model, Section 5, Figure 9: 2DOF model solved exactly phase by phase"
    run = (
        f"m = {p.mass:g} kg, k = {k / 1e3:.4g} kN/m, M = {t.mass:g} kg, K = {K / 1e3:.4g} kN/m, "
        f"ζ = {t.damping * 100:.3g} %, V0 = {v0:.4g} m/s"
    )
    sheet.record(
        "2DOF time history: peak reaction force K·x",
        ref,
        r"F_{2DOF} = \max_t K\,x(t)",
        Quantity.from_si(float(peaks.reaction_force), "N"),
        symbol="F_{2DOF}",
        note=run,
    )
    sheet.record(
        "2DOF time history: time of the peak reaction",
        ref,
        r"t_{peak}",
        Quantity.from_si(float(peaks.time_of_peak_reaction), "s"),
        symbol="t_{peak}",
    )
    sheet.record(
        "2DOF time history: peak contact force",
        ref,
        r"P_{max} = \max_t k\,(x_m - x)",
        Quantity.from_si(float(peaks.contact_force), "N"),
        symbol="P_{max}",
    )
    sheet.record(
        "2DOF time history: peak target displacement",
        ref,
        r"\Delta_{2DOF} = \max_t x(t)",
        Quantity.from_si(float(peaks.displacement), "m", "mm"),
        symbol=r"\Delta_{2DOF}",
    )
    sheet.result("th_reaction_force", "2DOF peak reaction", float(peaks.reaction_force), "N")
    sheet.result("th_displacement", "2DOF peak displacement", float(peaks.displacement), "m", "mm")
    sheet.result("th_contact_force", "2DOF peak contact force", float(peaks.contact_force), "N")
    sheet.result("th_time_of_peak_reaction", "2DOF time of peak reaction", float(peaks.time_of_peak_reaction), "s")
    F2 = float(peaks.reaction_force)
    ratio = sheet.step("Generalised model against the 2DOF time history", force_ratio, F=F, F2=F2)
    if ratio < 1.0:
        F_elastic = _generalised_force_elastic(sheet, case, v0=v0, K=K) if p.restitution < 1.0 else F
        if F_elastic < F2:
            sheet.warn(
                f"The generalised model's force ({F / 1e3:.4g} kN) is below the 2DOF peak reaction "
                f"({F2 / 1e3:.4g} kN; ratio {ratio:.3g}), even with ν = 1 as in the elastic 2DOF contact "
                f"({F_elastic / 1e3:.4g} kN): the simplified model is unconservative here (heavy "
                "projectile or stiff target). Design for the 2DOF value."
            )
        else:
            sheet.warn(
                f"The generalised model's force ({F / 1e3:.4g} kN, with ν = {p.restitution:g}) is below "
                f"the 2DOF peak reaction ({F2 / 1e3:.4g} kN; ratio {ratio:.3g}). The 2DOF contact spring is "
                "elastic — the projectile rebounds as if ν = 1 — and with ν = 1 the generalised model gives "
                f"{F_elastic / 1e3:.4g} kN, above the 2DOF value: the difference is the restitution, not "
                "the model. Judge which restitution the contact really has."
            )
    sheet.notes.append(
        "2DOF model (Section 5, Figure 9): the contact spring k acts in compression only and is elastic, "
        "so the time history does not use ν; the target's dashpot c = 2ζ√(KM) acts in parallel with K. "
        f"The run ends at {float(peaks.end_time) * 1e3:.4g} ms"
        + (
            " (the duration given)."
            if case.time_history.duration
            else ", the target's first displacement peak after the last separation."
        )
    )
    return peaks


def _generalised_force_elastic(sheet: CaseSheet, case: ImpactCase, *, v0: float, K: float) -> float:
    """The generalised model's force with ν = 1, like for like with the elastic 2DOF contact."""
    p, t = case.projectile, case.target
    V1 = sheet.step(
        "Target velocity with ν = 1 (as the elastic 2DOF contact)",
        mech.target_velocity,
        m=p.mass,
        nu=1.0,
        v0=v0,
        M=t.mass,
        note="for the comparison with the time history only",
    )
    Tm = mech.projectile_period(p.mass, p.stiffness) if p.stiffness is not None else p.period
    T = mech.natural_period(t.mass, K)
    A, _ = mech.generalised_response(V1, T, Tm)
    F1 = float(t.mass * A)
    sheet.record(
        "Generalised model's force with ν = 1",
        "Unified model, Section 5, Figure 13",
        r"F_{\nu=1} = M\,\frac{2\pi}{\max(T, T_m)}\,V_{\nu=1}",
        Quantity.from_si(F1, "N"),
        symbol=r"F_{\nu=1}",
    )
    return F1


def _time_history_figure(case: ImpactCase, *, v0: float, K: float, peaks) -> str:
    import numpy as np

    from actions_cli.mechanics import twodof
    from actions_cli.report import figures

    p, t = case.projectile, case.target
    k = p.stiffness if p.stiffness is not None else mech.stiffness_from_period(p.mass, p.period)
    end = float(case.time_history.duration or 1.25 * float(peaks.end_time))
    times = np.linspace(0.0, end, 1201)
    h = twodof.time_history(p.mass, k, t.mass, K, t.damping, v0, times)
    return figures.time_history_figure(
        t=times,
        contact_force=h["contact_force"],
        reaction_force=h["reaction_force"],
        displacement=h["x_target"],
        peak_reaction=(float(peaks.time_of_peak_reaction), float(peaks.reaction_force)),
        peak_contact=(float(peaks.time_of_peak_contact), float(peaks.contact_force)),
    )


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
    sheet.record(
        "Non-linear target: displacement where the backbone meets the demand hyperbola",
        "Unified model, Section 4, Figure 8b (linearisation)",
        rf"F(\Delta)\,\Delta = M V^2 = {mv2}",
        Quantity.from_si(D_nl, "m", "mm"),
        symbol=r"\Delta",
        note="the paper's linearisation: the secant through the point meets Eq. (3)",
    )
    sheet.record(
        "Non-linear target: force on the backbone at that displacement",
        "Capacity backbone (given), interpolated",
        r"F(\Delta)",
        Quantity.from_si(F_nl, "N"),
        symbol="F",
    )
    half = Quantity.from_si(0.5 * t.mass * V**2, "J", "J").latex()
    sheet.record(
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


def _figure(*, V, M, T, Tm, design, hard, case: ImpactCase, nonlinear, extra) -> str:
    from actions_cli.report import figures

    capacity = None
    if case.target.capacity is not None:
        capacity = [(d, f / M) for d, f in case.target.capacity]
    return figures.impact_action_diagram(
        V=V,
        T=T,
        Tm=Tm,
        M=M,
        design=design,
        hard=hard,
        capacity=capacity,
        nonlinear=None if nonlinear is None else (nonlinear[0], nonlinear[1] / M),
        energy_displacement=None if nonlinear is None else nonlinear[2],
        extra_points=extra,
    )
