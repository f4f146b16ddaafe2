"""The pier as a lumped mass M on a spring K (Unified model, Section 5; Biggs' generalised
SDOF): given (mass with stiffness or period), or derived from a column struck at the impact
height — section properties, lateral stiffness for the support conditions, Rayleigh effective
mass with the static deflected shape normalised at the impact point (Section 6 for the
single-mode limit), natural period."""

from __future__ import annotations

from dataclasses import dataclass


from actions_cli.citations import BIGGS, Cite, Ref
from actions_cli.cases.pier_collision import Column, PierCollisionCase
from actions_cli.commands import member_target
from actions_cli.mechanics.member_target import MemberSolution
from actions_cli.mechanics import impact as mech
from actions_cli.mechanics import members
from actions_cli.sheet import CaseSheet, Quantity

from .results import MEMBER_RESULTS, RESULTS
from .common import q, shown

PRIMARY = {"rayleigh": "stiffness", "modal": "period"}
"""The value of each member idealisation that the other follows from: the static stiffness
(T = 2π√(M/K)), or the first-mode period (T = 2π/ω₁, K = ω₁²M)."""

EFFECTIVE_MASS_RATIO_LIMIT = 2.0
"""Warn when the Rayleigh effective mass exceeds this multiple of the column's own mass."""


@dataclass(frozen=True)
class ColumnModel:
    """A pier derived from a column (SI): the section, the Rayleigh effective mass, stiffness."""

    A: float  # section area [m²]
    I: float  # second moment of area about the axis across the impact [m⁴]
    mu: float  # mass per unit length [kg/m]
    m_c: float  # mass of the column [kg]
    alpha: float  # mass participation of the static deflected shape (ψ(a) = 1)
    psi_L: float  # the deflected shape at the column top
    moving: float  # the mass that moves with the column (column, and a cantilever's top mass) [kg]


@dataclass(frozen=True)
class PierModel:
    """The pier as a lumped mass M on a spring K (and where the numbers came from)."""

    M: float
    K: float
    T: float
    zeta: float
    impact_height: float | None
    column: ColumnModel | None = None  # derived from a column (None: given as M with K or T)
    primary: str = "stiffness"  # which of K and T the other follows from ("period": given, or 2π/ω₁ of a mode)


def solve_pier(case: PierCollisionCase) -> PierModel:
    """The pier's lumped model (pure): given, or derived from a column."""
    p = case.pier
    if p.column is None:
        M = p.mass
        if p.stiffness is not None:
            K, T = p.stiffness, float(mech.natural_period(M=M, K=p.stiffness))
        else:
            K, T = float(mech.stiffness_from_period(M=M, T=p.period)), p.period
            return PierModel(M, K, T, p.damping, p.impact_height, primary="period")  # type: ignore[arg-type]
        return PierModel(M, K, T, p.damping, p.impact_height)  # type: ignore[arg-type]
    col = p.column
    sec = col.section
    if sec.shape == "circular":
        A = float(members.circular_area(D=sec.diameter))
        I = float(members.circular_second_moment(D=sec.diameter))
    else:
        A = float(members.rectangular_area(b=sec.width, d=sec.depth))
        I = float(members.rectangular_second_moment(b=sec.width, d=sec.depth))
    L, a = col.height, col.impact_height
    K = float(members.point_stiffness(col.support, col.elastic_modulus, I, L, a))
    mu = float(members.mass_per_length(rho=col.density, A=A))
    m_c = float(members.column_mass(mu=mu, L=L))
    M = float(members.effective_mass(col.support, mu, L, a, col.top_mass))
    # the effective mass's parts, for the sheet's steps (recorded with M; the tests re-evaluate them)
    alpha = float(members.mass_participation(col.support, L, a))
    psi_L = float(members.top_shape_value(col.support, L, a))
    moving = m_c + (col.top_mass if col.support == "cantilever" else 0.0)
    T = float(mech.natural_period(M=M, K=K))
    return PierModel(M, K, T, p.damping, a, ColumnModel(A, I, mu, m_c, alpha, psi_L, moving))


def solve_member_piers(case: PierCollisionCase) -> tuple[MemberSolution, tuple[PierModel, ...]]:
    """A pier given as a member (pure): its solution, and one lumped pier per idealisation its
    ``effective_mass`` asks for (Rayleigh, modal, or both)."""
    member = case.pier.member
    assert member is not None
    solution = member_target.solve(member)
    piers = tuple(
        PierModel(i.M, i.K, i.T, case.pier.damping, member.impact_at, primary=PRIMARY[i.name])
        for i in solution.idealisations
    )
    return solution, piers


def record_pier(
    sheet: CaseSheet, case: PierCollisionCase, model: PierModel, member: MemberSolution | None = None
) -> None:
    """The pier's lumped model on the sheet, with its mass, stiffness and period results
    (``member``: the solved member of a member pier, ``model`` the idealisation the design uses)."""
    p = case.pier
    zeta = p.damping
    if p.member is not None:
        member_target.record_member(sheet, p.member, member, body="pier")  # type: ignore[arg-type]
        values = (member.K_static, member.M_rayleigh, member.mode.mass, member.mode.stiffness)  # type: ignore[union-attr]
        for spec, si in zip(MEMBER_RESULTS.values(), values, strict=True):  # in the pier's units (t, MN/m)
            sheet.report(spec, si)
    elif p.column is not None:
        _column(sheet, p.column, model)
    else:
        _lumped(sheet, case, model)
    sheet.given(
        r"\zeta",
        "damping ratio of the pier (support dashpot)",
        zeta,
        "",
        "given" if p.given("damping") else "default",
        display="%",
    )
    sheet.report(RESULTS["pier_mass"], model.M)
    sheet.report(RESULTS["pier_stiffness"], model.K)
    sheet.report(RESULTS["pier_period"], model.T)


def _lumped(sheet: CaseSheet, case: PierCollisionCase, model: PierModel) -> None:
    """A pier given as its mass with its stiffness or period."""
    p = case.pier
    M, K, T = model.M, model.K, model.T
    sheet.given("M", "effective mass of the pier", M, "kg", display="t")
    if p.stiffness is not None:
        sheet.given("K", "stiffness of the pier at the impact point", K, "N/m", display="MN/m")
        sheet.step("Natural period of the pier", shown(mech.natural_period, K="MN/m"), value=T, M=M, K=K)
    else:
        sheet.given("T", "natural period of the pier", T, "s")
        sheet.step(
            "Stiffness of the pier from its period", mech.stiffness_from_period, value=K, M=M, T=T, display="MN/m"
        )
    if p.impact_height is not None:
        sheet.given("a", "impact height above the ground (for the code-load heights)", p.impact_height, "m")


def _column(sheet: CaseSheet, col: Column, model: PierModel) -> None:
    """A pier derived from a column struck at the impact height."""
    c = model.column
    _section(sheet, col, c)  # type: ignore[arg-type]
    L = sheet.given("L", "column height", col.height, "m")
    a = sheet.given("a", "impact height above the base", col.impact_height, "m")
    sheet.given_text(r"\text{support}", "support conditions", col.support)
    E = sheet.given("E", "elastic modulus", col.elastic_modulus, "Pa")
    sheet.given(r"\rho", "density", col.density, "kg/m^3")
    sheet.given(
        "m_{top}",
        "mass moving with the column top",
        col.top_mass,
        "kg",
        "given" if col.given("top_mass") else "default",
        display="t",
    )
    f_K = shown(members.STIFFNESS_FORMULAS[col.support])
    args = {"E": E, "I": c.I, "L": L, "a": a}  # type: ignore[union-attr]
    sheet.step(
        f"Lateral stiffness at the impact point ({col.support})",
        f_K,
        value=model.K,
        **{n: args[n] for n in f_K.units},
    )
    _effective_mass(sheet, col, model)
    sheet.step(
        "Natural period of the pier (single-mode idealisation)",
        shown(mech.natural_period, K="MN/m"),
        value=model.T,
        M=model.M,
        K=model.K,
    )


def _section(sheet: CaseSheet, col: Column, c: ColumnModel) -> None:
    """The column's section on the sheet (area, second moment about the axis across the impact)."""
    sec = col.section
    if sec.shape == "circular":
        sheet.given("D", "column diameter", sec.diameter, "m")  # type: ignore[arg-type]
        sheet.step("Section area", members.circular_area, value=c.A, D=sec.diameter)
        sheet.step(
            "Second moment of area",
            shown(members.circular_second_moment),
            value=c.I,
            D=sec.diameter,
            display="m^4",
        )
    else:
        sheet.given("b", "column width across the impact", sec.width, "m")  # type: ignore[arg-type]
        sheet.given("d", "column depth in the direction of impact", sec.depth, "m")  # type: ignore[arg-type]
        sheet.step("Section area", members.rectangular_area, value=c.A, b=sec.width, d=sec.depth)
        sheet.step(
            "Second moment of area (bending about the axis across the impact)",
            shown(members.rectangular_second_moment),
            value=c.I,
            b=sec.width,
            d=sec.depth,
            display="m^4",
        )


def _effective_mass(sheet: CaseSheet, col: Column, model: PierModel) -> None:
    """Rayleigh effective mass at the impact point, warning where it is a crude single-mode idealisation."""
    c, L, a, m_top, M = model.column, col.height, col.impact_height, col.top_mass, model.M
    sheet.step("Mass per unit length", shown(members.mass_per_length), value=c.mu, rho=col.density, A=c.A)
    sheet.step("Mass of the column", members.column_mass, value=c.m_c, mu=c.mu, L=L)
    sheet.record(  # an integral of the shape (members.mass_participation, Gauss–Legendre)
        "Mass participation of the static deflected shape, normalised at the impact point",
        Cite(
            "Rayleigh; static deflected shape under a point load at a, ψ(a) = 1 (",
            Ref(BIGGS, numbered=False),
            "' generalised SDOF)",
        ),
        r"\alpha = \frac{1}{L}\int_0^L \psi(z)^2\,dz",
        Quantity(c.alpha, ""),
        note="exact Gauss–Legendre integration of the piecewise-cubic shape",
    )
    if col.support == "cantilever":
        sheet.step("Deflected shape at the column top", members.cantilever_top_shape, value=c.psi_L, L=L, a=a)
    else:
        sheet.record(  # a rule of the support: the top is held
            "Deflected shape at the column top",
            f"{col.support} support: the top is held laterally",
            r"\psi_L = 0",
            Quantity(0.0, ""),
            note="a top mass does not move with the impact point" if m_top > 0 else "",
        )
    sheet.step(
        "Effective mass of the pier at the impact point",
        shown(members.rayleigh_effective_mass),
        value=M,
        alpha=c.alpha,
        mu=c.mu,
        L=L,
        psi_L=c.psi_L,
        m_top=m_top,
    )
    moving = c.moving
    ratio = M / moving
    if ratio > EFFECTIVE_MASS_RATIO_LIMIT:
        sheet.warn(
            f"Effective mass M = {q(M, 'kg', 't')} is {ratio:.3g} × the mass of the column"
            f"{' and top mass' if col.support == 'cantilever' and m_top > 0 else ''} ({q(moving, 'kg', 't')}): "
            f"the impact point (a = {a:g} m of L = {L:g} m) is low on the {col.support} column, where the "
            "static deflected shape normalised at the impact point magnifies the mass far from it. The "
            "single-mode idealisation is crude there and higher modes matter (Unified model, Section 6): "
            "check the column with a multi-mode or finite-element time history."
        )
