"""NZS 1170.5:2004 (incl. Amendment 1): the elastic site hazard spectrum C(T) = Ch(T)·Z·R·N(T, D)
and the equivalent static design action coefficient Cd(T1), behind the seismic-code interface
(``code: nzs1170.5``).

Pure data and functions on SI floats (accelerations m/s², periods s, distances m, forces N).
The standard itself was not available; every built-in value was confirmed against published
reproductions that agree with each other (confidence Medium, stated on every sheet): M.
Gauland, SLAT (Seismic Loss Assessment Tool), University of Canterbury, 2018 (``src/nzs.cpp``:
Ch, R, N); the NZS 1170.5 seismic coefficient functions published with the engineervsheep.com
article series "Functions for calculating the New Zealand seismic coefficient Cd(T)" (2020:
Ch in both forms, N, Z·R ≤ 0.7, kμ, the minimum Cd); and the NZS 1170.5:2004 methods of BVT
Consulting Ltd (BVT_Engineering_Methods, 2021–22: both Ch tables, Table 3.3, Table 3.5,
Table 3.7, Z·R ≤ 0.7, Sp, kμ, the minimum Cd, with their clause numbers). Built in:

* the spectral shape factor Ch(T) of Cl 3.1.2 for site subsoil classes A–E, the form for the
  modal response spectrum and numerical integration methods (1.0, 1.33, 1.12 at T = 0 rising
  to the plateau at 0.1 s) and the form for the equivalent static method (the plateau 1.89,
  2.36, 3.00, 3.00 for T < 0.4 s); the values the reproductions of the standard's table print
  at 0–4.5 s agree with the equations to their two decimals;
* the return period factor R of Table 3.5 at its listed annual probabilities (1/20 … 1/2500;
  between them R is not interpolated: the user gives ``site.return_period_factor``);
* the near-fault factor N(T, D) of Cl 3.1.6: 1.0 for an annual probability of 1/250 or more
  frequent, else Nmax(T) for D ≤ 2 km, 1 + (Nmax − 1)(20 − D)/18 for 2 < D ≤ 20 km and 1.0
  beyond, with Nmax(T) of Table 3.7 = 1.0 (T ≤ 1.5 s), 1.12 (2 s), 1.36 (3 s), 1.60 (4 s),
  1.72 (≥ 5 s), linear between;
* the cap Z·R ≤ 0.7;
* the hazard factor Z of Table 3.3 for Auckland (0.13), Wellington (0.40) and Christchurch
  (0.30, as amended by Amendment 1); any other site takes ``site.hazard_factor`` as given;
* the ultimate limit state equivalent static coefficient of Cl 5.2.1.1: Cd(T1) = C(T1)·Sp/kμ,
  kμ = μ for T1 ≥ 0.7 s, (μ − 1)T1/0.7 + 1 below (class E: μ for T1 ≥ 1 s or μ < 1.5, else
  (μ − 1.5)T1 + 1.5; T1 not less than 0.4 s), not less than max((Z/20 + 0.02)R, 0.03R), and
  the base shear V = Cd(T1)·Wt. μ and Sp are given (Sp default 1.0, the largest value).

Not built in (the user gives it or the sheet says it is not covered): D, the shortest distance
to a major fault (``site.fault_distance``, needed when N may exceed 1); the class D
interpolation by site period; the distribution of V over the levels, the serviceability limit
states and the limits of the equivalent static method; the period rule (T1 is given); periods
beyond 4.5 s (the range of the standard's Ch(T) table).

In the unified model's A–V–D terms Amax = Ch,max·Z·R·g on the plateau to T_c1 (0.3 s for A,
B and C, 0.56 s for D, 1.0 s for E); the spectrum then decays as T^-0.75 to 1.5 s (not the
paper's constant velocity), is constant velocity (Ch ∝ 1/T) from 1.5 s to T_c2 = 3 s and
constant displacement (Ch ∝ 1/T²) beyond, each scaled by N(T, D).
"""

from __future__ import annotations

from actions_cli.citations import AS1170_0, Cite, Document, PAPER, Ref, Refs, register
import math
import re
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
    listed_return_period,
)


NZS1170_5 = register(
    Document(
        "nzs1170.5",
        "NZS 1170.5:2004, Structural design actions — Part 5: Earthquake actions — New Zealand, incorporating "
        "Amendment No. 1. Standards New Zealand, 2004. Values confirmed from published reproductions: M. Gauland, "
        "SLAT (Seismic Loss Assessment Tool), University of Canterbury, 2018 (github.com/openslat/SLAT, "
        "src/nzs.cpp); NZS 1170.5 seismic coefficient functions, engineervsheep.com, 2020 "
        "(github.com/Agent6-6-6/NZS1170.5-Seismic-Coefficient-functions); BVT Consulting Ltd, NZS 1170.5:2004 "
        "methods, 2022 (github.com/BVT-Engineering/BVT_Engineering_Methods, nzs_1170_5.py).",
        ("NZS 1170.5:2004", "NZS 1170.5"),
    )
)
"""The standard this module implements, registered here (actions_cli.citations.register)."""

STANDARD = "NZS 1170.5:2004"
EDITION = Ref(NZS1170_5, "incl. Amendment 1")
NAME = "nzs1170.5"
CH = Ref(NZS1170_5, "Cl 3.1.2")
TABLE_3_3 = Ref(NZS1170_5, "Table 3.3")
TABLE_3_5 = Ref(NZS1170_5, "Table 3.5")
NEAR_FAULT = Ref(NZS1170_5, "Cl 3.1.6")
SPECTRUM_REF = Ref(NZS1170_5, "Section 3")
ESM_CLAUSE = Ref(NZS1170_5, "Cl 5.2.1.1")
#: How the built-in values were confirmed (the sheet's notes and README say so).
CONFIRMED = Cite(
    "confirmed against published reproductions that agree, not the standard itself (confidence Medium): "
    "M. Gauland, SLAT, University of Canterbury (2018); the engineervsheep.com ",
    Ref(NZS1170_5, name="NZS 1170.5").in_prose(),
    " seismic coefficient functions (2020); BVT Consulting Ltd's ",
    Ref(NZS1170_5).in_prose(),
    " methods (2022)",
)
SUBSOIL_CLASSES: tuple[str, ...] = ("A", "B", "C", "D", "E")
#: The longest period of the standard's Ch(T) table (s); the built-in spectrum ends there.
MAX_PERIOD = 4.5
#: Cap on Z·R.
MAX_ZR = 0.7
#: N(T, D) = 1 for an annual probability of exceedance of 1/250 or more frequent.
NEAR_FAULT_PROBABILITY = 1.0 / 250.0
#: Near-fault distance limits (m): Nmax within 2 km, tapering to 1 at 20 km.
NEAR_FAULT_D1 = 2000.0
NEAR_FAULT_D2 = 20000.0
#: Nmax(T) at these periods (s), linear between, constant outside.
NMAX_PERIODS = (1.5, 2.0, 3.0, 4.0, 5.0)
NMAX_VALUES = (1.0, 1.12, 1.36, 1.60, 1.72)
#: Table 3.5: return period factor R by return period (years).
RETURN_PERIOD_FACTORS: dict[int, float] = {
    20: 0.20,
    25: 0.25,
    50: 0.35,
    100: 0.5,
    250: 0.75,
    500: 1.0,
    1000: 1.3,
    2000: 1.7,
    2500: 1.8,
}
RETURN_PERIOD_RTOL = 0.01
#: Table 3.3 values built in (the three main centres; any other site gives site.hazard_factor).
HAZARD_FACTORS: dict[str, float] = {"Auckland": 0.13, "Wellington": 0.40, "Christchurch": 0.30}
#: Ends of the short-period rise, the T^-0.75 branch and the 1/T branch (s).
RISE_END = 0.1
DECAY_END = 1.5
VELOCITY_END = 3.0
#: The equivalent static method's form holds Ch at its 0.4 s value for shorter periods.
ESM_PERIOD = 0.4


@dataclass(frozen=True)
class Shape:
    """The constants of Ch(T) for a subsoil class: ch0 at T = 0, the plateau chp to tp, then
    a·(tb/T)^0.75 to 1.5 s, kv/T to 3 s, kd/T² beyond; esm: the equivalent static plateau."""

    ch0: float
    chp: float
    tp: float
    a: float
    tb: float
    kv: float
    kd: float
    esm: float


SHAPES: dict[str, Shape] = {
    "A": Shape(1.0, 2.35, 0.3, 1.60, 0.5, 1.05, 3.15, 1.89),
    "B": Shape(1.0, 2.35, 0.3, 1.60, 0.5, 1.05, 3.15, 1.89),
    "C": Shape(1.33, 2.93, 0.3, 2.0, 0.5, 1.32, 3.96, 2.36),
    "D": Shape(1.12, 3.0, 0.56, 2.4, 0.75, 2.14, 6.42, 3.00),
    "E": Shape(1.12, 3.0, 1.0, 3.0, 1.0, 3.32, 9.96, 3.00),
}

_KEY = re.compile(r"[^0-9a-z]+")


def subsoil_class_name(value: Any) -> str:
    return listed(
        value,
        SUBSOIL_CLASSES,
        f"{STANDARD}: unknown site subsoil class {value!r}; expected one of {', '.join(SUBSOIL_CLASSES)} "
        "(the Cl 3.1.3 classification is not encoded: state the class)",
    )


def location_name(location: Any) -> str:
    """The built-in Table 3.3 name of ``location`` (case and punctuation ignored)."""
    key = _KEY.sub("", str(location).casefold())
    for name in HAZARD_FACTORS:
        if _KEY.sub("", name.casefold()) == key:
            return name
    raise ProvisionLookupError(
        f"{TABLE_3_3}: the hazard factor of {location!r} is not built in (only {', '.join(HAZARD_FACTORS)} "
        "could be confirmed from published sources); read Table 3.3 and give site.hazard_factor"
    )


def return_period_factor(annual_probability: float) -> tuple[int, float]:
    """(return period, R) of Table 3.5 for an annual probability listed there (within 1 %)."""
    years = listed_return_period(annual_probability, RETURN_PERIOD_FACTORS, RETURN_PERIOD_RTOL)
    if years is None:
        listed_periods = ", ".join(f"1/{y}" for y in RETURN_PERIOD_FACTORS)
        raise ProvisionLookupError(
            f"{TABLE_3_5}: no return period factor is built in for an annual probability of exceedance of "
            f"1/{1.0 / float(annual_probability):.4g} (built in: {listed_periods}; values between them are not "
            "interpolated); read Table 3.5 and give site.return_period_factor"
        )
    return years, RETURN_PERIOD_FACTORS[years]


def near_fault_applies(annual_probability: float) -> bool:
    """N(T, D) may exceed 1 only for annual probabilities below 1/250 (Cl 3.1.6)."""
    return float(annual_probability) < NEAR_FAULT_PROBABILITY * (1.0 - RETURN_PERIOD_RTOL)


def check_case(site, annual_probability: float | None) -> None:
    """What the spectrum needs beyond the site model (raises ProvisionLookupError): the annual
    probability, R for it (Table 3.5 or given), and D where N(T, D) may exceed 1."""
    if annual_probability is None:
        raise ProvisionLookupError(
            f"{NAME}: give 'annual_probability' (for example 1/500): it gives the return period factor R "
            f"({TABLE_3_5}) and decides the near-fault factor ({NEAR_FAULT}); read AS/NZS 1170.0 for the "
            "annual probability of exceedance of the importance level and design working life"
        )
    if site.return_period_factor is None:
        return_period_factor(annual_probability)
    if near_fault_applies(annual_probability) and site.fault_distance is None:
        raise ProvisionLookupError(
            f"{NEAR_FAULT}: at an annual probability below 1/250 the near-fault factor N(T, D) depends on D, "
            "the shortest distance from the site to a major fault of the standard's list (not built in): give "
            "site.fault_distance (a distance over 20 km gives N = 1)"
        )


def nmax(period):
    """Nmax(T): 1.0 to 1.5 s, 1.12, 1.36, 1.60 at 2, 3, 4 s, 1.72 from 5 s, linear between."""
    return np.interp(np.asarray(period, dtype=float), NMAX_PERIODS, NMAX_VALUES)


def near_fault_factor(period, distance: float | None, annual_probability: float):
    """N(T, D) of Cl 3.1.6 (distance in m; None only where N = 1)."""
    t = np.asarray(period, dtype=float)
    if not near_fault_applies(annual_probability):
        return np.ones_like(t) if t.ndim else 1.0
    d = float(distance)
    if d <= NEAR_FAULT_D1:
        n = nmax(t)
    elif d <= NEAR_FAULT_D2:
        n = 1.0 + (nmax(t) - 1.0) * (NEAR_FAULT_D2 - d) / (NEAR_FAULT_D2 - NEAR_FAULT_D1)
    else:
        n = np.ones_like(t)
    return float(n) if np.ndim(n) == 0 else n


def spectral_shape_factor(period, subsoil_class: str, *, esm: bool = False):
    """Ch(T) of Cl 3.1.2 (vectorised): the modal form, or with ``esm`` the equivalent static form."""
    s = SHAPES[subsoil_class]
    t = np.asarray(period, dtype=float)
    if esm:
        t = np.maximum(t, ESM_PERIOD)
    with np.errstate(divide="ignore", invalid="ignore"):
        ch = np.select(
            [t < RISE_END, t <= s.tp, t <= DECAY_END, t <= VELOCITY_END],
            [s.ch0 + (s.chp - s.ch0) * t / RISE_END, s.chp, s.a * (s.tb / t) ** 0.75, s.kv / t],
            s.kd / t**2,
        )
    if esm:
        ch = np.minimum(ch, s.esm)  # the equivalent static form's tabulated plateau
    return float(ch) if ch.ndim == 0 else ch


# ---------------------------------------------------------------------------------------
# the spectrum as a piecewise formula (the step at T1)
# ---------------------------------------------------------------------------------------

_ARGS = {
    "period": "s",
    "zr": "",
    "n": "",
    "g": "m/s^2",
    "ch0": "",
    "chp": "",
    "tp": "s",
    "a": "",
    "tb": "s",
    "kv": "s",
    "kd": "s^2",
}
_SHOW = {"tp": "s", "tb": "s", "kv": "s", "kd": "s^2"}


@formula(
    ref=CH,
    latex=r"S_a = \left(C_{h0} + (C_{hp} - C_{h0})\frac{T}{0.1\,\mathrm{s}}\right) Z R\, N\, g",
    subst=(
        r"\left(<ch0> + (<chp> - <ch0>) \times \frac{<period>}{0.1\,\mathrm{s}}\right) \times <zr> \times <n>"
        r" \times <g>"
    ),
    units={**_ARGS, "t0": "s"},
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def short_period_rise(period, zr, n, g, ch0, chp, tp, a, tb, kv, kd, t0=RISE_END):
    """The short-period rise from Ch(0) to the plateau at 0.1 s (modal form)."""
    return (ch0 + (chp - ch0) * period / t0) * zr * n * g


@formula(
    ref=CH,
    latex=r"S_a = C_{hp}\, Z R\, N\, g",
    subst=r"<chp> \times <zr> \times <n> \times <g>",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def plateau(period, zr, n, g, ch0, chp, tp, a, tb, kv, kd):
    return chp * zr * n * g


@formula(
    ref=CH,
    latex=r"S_a = a \left(\frac{T_b}{T}\right)^{0.75} Z R\, N\, g",
    subst=r"<a> \times \left(\frac{<tb>}{<period>}\right)^{0.75} \times <zr> \times <n> \times <g>",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def decay(period, zr, n, g, ch0, chp, tp, a, tb, kv, kd):
    return a * (tb / period) ** 0.75 * zr * n * g


@formula(
    ref=CH,
    latex=r"S_a = \frac{k_v}{T}\, Z R\, N\, g",
    subst=r"\frac{<kv>}{<period>} \times <zr> \times <n> \times <g>",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def constant_velocity(period, zr, n, g, ch0, chp, tp, a, tb, kv, kd):
    return kv / period * zr * n * g


@formula(
    ref=CH,
    latex=r"S_a = \frac{k_d}{T^2}\, Z R\, N\, g",
    subst=r"\frac{<kd>}{<period>^2} \times <zr> \times <n> \times <g>",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def constant_displacement(period, zr, n, g, ch0, chp, tp, a, tb, kv, kd):
    return kd / period**2 * zr * n * g


#: The elastic site hazard spectrum Sa(T) = C(T)·g (the modal form of Ch), branches tried in order.
SPECTRUM = Piecewise(
    name="Sa(T)",
    ref=CH,
    branches=(
        Branch(r"0 \le T < 0.1\,\mathrm{s}", lambda period, **_: np.asarray(period) < RISE_END, short_period_rise),
        Branch(r"0.1\,\mathrm{s} \le T \le T_{c1}", lambda period, tp, **_: np.asarray(period) <= tp, plateau),
        Branch(r"T_{c1} < T \le 1.5\,\mathrm{s}", lambda period, **_: np.asarray(period) <= DECAY_END, decay),
        Branch(
            r"1.5\,\mathrm{s} < T \le 3\,\mathrm{s}",
            lambda period, **_: np.asarray(period) <= VELOCITY_END,
            constant_velocity,
        ),
        Branch(r"T > 3\,\mathrm{s}", lambda period, **_: np.asarray(period) > VELOCITY_END, constant_displacement),
    ),
)


def _shape_arguments(cls: str) -> dict[str, float]:
    s = SHAPES[cls]
    return {"ch0": s.ch0, "chp": s.chp, "tp": s.tp, "a": s.a, "tb": s.tb, "kv": s.kv, "kd": s.kd}


# ---------------------------------------------------------------------------------------
# the interface
# ---------------------------------------------------------------------------------------


def site_hazard_factor(site) -> float:
    """Z: Table 3.3 for a built-in centre, else as given."""
    return HAZARD_FACTORS[location_name(site.location)] if site.location is not None else site.hazard_factor


def site_return_period_factor(site, annual_probability: float) -> float:
    """R: as given, else Table 3.5 at the annual probability."""
    if site.return_period_factor is not None:
        return site.return_period_factor
    return return_period_factor(annual_probability)[1]


def hazard(case, log: Log) -> Hazard:
    """Z (Table 3.3 for a built-in centre, or given), R (Table 3.5 or given), Z·R ≤ 0.7, D."""
    site = case.site
    cls = subsoil_class_name(site.subsoil_class)
    p = case.annual_probability
    check_case(site, p)
    if site.location is not None:
        name = location_name(site.location)
        z = log.rule(
            f"Hazard factor ({name})",
            TABLE_3_3.plus(
                f" ({'as amended by Amendment 1; ' if name == 'Christchurch' else ''}confirmed from published "
                "reproductions)"
            ),
            "Z",
            HAZARD_FACTORS[name],
            key="hazard_factor",
            note="" if name == site.location else f"'{site.location}' read as '{name}'",
        )
    else:
        z = log.rule(
            "Hazard factor: value given by user", "Value given by user", "Z", site.hazard_factor, key="hazard_factor"
        )
    log.rule(
        "Annual probability of exceedance: value given by user",
        Cite("Value given by user (", Ref(AS1170_0, name="AS/NZS 1170.0", numbered=False), ")"),
        "P",
        f"1/{1 / p:.6g}",
    )
    if site.return_period_factor is not None:
        r = log.rule("Return period factor: value given by user", "Value given by user", "R", site.return_period_factor)
    else:
        years, r_table = return_period_factor(p)
        r = log.rule(f"Return period factor (P = 1/{years})", TABLE_3_5, "R", r_table)
    zr = log.rule(
        "Hazard factor times return period factor (not more than 0.7)",
        SPECTRUM_REF,
        r"Z R = \min(Z \times R,\ 0.7)",
        min(z * r, MAX_ZR),
        substituted=rf"\min({z:g} \times {r:g},\ 0.7)",
    )
    if z * r > MAX_ZR:
        log.note(f"Z·R = {z * r:.4g} exceeds 0.7: the spectrum uses Z·R = 0.7 ({SPECTRUM_REF}).")
    if near_fault_applies(p):
        d = site.fault_distance
        log.rule(
            "Shortest distance to a major fault: value given by user",
            "Value given by user (" + NEAR_FAULT + ")",
            "D",
            d,
            "m",
            display="km",
        )
        if d > NEAR_FAULT_D2:
            log.note(f"D = {d / 1e3:g} km > 20 km: N(T, D) = 1 ({NEAR_FAULT}).")
    else:
        d = site.fault_distance
        log.rule(
            "Near-fault factor (annual probability 1/250 or more frequent)",
            NEAR_FAULT,
            r"N(T, D) = 1",
            1.0,
        )
    log.note(
        f"Site subsoil class {cls} as stated by the user (the Cl 3.1.3 classification and the class D "
        "interpolation by site period are not encoded)."
    )
    return Hazard({"z": z, "r": r, "zr": zr, "d": d, "class": cls, "p": p}, p, None)


def _arguments(h: Hazard, period) -> dict[str, Any]:
    q = h.parameters
    n = near_fault_factor(period, q["d"], q["p"])
    return {"period": period, "zr": q["zr"], "n": n, "g": STANDARD_GRAVITY, **_shape_arguments(q["class"])}


def spectrum(case, h: Hazard, log: Log) -> ElasticSpectrum:
    """Amax = Ch,max·ZR·g, T_c1 = end of the plateau, T_c2 = 3 s; Vmax and Dmax from the branches."""
    q = h.parameters
    cls, zr, g = q["class"], q["zr"], STANDARD_GRAVITY
    s = SHAPES[cls]
    n_of = lambda t: float(near_fault_factor(t, q["d"], q["p"]))  # noqa: E731
    amax = log.rule(
        f"Maximum spectral acceleration (the plateau, class {cls})",
        Refs(CH.plus(" (the plateau, modal form)"), Ref(PAPER, "Sec. 2")),
        r"A_{max} = C_{h,max}\, Z R\, g",
        s.chp * zr * g,
        "m/s^2",
        display="g0",
        substituted=rf"{s.chp:g} \times {zr:.4g} \times {g:g}\ \mathrm{{m/s^2}}",
        key="max_acceleration",
    )
    log.rule("First corner period (end of the plateau)", CH, r"T_{c1}", s.tp, "s", key="corner_period_1")
    log.rule(
        "Second corner period (start of the constant displacement branch)",
        CH,
        r"T_{c2}",
        VELOCITY_END,
        "s",
        key="corner_period_2",
    )
    # RSV = T/2π·C(T)·g is largest at 1.5 s (end of the T^-0.75 rise of RSV) or at 3 s (the
    # 1/T branch scaled by N, which grows from 1.5 s): the larger of the two.
    v_decay = s.a * (s.tb / DECAY_END) ** 0.75 * DECAY_END * zr * n_of(DECAY_END) * g / (2 * math.pi)
    v_end = s.kv * zr * n_of(VELOCITY_END) * g / (2 * math.pi)
    vmax = log.rule(
        "Maximum spectral velocity (the constant velocity branch, 1.5–3 s)",
        Refs(CH, Ref(PAPER, "Eq. (2a)")),
        r"V_{max} = \max_{1.5\,\mathrm{s} \le T \le 3\,\mathrm{s}} \frac{T}{2\pi} C(T)\, g",
        max(v_decay, v_end),
        "m/s",
        display="mm/s",
        substituted=(
            rf"\max({v_decay * 1e3:.5g},\ {v_end * 1e3:.5g})\ \mathrm{{mm/s}}\ "
            rf"(T = 1.5\,\mathrm{{s}},\ 3\,\mathrm{{s}};\ N = {n_of(DECAY_END):.4g},\ {n_of(VELOCITY_END):.4g})"
        ),
        key="max_velocity",
    )
    n_end = n_of(MAX_PERIOD)
    if n_end == 1.0:
        dmax = log.rule(
            "Maximum spectral displacement (the constant displacement branch, T ≥ 3 s)",
            Refs(CH, Ref(PAPER, "Eq. (2b)")),
            r"D_{max} = \frac{k_d}{(2\pi)^2}\, Z R\, g",
            s.kd * zr * g / (2 * math.pi) ** 2,
            "m",
            display="mm",
            substituted=(
                rf"\frac{{{s.kd:g}\ \mathrm{{s^2}}}}{{(2\pi)^2}} \times {zr:.4g} \times {g:g}\ \mathrm{{m/s^2}}"
            ),
            key="max_displacement",
        )
    else:
        dmax = None
        log.rule(
            "Maximum spectral displacement: none (no displacement plateau)",
            NEAR_FAULT,
            r"RSD = \frac{k_d}{(2\pi)^2} Z R\, N(T, D)\, g\ (T > 3\,\mathrm{s})",
            f"none: N(T, D) grows with T beyond 3 s (N = {n_end:.4g} at 4.5 s), so RSD does",
        )
    return ElasticSpectrum(
        label=f"{STANDARD}, subsoil class {cls}",
        rsa=lambda t: SPECTRUM(**_arguments(h, np.asarray(t, dtype=float))),
        amax=amax,
        vmax=vmax,
        dmax=dmax,
        t1=s.tp,
        t2=VELOCITY_END,
        pga=None,
        construct=(
            f"{STANDARD}'s elastic site spectrum (the modal form of Ch(T)) in the unified model's terms (Sec. 2): "
            f"Amax = Ch,max·Z·R·g on the plateau from 0.1 s to T_c1 = {s.tp:g} s; then Ch decays as T^-0.75 to 1.5 s "
            "(RSV still grows there: not the paper's constant velocity), is constant velocity (Ch ∝ 1/T) from 1.5 s "
            "to T_c2 = 3 s and constant displacement (Ch ∝ 1/T²) beyond, each scaled by the near-fault factor "
            "N(T, D). The built-in spectrum ends at 4.5 s (the range of the standard's Ch(T) table), and so do "
            "the figures."
        ),
        piecewise=SPECTRUM,
        arguments=lambda t: _arguments(h, t),
        max_period=MAX_PERIOD,
    )


def period(case, log: Log) -> float:
    """T1 as given, within the 4.5 s of the standard's Ch(T) table."""
    t = given_period(case, log)
    if t > MAX_PERIOD:
        raise ProvisionLookupError(f"{STANDARD}: T1 = {t:g} s is beyond 4.5 s, the range of the Ch(T) table")
    return t


@formula(
    ref=CH.plus(" (equivalent static method form)"),
    latex=r"C(T_1) = C_h(T_1)\, Z R\, N(T_1, D)",
    subst=r"<ch> \times <zr> \times <n>",
    units={"ch": "", "zr": "", "n": ""},
    result_unit="",
)
def esm_coefficient(ch, zr, n):
    """C(T1) with the equivalent static method's Ch(T1)."""
    return ch * zr * n


def ductility_scaling(t1: float, mu: float, subsoil_class: str) -> tuple[float, str, str]:
    """kμ of Cl 5.2.1.1 (T1 not less than 0.4 s): its value, the rule's LaTeX and the rule with
    the values substituted."""
    t = max(t1, ESM_PERIOD)
    if subsoil_class == "E":
        if t >= 1.0 or mu < 1.5:
            return mu, r"k_\mu = \mu\ (\text{class E}: T_1 \ge 1\,\mathrm{s}\ \text{or}\ \mu < 1.5)", f"{mu:g}"
        return (
            (mu - 1.5) * t + 1.5,
            r"k_\mu = (\mu - 1.5)\,\frac{T_1}{1\,\mathrm{s}} + 1.5\ (\text{class E}: T_1 < 1\,\mathrm{s})",
            rf"({mu:g} - 1.5) \times \frac{{{t:.4g}\,\mathrm{{s}}}}{{1\,\mathrm{{s}}}} + 1.5",
        )
    if t >= 0.7:
        return mu, r"k_\mu = \mu\ (T_1 \ge 0.7\,\mathrm{s})", f"{mu:g}"
    return (
        (mu - 1.0) * t / 0.7 + 1.0,
        r"k_\mu = \frac{(\mu - 1)\,T_1}{0.7\,\mathrm{s}} + 1\ (T_1 < 0.7\,\mathrm{s})",
        rf"\frac{{({mu:g} - 1) \times {t:.4g}\,\mathrm{{s}}}}{{0.7\,\mathrm{{s}}}} + 1",
    )


@formula(
    ref=ESM_CLAUSE,
    latex=r"C_d(T_1) = \frac{C(T_1)\, S_p}{k_\mu}",
    subst=r"\frac{<c> \times <sp>}{<kmu>}",
    units={"c": "", "sp": "", "kmu": ""},
    result_unit="",
)
def design_action_coefficient(c, sp, kmu):
    """Cd(T1) before its minimum."""
    return c * sp / kmu


@formula(
    ref=ESM_CLAUSE.plus(" (the minimum)"),
    latex=r"C_{d,min} = \max\left(\left(\frac{Z}{20} + 0.02\right) R,\ 0.03\, R\right)",
    subst=r"\max\left(\left(\frac{<z>}{20} + 0.02\right) \times <r>,\ 0.03 \times <r>\right)",
    units={"z": "", "r": ""},
    result_unit="",
)
def minimum_coefficient(z, r):
    """The least Cd(T1) for the ultimate limit state."""
    return max((z / 20.0 + 0.02) * r, 0.03 * r)


@formula(
    ref=Ref(NZS1170_5, "(equivalent static method)"),
    latex=r"V = C_d(T_1)\, W_t",
    subst=r"<cd> \times <wt>",
    units={"cd": "", "wt": "N"},
    result_unit="N",
    display="kN",
)
def base_shear(cd, wt):
    """The horizontal seismic shear at the base (N)."""
    return cd * wt


def equivalent_static(case, spec: ElasticSpectrum, t1: float, log: Log) -> StaticActions | None:
    """The ultimate limit state equivalent static coefficient Cd(T1) = C(T1)·Sp/kμ with its
    minimum (Cl 5.2.1.1), the equivalent static form of Ch, and V = Cd(T1)·Wt."""
    site, st = case.site, case.structure
    cls = subsoil_class_name(site.subsoil_class)
    args = spec.arguments(t1)
    zr, n = args["zr"], float(args["n"])
    ch = log.rule(
        "Spectral shape factor for the equivalent static method",
        CH.plus(" (equivalent static method: Ch at 0.4 s for T1 < 0.4 s)"),
        r"C_h(T_1)",
        spectral_shape_factor(t1, cls, esm=True),
    )
    c = log.formula(
        "Elastic site hazard coefficient for the equivalent static method", esm_coefficient, ch=ch, zr=zr, n=n
    )
    source = "given" if st.given("ductility") else "default"
    mu = log.rule(
        f"Structural ductility factor ({'value given by user' if source == 'given' else 'default 1: elastic'})",
        "Value given by user" if source == "given" else "Default of this tool (μ = 1, elastic)",
        r"\mu",
        st.ductility,
    )
    sp_given = st.given("performance_factor")
    sp = log.rule(
        "Structural performance factor" + (": value given by user" if sp_given else " (default 1.0: not reduced)"),
        "Value given by user" if sp_given else "Default of this tool (Sp = 1.0, the largest value)",
        "S_p",
        st.performance_factor,
    )
    if not sp_given:
        log.note(
            f"Sp = 1.0 by default (the largest value, not reduced): {STANDARD} Cl 4.4 gives Sp by the ductility and "
            "the limit state; give structure.performance_factor to apply it."
        )
    kmu_value, kmu_rule, kmu_subst = ductility_scaling(t1, mu, cls)
    kmu = log.rule(
        "Inelastic spectrum scaling factor",
        ESM_CLAUSE.plus(" (T1 not less than 0.4 s)"),
        kmu_rule,
        kmu_value,
        substituted=kmu_subst,
    )
    raw = log.formula("Horizontal design action coefficient", design_action_coefficient, c=c, sp=sp, kmu=kmu)
    floor = log.formula(
        "Minimum horizontal design action coefficient (ultimate limit state)",
        minimum_coefficient,
        z=site_hazard_factor(site),
        r=site_return_period_factor(site, case.annual_probability),
    )
    cd = log.rule(
        "Design action coefficient (not less than the minimum)",
        ESM_CLAUSE,
        r"C_d(T_1) = \max(C_d(T_1),\ C_{d,min})",
        max(raw, floor),
        substituted=rf"\max({raw:.4g},\ {floor:.4g})",
        key="design_coefficient",
    )
    if floor > raw:
        log.note(f"Cd(T1) = {raw:.4g} is below the minimum {floor:.4g}: the minimum governs ({ESM_CLAUSE}).")
    modal = float(spec.rsa(t1)) / STANDARD_GRAVITY
    if c > modal * (1 + 1e-9):
        log.warn(
            f"At T1 = {t1:g} s the equivalent static form of C(T1) ({c:.4g}) exceeds the modal form ({modal:.4g}) "
            "that spectral_acceleration gives: the design coefficient uses the equivalent static form."
        )
    log.note(
        f"{STANDARD} equivalent static method for the ultimate limit state: Cd(T1) = C(T1)·Sp/kμ with its minimum "
        f"({ESM_CLAUSE}) and V = Cd(T1)·Wt. Not covered: the limits of the method's applicability (height, "
        "period, regularity), the serviceability limit states, the distribution of V over the levels, torsion "
        "and P-delta effects: check them against the standard."
    )
    wt = st.total_weight
    if wt is None:
        return StaticActions(cd, "Design action coefficient Cd(T1)", None, None, "equivalent static method")
    v = log.formula("Base shear", base_shear, key="base_shear", cd=cd, wt=wt)
    return StaticActions(cd, "Design action coefficient Cd(T1)", v, None, "equivalent static method")


CODE = SeismicCode(
    name=NAME,
    title=EDITION.in_prose(),
    hazard=hazard,
    spectrum=spectrum,
    period=period,
    equivalent_static=equivalent_static,
    scope=(
        EDITION + ": the elastic site hazard spectrum C(T) = Ch(T)·Z·R·N(T, D) (modal form) with the spectral "
        "values at T1, for periods up to 4.5 s, and the ultimate limit state equivalent static coefficient "
        "Cd(T1) (the equivalent static form of Ch, kμ, Sp as given, the minimum) with V = Cd(T1)·Wt. Not "
        "covered: the distribution of V over the levels, the limits of the equivalent static method, the "
        "serviceability limit states, the design spectrum for modal analysis, the site classification and the "
        "class D interpolation, the fault distances (D is given), Table 3.3 beyond Auckland, Wellington and "
        "Christchurch (Z is given), the vertical spectrum, the period rule (give T1)."
    ),
    built_in=(
        "Ch(T) for subsoil classes A–E in the modal and the equivalent static forms (Cl 3.1.2); R of Table 3.5 "
        "at 1/20 … 1/2500; N(T, D) with Nmax(T) of Table 3.7 (Cl 3.1.6); Z·R ≤ 0.7; Z of Table 3.3 for "
        "Auckland, Wellington and Christchurch; Cd(T1) with kμ and its minimum (Cl 5.2.1.1) — " + CONFIRMED
    ),
    document=NZS1170_5,
    case_fields=("annual_probability",),
)
