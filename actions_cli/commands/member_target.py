"""A member target on the sheet (the target of `actions impact`, the pier of `actions
pier-collision`): its section, material, stiffness and effective masses at the impact point,
and the static action effects of the design force.

:func:`solve` gives the member's :class:`~actions_cli.mechanics.member_target.MemberSolution`
(pure, SI); :func:`record_member` lays it out, every derived property a referenced step;
:func:`solve_effects` and :func:`record_effects` do the same for the support reactions and
the largest moment under the design force. Nothing here computes a value the sheet shows
that ``solve`` did not.
"""

from __future__ import annotations

from dataclasses import dataclass

from actions_cli.citations import BIGGS, Cite, PAPER, PRZEMIENIECKI, ROARK, Ref, Refs
from actions_cli.cases.member import Member
from actions_cli.mechanics import beams, members, modes
from actions_cli.mechanics import impact as mech
from actions_cli.mechanics.member_target import Idealisation, MemberSolution, solve_member
from actions_cli.provisions import as3600
from actions_cli.results import ResultSpec, declare
from actions_cli.sheet import CaseSheet, FigureSpec, Quantity

RESULTS = declare(
    ResultSpec("target_stiffness", "Static stiffness at the impact point K", "kN/m", "N/m"),
    ResultSpec("target_mass", "Effective mass the design uses M", "kg"),
    ResultSpec("target_mass_rayleigh", "Rayleigh effective mass (static shape)", "kg"),
    ResultSpec("target_mass_modal", "Modal effective mass (fundamental mode)", "kg"),
    ResultSpec("target_stiffness_modal", "Modal stiffness K₁ = ω₁²M₁", "kN/m", "N/m"),
    ResultSpec("section_second_moment", "Second moment of area I", "mm^4", "m^4"),
    ResultSpec("section_area", "Section area A", "mm^2", "m^2"),
    ResultSpec("mass_per_length", "Mass per length μ", "kg/m"),
)
"""The member's results (both commands; the target period is each command's own)."""

EFFECT_RESULTS = declare(
    ResultSpec(
        "support_reactions",
        "Support reactions (from the first support)",
        ("kN",),
        "N",
        design_action=True,
        at="the supports",
    ),
    ResultSpec(
        "max_moment",
        "Largest bending moment (equivalent static)",
        "kN*m",
        "N*m",
        design_action=True,
        at="x = {max_moment_at} from the first support",
    ),
    ResultSpec("max_moment_at", "Position of the largest moment (from the first support)", "m"),
)
"""The static action effects of the design force (a member, or a lumped target with a lever arm)."""

MODAL_RESULTS = declare(
    ResultSpec("modal_contact_force", "Peak contact force, multi-mode", "kN", "N"),
    ResultSpec(
        "modal_support_reactions", "Largest support reactions, multi-mode (from the first support)", ("kN",), "N"
    ),
    ResultSpec("modal_max_moment", "Largest bending moment, multi-mode", "kN*m", "N*m"),
    ResultSpec("modal_max_moment_at", "Position of the largest multi-mode moment (from the first support)", "m"),
    ResultSpec("modal_shear", "Largest shear, multi-mode", "kN", "N"),
    ResultSpec("modal_displacement", "Largest displacement at the impact point, multi-mode", "mm", "m"),
    ResultSpec("modal_modes", "Modes used in the multi-mode analysis", "", count=True),
    ResultSpec(
        "max_shear",
        "Largest shear (envelope of the equivalent static and multi-mode)",
        "kN",
        "N",
        design_action=True,
        at="the member",
    ),
)
"""The results of a member's multi-mode analysis (both commands: ``member.analysis: multi-mode``)."""

NAMES = {"rayleigh": "Rayleigh (static shape)", "modal": "fundamental mode"}

SUPPORT_TEXT = {
    "simply-supported": "simply supported (pinned at both ends)",
    "pinned-pinned": "simply supported (pinned at both ends)",
    "cantilever": "cantilever (fixed at the first support, free at the other end)",
    "propped": "propped (fixed at the first support, pinned at the other)",
    "fixed-fixed": "fixed at both ends",
}

DYNAMIC_NOTE = (
    "The support reactions and moments are those of the design force applied as an equivalent static load "
    "at the impact point. The dynamic distribution of moment along the member differs from this static one "
    "when higher modes are excited (Unified model, Section 6)."
)


def solve(member: Member) -> MemberSolution:
    """The member's stiffness, effective masses and idealisations (pure: no sheet)."""
    return solve_member(member.model(), member.effective_mass)


# --------------------------------------------------------------------------- the member


def record_member(sheet: CaseSheet, member: Member, solution: MemberSolution, body: str = "target") -> None:
    """The member's inputs and its derived properties as steps, and the member results."""
    m = solution.model
    _inputs(sheet, member, body)
    _section(sheet, member)
    _mass_per_length(sheet, member, solution)
    f_K = members.STIFFNESS_FORMULAS[m.support]
    args = {"E": m.E, "I": m.I, "L": m.L, "a": m.a}
    sheet.step(
        f"Static stiffness at the impact point ({SUPPORT_TEXT[member.support]})",
        f_K,
        value=solution.K_static,
        display="kN/m",
        ref=Refs(f_K.ref, Ref(ROARK, "Table 8.1, case 1")),
        **{n: args[n] for n in f_K.units},
    )
    sheet.report(RESULTS["target_stiffness"], solution.K_static)
    show_modal = member.effective_mass != "rayleigh" or bool(solution.higher_modes)
    show_rayleigh = member.effective_mass != "modal" or bool(solution.higher_modes)
    if show_rayleigh:
        _rayleigh(sheet, solution)
    if show_modal:
        _modal(sheet, solution)
    sheet.report(RESULTS["target_mass_rayleigh"], solution.M_rayleigh)
    sheet.report(RESULTS["target_mass_modal"], solution.mode.mass)
    sheet.report(RESULTS["target_stiffness_modal"], solution.mode.stiffness)
    sheet.figures.append(
        FigureSpec(
            f"{body}-member-shapes",
            "The member's static deflected shape under the impact load (Rayleigh) and its fundamental mode, "
            "both normalised at the impact point",
            lambda: _shapes_figure(member, solution),
        )
    )
    if solution.higher_modes and member.analysis == "multi-mode":
        sheet.warn(
            f"Higher modes matter for this impact (Unified model, Section 6): {'; '.join(solution.higher_modes)}. "
            "The multi-mode analysis below includes them; its reactions and moments enter the design values."
        )
    elif solution.higher_modes:
        sheet.warn(
            f"Higher modes matter for this impact (Unified model, Section 6): {'; '.join(solution.higher_modes)}. "
            "Both idealisations are shown; a single-mode model of the member is crude here — check the member "
            "with a multi-mode or finite-element time history."
        )


def _shapes_figure(member: Member, solution: MemberSolution) -> str:
    from actions_cli.report.figures import member as figure

    m, mode = solution.model, solution.mode
    return figure.member_shapes_figure(figure.MemberShapesData(m.support, m.L, m.a, mode.x, mode.shape, m.lumped))


def _inputs(sheet: CaseSheet, member: Member, body: str) -> None:
    sheet.given_text(r"\text{support}", f"{body} member: support conditions", SUPPORT_TEXT[member.support])
    sheet.given("L", f"{body} member: length", member.length, "m")
    sheet.given("a", "impact point, from the first support", member.impact_at, "m")
    sec = member.section
    sheet.given_text(r"\text{section}", "section shape (bending axis)", f"{sec.shape} ({sec.bending_axis} axis)")
    for name, value in sec.dimensions().items():
        unit = {"second_moment": ("m^4", "mm^4"), "area": ("m^2", "mm^2")}.get(name, ("m", "mm"))
        sheet.given(_SYMBOLS.get(name, name), name.replace("_", " "), value, unit[0], display=unit[1])
    mat = member.material
    E = mat.modulus()
    sheet.given("E", f"elastic modulus ({mat.name or 'given material'})", E.value, "Pa", E.source)
    rho = mat.plain_density()
    sheet.given(r"\rho", f"density ({mat.name or 'given material'})", rho.value, "kg/m^3", rho.source)
    if mat.reinforcement:
        sheet.given("m_s", "reinforcement, mass of steel per m³ of member", mat.reinforcement, "kg/m^3")
    if member.added_mass:
        sheet.given(r"\mu_{add}", "added mass per length moving with the member", member.added_mass, "kg/m")
    for i, lumped in enumerate(member.lumped_masses, 1):
        sheet.given(f"m_{i}", f"lumped mass {i} at x = {lumped.at:g} m", lumped.mass, "kg")
    sheet.given_text(r"\text{effective mass}", "idealisation of the member", member.effective_mass)


_SYMBOLS = {
    "depth": "d",
    "width": "b",
    "diameter": "D",
    "flange_width": "b_f",
    "flange_thickness": "t_f",
    "web_thickness": "t_w",
    "root_radius": "r",
    "thickness": "t",
    "second_moment": "I",
    "area": "A",
}


def _section(sheet: CaseSheet, member: Member) -> None:
    from actions_cli.mechanics import sections

    sec = member.section
    for step in sections.section_steps(sec.shape, sec.bending_axis, **sec.dimensions()):
        unit = step.formula.result_unit
        display = {"m^2": "mm^2", "m^4": "mm^4", "m": "mm"}.get(unit)
        sheet.step(step.title, step.formula, value=step.value, display=display, **step.args)
    props = sec.properties()
    sheet.report(RESULTS["section_area"], props.area)
    sheet.report(RESULTS["section_second_moment"], props.second_moment)


def _mass_per_length(sheet: CaseSheet, member: Member, solution: MemberSolution) -> None:
    m, mat = solution.model, member.material
    if mat.reinforcement:
        sheet.step(
            "Density of the reinforced concrete",
            as3600.reinforced_density,
            value=m.rho,
            rho_c=mat.plain_density().value,
            m_s=mat.reinforcement,
            rho_s=as3600.STEEL_DENSITY,
        )
    sheet.step(
        "Mass per unit length of the section", members.mass_per_length, value=m.own_mass_per_length, rho=m.rho, A=m.A
    )
    if m.added:
        sheet.step(
            "Mass per length moving with the member",
            members.member_mass_per_length,
            value=m.mu,
            mu_own=m.own_mass_per_length,
            mu_add=m.added,
        )
    sheet.report(RESULTS["mass_per_length"], m.mu)


def _rayleigh(sheet: CaseSheet, s: MemberSolution) -> None:
    m = s.model
    sheet.record(  # an integral of the static shape (members.mass_participation, exact Gauss–Legendre)
        "Mass participation of the static deflected shape, normalised at the impact point",
        Cite(
            "Rayleigh; static deflected shape under a point load at a, ψ(a) = 1 (",
            Ref(BIGGS, numbered=False),
            "' generalised SDOF)",
        ),
        r"\alpha = \frac{1}{L}\int_0^L \psi(x)^2\,dx",
        Quantity(s.alpha, ""),
        note="exact Gauss–Legendre integration of the piecewise-cubic shape",
    )
    for i, term in enumerate(s.lumped, 1):
        sheet.record(  # the closed-form static shape (members.static_deflected_shape) at the mass
            f"Static deflected shape at lumped mass {i} (x = {term.x:g} m)",
            "Euler–Bernoulli static deflected shape under the point load, normalised at the impact point",
            rf"\psi(x_{i}) = \delta(x_{i}) / \delta(a)",
            Quantity(term.psi, ""),
        )
        sheet.step(
            f"Rayleigh effective mass of lumped mass {i}",
            members.lumped_effective_mass,
            value=term.effective,
            m=term.mass,
            psi=term.psi,
        )
    M_l = sum(t.effective for t in s.lumped)
    sheet.step(
        "Effective mass at the impact point, Rayleigh (static deflected shape)",
        members.rayleigh_member_mass,
        value=s.M_rayleigh,
        alpha=s.alpha,
        mu=m.mu,
        L=m.L,
        M_l=M_l,
    )
    sheet.step(
        "Period of the Rayleigh idealisation",
        mech.natural_period,
        value=s.T_rayleigh,
        M=s.M_rayleigh,
        K=s.K_static,
    )


def _modal(sheet: CaseSheet, s: MemberSolution) -> None:
    mode = s.mode
    reference = Cite(
        f"Rayleigh–Ritz, {modes.ELEMENTS} cubic Hermite beam elements with consistent masses (",
        Ref(PRZEMIENIECKI, "Theory of Matrix Structural Analysis, 1968", name="Przemieniecki"),
        ")",
    )
    sheet.record(  # an eigen solution (mechanics.modes.fundamental_mode): no closed form
        "Fundamental circular frequency of the member (with its added and lumped masses)",
        reference,
        r"\omega_1",
        Quantity(mode.omega, "rad/s"),
        symbol=r"\omega_1",
    )
    sheet.record(  # the same eigen solution
        "Fundamental mode at the impact point, normalised to its largest amplitude",
        reference,
        r"\phi_1(a) / \max|\phi_1|",
        Quantity(mode.impact_fraction, ""),
        symbol=r"\phi_1(a)",
    )
    sheet.record(  # the same eigen solution
        "Generalised mass of the fundamental mode (max |φ₁| = 1)",
        reference,
        r"\int_0^L \mu\,\phi_1^2\,dx + \sum_i m_i\,\phi_1(x_i)^2",
        Quantity(mode.generalised_mass, "kg"),
    )
    sheet.step(
        "Effective mass at the impact point, fundamental mode",
        modes.modal_effective_mass,
        value=mode.mass,
        m_gen=mode.generalised_mass,
        phi_a=mode.impact_fraction,
    )
    sheet.step(
        "Stiffness of the modal idealisation",
        modes.modal_stiffness,
        value=mode.stiffness,
        omega=mode.omega,
        M=mode.mass,
    )
    sheet.step(
        "Period of the modal idealisation (the first-mode period)",
        mech.natural_period,
        value=mode.period,
        M=mode.mass,
        K=mode.stiffness,
    )


# --------------------------------------------------------------------------- action effects


@dataclass(frozen=True)
class Effects:
    """Support reactions (N, from the first support) and the largest moment (N·m) at x (m)."""

    support: str  # the mechanics support name, or "lever-arm" for a lumped target
    F: float
    L: float
    a: float
    loads: beams.PointLoadEffects


def solve_effects(model_support: str, F: float, L: float, a: float) -> Effects:
    """The static action effects of the design force F at a (pure)."""
    return Effects(model_support, F, L, a, beams.point_load_effects(model_support, F, L, a))


def solve_lever_arm(F: float, h: float) -> Effects:
    """A lumped target struck at the lever arm h above its base: base shear F and moment F·h."""
    loads = beams.PointLoadEffects((F,), (("M_{base}", float(beams.base_moment(F, h)), 0.0),), F * h, 0.0)
    return Effects("lever-arm", F, h, h, loads)


def record_effects(sheet: CaseSheet, effects: Effects) -> None:
    """The reactions and moments as steps, the results, and the note on dynamic distribution."""
    F, L, a, loads = effects.F, effects.L, effects.a, effects.loads
    if effects.support == "lever-arm":
        sheet.step(
            "Base moment of the target (design force at the lever arm)",
            beams.base_moment,
            value=loads.max_moment,
            F=F,
            h=a,
        )
    else:
        values = {"F": F, "L": L, "a": a}
        for effect, R in zip(beams.REACTIONS[effects.support], loads.reactions, strict=True):
            f = effect.formula
            sheet.step(f"Support reaction: {effect.what}", f, value=R, **f.arguments(values))
        for effect, (_, M, _) in zip(beams.MOMENTS[effects.support], loads.moments, strict=True):
            f = effect.formula
            sheet.step(f"Bending moment: {effect.what}", f, value=M, **f.arguments(values))
    sheet.report(EFFECT_RESULTS["support_reactions"], list(loads.reactions))
    sheet.report(EFFECT_RESULTS["max_moment"], loads.max_moment)
    sheet.report(EFFECT_RESULTS["max_moment_at"], loads.max_moment_at)
    if len(loads.max_moment_positions) > 1:
        where = ", ".join(Quantity.from_si(x, "m", "m").text(trim=True) for x in loads.max_moment_positions)
        sheet.notes.append(
            f"The largest moment, {Quantity.from_si(loads.max_moment, 'N*m', 'kN*m').text()}, occurs at "
            f"x = {where} from the first support (equal within round-off); max_moment_at gives the first."
        )
    sheet.notes.append(DYNAMIC_NOTE)


# --------------------------------------------------------------------------- both idealisations


@dataclass(frozen=True)
class IdealisationRun:
    """One idealisation's design force (N) and a note on how it was found (for the sheet)."""

    ideal: Idealisation
    force: float
    note: str


def record_runs(
    sheet: CaseSheet, runs: list[IdealisationRun], governing: int, *, what: str, symbol: str, mass_unit: str, rule: str
) -> None:
    """``effective_mass: both``: each idealisation's design force, and the envelope the design uses.

    ``what`` names the force ("Design reaction force"), ``symbol`` its LaTeX symbol, ``rule``
    the LaTeX of the envelope; the governing run's steps are the ones shown above.
    """
    for run in runs:
        ideal = run.ideal
        sheet.record(  # the models solved again with this idealisation (the same steps as above)
            f"{what} with the {NAMES[ideal.name]} idealisation "
            f"(M = {Quantity.from_si(ideal.M, 'kg', mass_unit).text()}, T = {Quantity.from_si(ideal.T, 's').text()})",
            "This sheet's models (as above) with this idealisation of the member",
            symbol,
            Quantity.from_si(run.force, "N"),
            note=run.note,
        )
    sheet.record(  # a rule: the envelope of the idealisations
        f"{what}: the envelope of the two idealisations",
        Cite("Design rule of this sheet: the envelope of the idealisations it runs (", Ref(PAPER, "Section 6"), ")"),
        rule,
        Quantity.from_si(runs[governing].force, "N"),
        note=f"the {NAMES[runs[governing].ideal.name]} idealisation governs; the steps above are those of it",
    )
