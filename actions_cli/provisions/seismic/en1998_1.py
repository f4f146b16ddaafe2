"""EN 1998-1:2004 (Eurocode 8 Part 1): the horizontal elastic response spectrum and the
lateral force method, behind the seismic-code interface (``code: en1998-1``).

Pure data and functions on SI floats: accelerations in m/s², periods in s, weights and forces
in N; the damping ratio ξ as a ratio (0.05 for 5 %).

Built in (Cl 3.2.2.2): the Type 1 and Type 2 spectra, Eqs (3.2)–(3.5), with the recommended
values of S, TB, TC and TD for ground types A–E (Tables 3.2 and 3.3); the design ground
acceleration ag = γI·agR (Cl 3.2.1); the damping correction η = √(10/(5+ξ)) ≥ 0.55 (Eq. 3.6);
the design spectrum Sd(T) of Cl 3.2.2.5 (behaviour factor q, lower bound β = 0.2) and the
lateral force method of Cl 4.3.3.2 (Fb = Sd(T1)·m·λ, Eq. 4.5; Fi = Fb·zi·mi/Σzj·mj,
Eq. 4.11). S, TB, TC, TD, β and the spectrum type are Nationally Determined Parameters: the
recommended values are built in and a National Annex may replace them (the case can give
each one). Not built in: the reference peak ground acceleration agR (a National Annex's
zonation: the user gives it), the period formulas of Cl 4.3.3.2.2 (the user gives T1), the
vertical spectrum and the displacement spectrum of Annex A.

EN 1998-1's elastic spectrum is the unified model's tri-linear construct exactly: a plateau
Amax = 2.5·ag·S·η to TC, constant velocity Vmax = Amax·TC/2π to TD and constant
displacement Dmax = Vmax·TD/2π beyond (with the short-period rise from ag·S to the plateau
below TB).
"""

from __future__ import annotations

from actions_cli.citations import Document, Ref, register
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.errors import ProvisionLookupError
from actions_cli.formula import Branch, Piecewise, formula
from actions_cli.provisions.seismic import (
    ElasticSpectrum,
    Hazard,
    Log,
    SeismicCode,
    StaticActions,
    given_period,
    listed,
    plateau_displacement,
    plateau_velocity,
)


EN1998_1 = register(
    Document(
        "en1998-1",
        "EN 1998-1:2004, Eurocode 8: Design of structures for earthquake resistance — Part 1: General rules, "
        "seismic actions and rules for buildings. CEN, 2004. Nationally Determined Parameters at their "
        "recommended values unless a sheet says otherwise.",
        ("EN 1998-1:2004", "EN 1998-1"),
    )
)
"""The standard this module implements, registered here (actions_cli.citations.register)."""

STANDARD = "EN 1998-1:2004"
NAME = "en1998-1"
NDP = (
    "recommended value, a Nationally Determined Parameter: a National Annex may replace it "
    "(give it in the case to do so)"
)
GROUND_TYPES: tuple[str, ...] = ("A", "B", "C", "D", "E")
SPECTRUM_TYPES: tuple[int, ...] = (1, 2)
#: Cl 3.2.2.5(4)P: lower bound factor β of the design spectrum (recommended value).
LOWER_BOUND_FACTOR = 0.2
#: Cl 3.2.2.2 gives Eq. (3.5) up to T = 4 s.
SPECTRUM_END_PERIOD = 4.0
#: Eq. (3.6): η not less than 0.55.
MINIMUM_ETA = 0.55


@dataclass(frozen=True)
class GroundParameters:
    """S, TB, TC, TD (s) of a ground type for a spectrum type (Tables 3.2 and 3.3)."""

    s: float
    tb: float
    tc: float
    td: float


#: Table 3.2 (Type 1) and Table 3.3 (Type 2): recommended values (NDPs). High.
GROUND_PARAMETERS: dict[tuple[int, str], GroundParameters] = {
    (1, "A"): GroundParameters(1.0, 0.15, 0.4, 2.0),
    (1, "B"): GroundParameters(1.2, 0.15, 0.5, 2.0),
    (1, "C"): GroundParameters(1.15, 0.20, 0.6, 2.0),
    (1, "D"): GroundParameters(1.35, 0.20, 0.8, 2.0),
    (1, "E"): GroundParameters(1.4, 0.15, 0.5, 2.0),
    (2, "A"): GroundParameters(1.0, 0.05, 0.25, 1.2),
    (2, "B"): GroundParameters(1.35, 0.05, 0.25, 1.2),
    (2, "C"): GroundParameters(1.5, 0.10, 0.25, 1.2),
    (2, "D"): GroundParameters(1.8, 0.10, 0.30, 1.2),
    (2, "E"): GroundParameters(1.6, 0.05, 0.25, 1.2),
}


def table_name(spectrum_type: int) -> str:
    return "Table 3.2" if spectrum_type == 1 else "Table 3.3"


def ground_type_name(ground_type: Any) -> str:
    """The ground type A–E (Cl 3.1.2, Table 3.1); the user states it."""
    return listed(
        ground_type,
        GROUND_TYPES,
        f"{STANDARD} Cl 3.1.2, Table 3.1: unknown ground type {ground_type!r}; expected one of "
        f"{', '.join(GROUND_TYPES)} (the special ground types S1 and S2 need a special study)",
    )


def ground_parameters(spectrum_type: int, ground_type: str) -> GroundParameters:
    """S, TB, TC, TD of Table 3.2 (Type 1) or Table 3.3 (Type 2), recommended values."""
    if spectrum_type not in SPECTRUM_TYPES:
        raise ProvisionLookupError(f"{STANDARD} Cl 3.2.2.2: spectrum type must be 1 or 2, got {spectrum_type!r}")
    return GROUND_PARAMETERS[(spectrum_type, ground_type_name(ground_type))]


@formula(
    ref=Ref(EN1998_1, "Cl 3.2.1(3)"),
    latex=r"a_g = \gamma_I\,a_{gR}",
    subst=r"<gamma> \times <agr>",
    units={"gamma": "", "agr": "m/s^2"},
    result_unit="m/s^2",
    display="g0",
    show={"agr": "g0"},
)
def design_ground_acceleration(gamma, agr):
    """Design ground acceleration on type A ground, ag = γI·agR (m/s²)."""
    return gamma * agr


@formula(
    ref=Ref(EN1998_1, "Cl 3.2.2.2(3), Eq. (3.6)"),
    latex=r"\eta = \max\!\left(\sqrt{\frac{0.10}{0.05 + \xi}},\ 0.55\right)",
    subst=r"\max\!\left(\sqrt{\frac{0.10}{0.05 + <xi>}},\ 0.55\right)",
    units={"xi": ""},
    result_unit="",
)
def damping_correction(xi):
    """Damping correction factor η = √(10/(5+ξ)) ≥ 0.55 with ξ in per cent, written here with ξ as a ratio."""
    return max(math.sqrt(0.10 / (0.05 + xi)), MINIMUM_ETA)


@formula(
    ref=Ref(EN1998_1, "Cl 3.2.2.2, Eq. (3.3)"),
    latex=r"A_{max} = 2.5\,a_g\,S\,\eta",
    subst=r"2.5 \times <ag> \times <s> \times <eta>",
    units={"ag": "m/s^2", "s": "", "eta": ""},
    result_unit="m/s^2",
    display="g0",
    show={"ag": "g0"},
)
def plateau_acceleration(ag, s, eta):
    """The plateau of the elastic spectrum, 2.5·ag·S·η (m/s²): the unified model's Amax."""
    return 2.5 * ag * s * eta


@formula(
    ref=Ref(EN1998_1, "Cl 3.2.2.2, Eq. (3.2) at T = 0"),
    latex=r"S_e(0) = a_g\,S",
    subst=r"<ag> \times <s>",
    units={"ag": "m/s^2", "s": ""},
    result_unit="m/s^2",
    display="g0",
    show={"ag": "g0"},
)
def ground_acceleration(ag, s):
    """The elastic spectrum at T = 0, ag·S (m/s²): the peak ground acceleration of the site."""
    return ag * s


_ARGS = {"period": "s", "ag": "m/s^2", "s": "", "eta": "", "tb": "s", "tc": "s", "td": "s"}
_SHOW = {"ag": "g0"}


@formula(
    ref=Ref(EN1998_1, "Eq. (3.2)"),
    latex=r"S_e = a_g\,S\left[1 + \frac{T}{T_B}(2.5\,\eta - 1)\right]",
    subst=r"<ag> \times <s> \left[1 + \frac{<period>}{<tb>}(2.5 \times <eta> - 1)\right]",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def elastic_rise(period, ag, s, eta, tb, tc, td):
    return ag * s * (1.0 + period / tb * (2.5 * eta - 1.0))


@formula(
    ref=Ref(EN1998_1, "Eq. (3.3)"),
    latex=r"S_e = 2.5\,a_g\,S\,\eta",
    subst=r"2.5 \times <ag> \times <s> \times <eta>",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def elastic_plateau(period, ag, s, eta, tb, tc, td):
    return 2.5 * ag * s * eta


@formula(
    ref=Ref(EN1998_1, "Eq. (3.4)"),
    latex=r"S_e = 2.5\,a_g\,S\,\eta\,\frac{T_C}{T}",
    subst=r"2.5 \times <ag> \times <s> \times <eta> \times \frac{<tc>}{<period>}",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def elastic_velocity(period, ag, s, eta, tb, tc, td):
    return 2.5 * ag * s * eta * tc / period


@formula(
    ref=Ref(EN1998_1, "Eq. (3.5)"),
    latex=r"S_e = 2.5\,a_g\,S\,\eta\,\frac{T_C\,T_D}{T^2}",
    subst=r"2.5 \times <ag> \times <s> \times <eta> \times \frac{<tc> \times <td>}{<period>^2}",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def elastic_displacement(period, ag, s, eta, tb, tc, td):
    return 2.5 * ag * s * eta * tc * td / period**2


#: The horizontal elastic response spectrum Se(T), Cl 3.2.2.2 Eqs (3.2)–(3.5).
ELASTIC_SPECTRUM = Piecewise(
    name="Se(T)",
    ref=Ref(EN1998_1, "Cl 3.2.2.2, Eqs (3.2)–(3.5)"),
    branches=(
        Branch(r"0 \le T \le T_B", lambda period, tb, **_: np.asarray(period) <= tb, elastic_rise),
        Branch(r"T_B < T \le T_C", lambda period, tc, **_: np.asarray(period) <= tc, elastic_plateau),
        Branch(r"T_C < T \le T_D", lambda period, td, **_: np.asarray(period) <= td, elastic_velocity),
        Branch(r"T_D < T \le 4\,\mathrm{s}", lambda period, td, **_: np.asarray(period) > td, elastic_displacement),
    ),
)

_DARGS = {"period": "s", "ag": "m/s^2", "s": "", "q": "", "beta": "", "tb": "s", "tc": "s", "td": "s"}


@formula(
    ref=Ref(EN1998_1, "Eq. (3.13)"),
    latex=r"S_d = a_g\,S\left[\frac{2}{3} + \frac{T}{T_B}\left(\frac{2.5}{q} - \frac{2}{3}\right)\right]",
    subst=r"<ag> \times <s> \left[\frac{2}{3} + \frac{<period>}{<tb>}\left(\frac{2.5}{<q>} - \frac{2}{3}\right)\right]",
    units=_DARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def design_rise(period, ag, s, q, beta, tb, tc, td):
    return ag * s * (2.0 / 3.0 + period / tb * (2.5 / q - 2.0 / 3.0))


@formula(
    ref=Ref(EN1998_1, "Eq. (3.14)"),
    latex=r"S_d = a_g\,S\,\frac{2.5}{q}",
    subst=r"<ag> \times <s> \times \frac{2.5}{<q>}",
    units=_DARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def design_plateau(period, ag, s, q, beta, tb, tc, td):
    return ag * s * 2.5 / q


@formula(
    ref=Ref(EN1998_1, "Eq. (3.15)"),
    latex=r"S_d = \max\!\left(a_g\,S\,\frac{2.5}{q}\,\frac{T_C}{T},\ \beta\,a_g\right)",
    subst=(
        r"\max\!\left(<ag> \times <s> \times \frac{2.5}{<q>} \times \frac{<tc>}{<period>},\ "
        r"<beta> \times <ag>\right)"
    ),
    units=_DARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def design_velocity(period, ag, s, q, beta, tb, tc, td):
    return np.maximum(ag * s * 2.5 / q * tc / period, beta * ag)


@formula(
    ref=Ref(EN1998_1, "Eq. (3.16)"),
    latex=r"S_d = \max\!\left(a_g\,S\,\frac{2.5}{q}\,\frac{T_C\,T_D}{T^2},\ \beta\,a_g\right)",
    subst=(
        r"\max\!\left(<ag> \times <s> \times \frac{2.5}{<q>} \times \frac{<tc> \times <td>}{<period>^2},\ "
        r"<beta> \times <ag>\right)"
    ),
    units=_DARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def design_displacement(period, ag, s, q, beta, tb, tc, td):
    return np.maximum(ag * s * 2.5 / q * tc * td / period**2, beta * ag)


#: The design spectrum for elastic analysis Sd(T), Cl 3.2.2.5 Eqs (3.13)–(3.16).
DESIGN_SPECTRUM = Piecewise(
    name="Sd(T)",
    ref=Ref(EN1998_1, "Cl 3.2.2.5, Eqs (3.13)–(3.16)"),
    branches=(
        Branch(r"0 \le T \le T_B", lambda period, tb, **_: np.asarray(period) <= tb, design_rise),
        Branch(r"T_B < T \le T_C", lambda period, tc, **_: np.asarray(period) <= tc, design_plateau),
        Branch(r"T_C < T \le T_D", lambda period, td, **_: np.asarray(period) <= td, design_velocity),
        Branch(r"T_D < T", lambda period, td, **_: np.asarray(period) > td, design_displacement),
    ),
)


@formula(
    ref=Ref(EN1998_1, "Cl 4.3.3.2.2(1), Eq. (4.5)"),
    latex=r"F_b = S_d(T_1)\,m\,\lambda = S_d(T_1)\,\frac{W_t}{g}\,\lambda",
    subst=r"<sd> \times \frac{<wt>}{g} \times <lam>",
    units={"sd": "m/s^2", "wt": "N", "lam": "", "g": "m/s^2"},
    result_unit="N",
    display="kN",
    show={"sd": "g0"},
)
def base_shear(sd, wt, lam, g=STANDARD_GRAVITY):
    """Seismic base shear force Fb (N) from Sd(T1) (m/s²), the seismic weight W = m·g (N) and λ."""
    return sd * wt / g * lam


@formula(
    ref=Ref(EN1998_1, "Cl 4.3.3.2.2(1), Eq. (4.5)"),
    latex=r"\frac{F_b}{W_t} = \frac{S_d(T_1)\,\lambda}{g}",
    subst=r"\frac{<sd> \times <lam>}{g}",
    units={"sd": "m/s^2", "lam": "", "g": "m/s^2"},
    result_unit="",
    show={"sd": "g0"},
)
def base_shear_coefficient(sd, lam, g=STANDARD_GRAVITY):
    """The base shear as a fraction of the seismic weight, Sd(T1)·λ/g."""
    return sd * lam / g


@formula(
    ref=Ref(EN1998_1, "Cl 4.3.3.2.3(3), Eq. (4.11)"),
    latex=r"F_i = F_b\,\frac{z_i\,m_i}{\sum_j z_j\,m_j}",
    subst=r"<fb> \times \frac{z_i\,m_i}{\sum_j z_j\,m_j}",
    units={"fb": "N", "weights": "N", "heights": "m"},
    result_unit="N",
    display="kN",
)
def level_forces(fb, weights, heights):
    """Horizontal forces Fi (N) at the storeys for a fundamental mode shape linear in height
    (masses mi ∝ weights Wi, heights zi above the foundation), summing to Fb."""
    share = np.asarray(weights, dtype=float) * np.asarray(heights, dtype=float)
    return fb * share / share.sum()


def correction_factor(t1: float, tc: float, storeys: int | None) -> tuple[float, str]:
    """λ of Cl 4.3.3.2.2(1): 0.85 if T1 ≤ 2·TC and the building has more than two storeys, else 1.0."""
    if storeys is not None and storeys > 2 and t1 <= 2.0 * tc:
        return 0.85, f"T1 = {t1:.4g} s ≤ 2·TC = {2 * tc:.4g} s and {storeys} storeys (more than two): λ = 0.85"
    if storeys is None:
        return 1.0, "the number of storeys is not known (no structure.levels): λ = 1.0"
    why = f"{storeys} storeys (not more than two)" if storeys <= 2 else f"T1 = {t1:.4g} s > 2·TC = {2 * tc:.4g} s"
    return 1.0, f"{why}: λ = 1.0"


# ---------------------------------------------------------------------------------------
# the interface
# ---------------------------------------------------------------------------------------


def _parameters(site) -> tuple[GroundParameters, dict[str, bool]]:
    table = ground_parameters(site.spectrum_type, site.ground_type)
    given = {n: getattr(site, n) is not None for n in ("soil_factor", "tb", "tc", "td")}
    values = GroundParameters(
        site.soil_factor if given["soil_factor"] else table.s,
        site.tb if given["tb"] else table.tb,
        site.tc if given["tc"] else table.tc,
        site.td if given["td"] else table.td,
    )
    return values, given


def hazard(case, log: Log) -> Hazard:
    """ag = γI·agR (Cl 3.2.1), S, TB, TC, TD (Table 3.2 or 3.3, or given) and η (Eq. 3.6)."""
    site = case.site
    typ, gt = site.spectrum_type, ground_type_name(site.ground_type)
    log.rule(
        "Reference peak ground acceleration on type A ground: value given by user",
        Ref(EN1998_1, "Cl 3.2.1(2) (value given by user; a National Annex's zonation)"),
        "a_{gR}",
        site.reference_pga,
        "m/s^2",
        display="g0",
    )
    gamma = case.importance_factor
    log.rule(
        "Importance factor: value given by user" if case.given("importance_factor") else "Importance factor (default)",
        Ref(EN1998_1, "Cl 4.2.5 (value given by user)")
        if case.given("importance_factor")
        else Ref(EN1998_1, "Cl 4.2.5 (importance class II: 1.0)"),
        r"\gamma_I",
        gamma,
    )
    ag = log.formula(
        "Design ground acceleration on type A ground", design_ground_acceleration, gamma=gamma, agr=site.reference_pga
    )
    p, given = _parameters(site)
    table = Ref(EN1998_1, f"Cl 3.2.2.2, {table_name(typ)}")
    for name, symbol, value, unit in (
        ("soil_factor", "S", p.s, ""),
        ("tb", "T_B", p.tb, "s"),
        ("tc", "T_C", p.tc, "s"),
        ("td", "T_D", p.td, "s"),
    ):
        what = {
            "soil_factor": "Soil factor",
            "tb": "Lower limit of the plateau",
            "tc": "Upper limit of the plateau",
            "td": "Start of the constant displacement range",
        }[name]
        if given[name]:
            log.rule(f"{what}: value given by user", table.plus(" (value given by user)"), symbol, value, unit)
        else:
            log.rule(f"{what}, Type {typ} spectrum, ground type {gt}", table, symbol, value, unit, note=NDP)
    xi = case.damping
    eta = log.formula("Damping correction factor", damping_correction, xi=xi)
    if not any(given.values()):
        log.note(
            f"S, TB, TC and TD are the recommended values of {STANDARD} {table_name(typ)} (Type {typ} spectrum, "
            f"ground type {gt}); they are Nationally Determined Parameters, as are the spectrum type and β: "
            "a National Annex may replace them (give site.soil_factor, site.tb, site.tc, site.td to do so)."
        )
    pga = log.formula(
        "Peak ground acceleration of the site (the spectrum at T = 0)",
        ground_acceleration,
        key="peak_ground_acceleration",
        ag=ag,
        s=p.s,
    )
    return Hazard(
        {"ag": ag, "s": p.s, "tb": p.tb, "tc": p.tc, "td": p.td, "eta": eta, "type": typ, "ground": gt}, None, pga
    )


def _spectrum_arguments(h: Hazard, period) -> dict[str, Any]:
    q = h.parameters
    return {"period": period, "ag": q["ag"], "s": q["s"], "eta": q["eta"], "tb": q["tb"], "tc": q["tc"], "td": q["td"]}


def spectrum(case, h: Hazard, log: Log) -> ElasticSpectrum:
    """The elastic spectrum Se(T) as the tri-linear construct: Amax, Vmax, Dmax, TC, TD."""
    q = h.parameters
    amax = log.formula(
        "Maximum spectral acceleration (the plateau)",
        plateau_acceleration,
        key="max_acceleration",
        ag=q["ag"],
        s=q["s"],
        eta=q["eta"],
    )
    log.rule(
        "First corner period (end of the plateau)",
        Ref(EN1998_1, "Cl 3.2.2.2"),
        r"T_{c1} = T_C",
        q["tc"],
        "s",
        key="corner_period_1",
    )
    log.rule(
        "Second corner period (start of the constant displacement range)",
        Ref(EN1998_1, "Cl 3.2.2.2"),
        r"T_{c2} = T_D",
        q["td"],
        "s",
        key="corner_period_2",
    )
    vmax = log.formula(
        "Maximum spectral velocity (the constant velocity range)",
        plateau_velocity,
        key="max_velocity",
        amax=amax,
        t1=q["tc"],
    )
    dmax = log.formula(
        "Maximum spectral displacement (the constant displacement range)",
        plateau_displacement,
        key="max_displacement",
        vmax=vmax,
        t2=q["td"],
    )
    eta_text = "" if math.isclose(case.damping, 0.05) else f", ξ = {case.damping * 100:g} %"
    return ElasticSpectrum(
        label=f"{STANDARD} Type {q['type']}, ground type {q['ground']}{eta_text}",
        rsa=lambda t: ELASTIC_SPECTRUM(**_spectrum_arguments(h, np.asarray(t, dtype=float))),
        amax=amax,
        vmax=vmax,
        dmax=dmax,
        t1=q["tc"],
        t2=q["td"],
        pga=h.pga,
        construct=(
            f"{STANDARD}'s elastic spectrum is the unified model's tri-linear construct exactly (Sec. 2): "
            "the plateau 2.5·ag·S·η is Amax to TC, the constant velocity range is Vmax = Amax·TC/2π to TD "
            "and the constant displacement range is Dmax = Vmax·TD/2π beyond; below TB the spectrum rises "
            "from ag·S to the plateau (Eq. 3.2). Eq. (3.5) is given to T = 4 s."
        ),
        damping=case.damping,
        piecewise=ELASTIC_SPECTRUM,
        arguments=lambda t: _spectrum_arguments(h, t),
    )


def equivalent_static(case, spec: ElasticSpectrum, t1: float, log: Log) -> StaticActions | None:
    """The lateral force method (Cl 4.3.3.2) with the design spectrum Sd (Cl 3.2.2.5), where
    the case gives the behaviour factor q; None without q."""
    st = case.structure
    q_factor = st.behaviour_factor
    if q_factor is None:
        log.note(
            "No behaviour factor given (structure.behaviour_factor): the lateral force method of "
            f"{STANDARD} Cl 4.3.3.2 is not applied; the sheet gives the elastic spectrum at T1 only."
        )
        return None
    h = spec.arguments(t1)
    args = {**h, "q": q_factor, "beta": LOWER_BOUND_FACTOR}
    log.rule("Behaviour factor: value given by user", Ref(EN1998_1, "Cl 3.2.2.5 (value given by user)"), "q", q_factor)
    log.rule(
        "Lower bound factor of the design spectrum",
        Ref(EN1998_1, "Cl 3.2.2.5(4)P"),
        r"\beta",
        LOWER_BOUND_FACTOR,
        note=NDP,
    )
    sd = log.formula("Design spectrum at T1", DESIGN_SPECTRUM, **args)  # the step writes its branch's condition
    limit = min(4.0 * h["tc"], 2.0)
    if t1 > limit:
        log.warn(
            f"T1 = {t1:.4g} s exceeds min(4·TC, 2.0 s) = {limit:.4g} s: {STANDARD} Cl 4.3.3.2.1(2) does not allow the "
            "lateral force method here (use modal response spectrum analysis); the values are for information."
        )
    storeys = len(st.levels) if st.levels is not None else None
    lam, why = correction_factor(t1, h["tc"], storeys)
    log.rule("Correction factor", Ref(EN1998_1, "Cl 4.3.3.2.2(1)"), r"\lambda", lam, note=why)
    coefficient = log.formula(
        "Base shear as a fraction of the seismic weight",
        base_shear_coefficient,
        key="design_coefficient",
        sd=sd,
        lam=lam,
    )
    wt = st.total_weight
    if wt is None:
        log.note("No seismic weight given (structure.seismic_weight or structure.levels): Fb is not computed.")
        return StaticActions(coefficient, "Design coefficient Sd(T1)·λ/g", None, None, "lateral force method")
    fb = log.formula("Seismic base shear force", base_shear, key="base_shear", sd=sd, wt=wt, lam=lam)
    forces = None
    if st.levels is not None:
        weights = np.array([lv.weight for lv in st.levels])
        heights = np.array([lv.height for lv in st.levels])
        forces = log.formula(
            "Horizontal force at each storey (mode shape linear in height)",
            level_forces,
            key="level_forces",
            fb=fb,
            weights=weights,
            heights=heights,
        )
    return StaticActions(coefficient, "Design coefficient Sd(T1)·λ/g", fb, forces, "lateral force method")


CODE = SeismicCode(
    name=NAME,
    title=Ref(EN1998_1).in_prose(),
    hazard=hazard,
    spectrum=spectrum,
    period=given_period,  # the period formulas are not built in
    equivalent_static=equivalent_static,
    scope=(
        Ref(EN1998_1).in_prose()
        + ": the horizontal elastic response spectrum (Cl 3.2.2.2) and, with a behaviour factor, "
        "the lateral force method (Cl 4.3.3.2). Not covered: the vertical spectrum, the displacement "
        "spectrum of Annex A, modal response spectrum analysis, torsional effects (Cl 4.3.3.2.4), "
        "second-order effects, the combination of components and the period formulas of Cl 4.3.3.2.2 "
        "(give T1)."
    ),
    built_in=(
        "Tables 3.2 and 3.3 (recommended S, TB, TC, TD), η (Eq. 3.6), β = 0.2; agR, γI and q are given by the user"
    ),
    document=EN1998_1,
    case_fields=("importance_factor", "damping"),
)
