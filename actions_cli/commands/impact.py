"""`actions impact`: a projectile or falling object striking a target (paper Sections 4–5).

Turns a validated :class:`~actions_cli.cases.impact.ImpactCase` into a
:class:`~actions_cli.sheet.CaseSheet`: inputs, numbered steps, results, warnings, figures.
"""

from __future__ import annotations

import math

from actions_cli.cases.impact import ImpactCase, Projectile
from actions_cli.commands import TEXT, Command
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


def build(case: ImpactCase) -> CaseSheet:
    """The calculation sheet of one impact case."""
    p, t = case.projectile, case.target
    sheet = CaseSheet(name=case.name, command=COMMAND)
    _inputs(sheet, case)
    v0, V = _momentum(sheet, case)
    T, K = _target_stiffness(sheet, case)
    sheet.result("target_period", "Target period T", T, "s")
    Tm = _projectile_period(sheet, p)
    hard = _hard_model(sheet, M=t.mass, V=V, T=T)
    A, D, F = _simplified(sheet, case, V=V, T=T, Tm=Tm, hard=hard)
    sheet.result("simplified_force", "Simplified model force", F, "N")
    th = _time_history(sheet, case, v0=v0, K=K)
    A, D, F = _design_values(sheet, case, simplified=(A, D, F), th=th)
    nonlinear = _nonlinear(sheet, case, V) if t.capacity is not None else None
    if nonlinear is not None:
        sheet.model += "; non-linear target by its capacity backbone (Figure 8b)"
    if p.mass > LIGHT_PROJECTILE_RATIO * t.mass:
        sheet.notes.append(
            f"m/M = {p.mass / t.mass:.3g}: the projectile is not small compared with the target. Eq. (4a) still "
            "holds, but the paper's simplified models were derived for m ≪ M (Sections 4 and 5); the time "
            "history, which does not assume it, is part of the design envelope."
        )
    _add_figures(sheet, case, v0=v0, V=V, T=T, Tm=Tm, design=(D, A), hard=hard, nonlinear=nonlinear, th=th)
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


def _add_figures(sheet: CaseSheet, case: ImpactCase, *, v0, V, T, Tm, design, hard, nonlinear, th) -> None:
    """The action diagram, the sweep's charts (if any) and the time history."""
    M = case.target.mass
    extra = [(th.displacement, th.reaction_force / M, "time-history peak reaction")]
    A_h, D_h, _ = hard
    sheet.figures.append(
        FigureSpec(
            "action-diagram",
            "Acceleration–displacement action diagram: demand hyperbola A·Δ = V², capacity line, design point",
            lambda: _figure(
                V=V, M=M, T=T, Tm=Tm, design=design, hard=(D_h, A_h), case=case, nonlinear=nonlinear, extra=extra
            ),
        )
    )
    if case.sweep is not None:
        from actions_cli.commands import impact_sweep

        impact_sweep.add_to_sheet(sheet, case, v0)
    sheet.figures.append(
        FigureSpec(
            "time-history",
            "Time history of the impact (2DOF model, contact honouring ν): reaction force, target displacement "
            + ("and contact force" if case.projectile.is_soft else "(rigid contact: the impacts are impulses)"),
            lambda: _time_history_figure(case, th),
        )
    )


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


def _contact_note(case: ImpactCase) -> tuple[str, str]:
    """Title and statement of the contact law the time history uses."""
    nu = case.projectile.restitution
    if not case.projectile.is_soft:
        return (
            "rigid-contact limit (2DOF)",
            "Rigid contact (the limit k → ∞ of the 2DOF model of Section 5, Figure 9): each impact is "
            f"instantaneous, conserves momentum and reverses the relative velocity times ν = {nu:g} (Newton's "
            "restitution, as in Eq. 4a); with ν = 0 the bodies move together on K with mass m + M while the "
            "contact force m(Kx + cẋ)/(m + M) is compressive, then separate. Every impact is found.",
        )
    law = (
        "the elastic contact spring k of the paper"
        if nu == 1.0
        else f"loading along k; unloading and reloading along k/ν² = {1 / nu**2:.4g}·k from the permanent "
        "indentation δmax(1 − ν²), which returns the fraction ν² of the stored energy (an isolated impact on a "
        "rigid wall rebounds with exactly ν)"
        if nu > 0.0
        else "loading along k and rigid unloading (ν = 0): the bodies then move together while the contact "
        "force is compressive and below k·δmax"
    )
    return (
        "time history (2DOF)",
        "2DOF model (Section 5, Figure 9) with a compression-only bilinear hysteretic contact that honours the "
        f"restitution ν = {nu:g}: {law}.",
    )


def _time_history(sheet: CaseSheet, case: ImpactCase, *, v0: float, K: float):
    """The time history of the impact: rigid contact (hard) or hysteretic contact (soft), exact."""
    from actions_cli.mechanics import contact, twodof

    p, t = case.projectile, case.target
    sheet.step(
        "Dashpot of the target's support (2DOF model)", twodof.dashpot_coefficient, zeta=t.damping, K=K, M=t.mass
    )
    duration = case.time_history.duration
    try:
        if p.is_soft:
            k = _contact_stiffness(p)
            run = contact.hysteretic_contact(p.mass, k, t.mass, K, t.damping, v0, p.restitution, duration)
        else:
            run = contact.rigid_contact(p.mass, t.mass, K, t.damping, v0, p.restitution, duration)
    except contact.IncompleteRunError as exc:
        raise CalculationError(f"{exc}; no peak is reported") from None
    name, law = _contact_note(case)
    _record_run(sheet, case, run, name=name, K=K, v0=v0)
    sheet.result("th_reaction_force", "Time-history peak reaction", run.reaction_force, "N")
    sheet.result("th_displacement", "Time-history peak displacement", run.displacement, "m", "mm")
    if p.is_soft:
        sheet.result("th_contact_force", "Time-history peak contact force", run.contact_force, "N")
    sheet.result("th_time_of_peak_reaction", "Time of the peak reaction", run.time_of_peak_reaction, "s")
    sheet.result("th_reaction_force_min", "Largest reverse (rebound) reaction", run.reaction_force_min, "N")
    if not run.peak_found:
        sheet.warn(
            f"The time history ends at {run.end_time:.4g} s (the duration given) before the target's first "
            "displacement peak: its values are those at the end of the duration, not peaks. Lengthen "
            "time_history.duration or omit it."
        )
    end = (
        " (the duration given)."
        if duration
        else ", once the projectile cannot reach the target again and the target has passed its first peak "
        "and its first reverse peak after the last separation."
    )
    sheet.notes.append(
        f"{law} The target's dashpot c = 2ζ√(KM) acts in parallel with K; {run.contacts} contact(s). "
        f"The run ends at {run.end_time * 1e3:.4g} ms{end}"
    )
    return run


def _record_run(sheet: CaseSheet, case: ImpactCase, run, *, name: str, K: float, v0: float) -> None:
    """The time history's peaks as steps (exact values of the run; the rule is each step's symbol)."""
    p, t = case.projectile, case.target
    ref = "Unified model, Section 5, Figure 9: 2DOF model solved exactly phase by phase"
    run_text = f"m = {p.mass:g} kg, M = {t.mass:g} kg, K = {K / 1e3:.4g} kN/m, ζ = {t.damping * 100:.3g} %, "
    run_text += f"V0 = {v0:.4g} m/s, ν = {p.restitution:g}"
    if p.is_soft:
        run_text += f", k = {_contact_stiffness(p) / 1e3:.4g} kN/m"
    records = [
        ("peak reaction force K·x", r"F_{TH} = \max_t K\,x(t)", run.reaction_force, "N", None, "F_{TH}"),
        ("time of the peak reaction", r"t_{peak}", run.time_of_peak_reaction, "s", None, "t_{peak}"),
        ("peak target displacement", r"\Delta_{TH} = \max_t x(t)", run.displacement, "m", "mm", r"\Delta_{TH}"),
        (
            "largest reverse (rebound) reaction",
            r"F_{TH,min} = \min_t K\,x(t)",
            run.reaction_force_min,
            "N",
            None,
            r"F_{TH,min}",
        ),
    ]
    if p.is_soft:
        records.insert(2, ("peak contact force", r"P_{max} = \max_t P(t)", run.contact_force, "N", None, "P_{max}"))
    for i, (what, latex, value, unit, display, symbol) in enumerate(records):
        sheet.record(  # a peak of the exact time history: no closed form to substitute
            f"{name[0].upper()}{name[1:]}: {what}",
            ref,
            latex,
            Quantity.from_si(value, unit, display),
            symbol=symbol,
            note=run_text if i == 0 else "",
        )


def _contact_stiffness(p: Projectile) -> float:
    return p.stiffness if p.stiffness is not None else float(mech.stiffness_from_period(p.mass, p.period))


def _design_values(sheet: CaseSheet, case: ImpactCase, *, simplified, th) -> tuple[float, float, float]:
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
    history = design_value.ModelValue("time-history", _contact_note(case)[0], "F_{TH}", th.reaction_force)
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


def _time_history_figure(case: ImpactCase, run) -> str:
    import numpy as np

    from actions_cli.report.figures import impact as figures

    end = float(case.time_history.duration or 1.25 * run.end_time)
    times = np.linspace(0.0, end, 1201)
    h = run.time_history(times)
    soft = case.projectile.is_soft
    return figures.time_history_figure(
        figures.TimeHistoryData(
            t=times,
            contact_force=h["contact_force"] if soft else None,
            reaction_force=h["reaction_force"],
            displacement=h["x_target"],
            peak_reaction=(run.time_of_peak_reaction, run.reaction_force),
            peak_contact=(run.time_of_peak_contact, run.contact_force) if soft else None,
            rebound=(run.time_of_min_reaction, run.reaction_force_min),
        )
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


def _figure(*, V, M, T, Tm, design, hard, case: ImpactCase, nonlinear, extra) -> str:
    from actions_cli.report.figures import impact as figures

    capacity = None
    if case.target.capacity is not None:
        capacity = [(d, f / M) for d, f in case.target.capacity]
    return figures.impact_action_diagram(
        figures.ActionDiagramData(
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
    )


DEFINITION = Command(COMMAND, ImpactCase, RESULT_KEYS, SUMMARY_KEYS, build)
"""The command as the runner sees it (actions_cli.commands.Command)."""
