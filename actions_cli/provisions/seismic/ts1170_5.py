"""TS 1170.5:2025 (New Zealand's earthquake hazard specification): the site parameters of
Table 3.1 and the elastic site spectrum, behind the seismic-code interface (``code: ts1170.5``).

Pure data and functions on SI floats (accelerations m/s², periods s).

Built in: Table 3.1 — PGA, Sa,s, Tc and Td (with the magnitude M and the distance D) for the
named locations, by annual probability of exceedance 1/25 … 1/2500 and site class I–VI — from
the data Standards New Zealand TS 1170.5:2025 Table 3.1, as published by GNS Science
(``data/ts1170_5_table_3_1_2025.csv``, the publisher's file unchanged); and the spectrum
shape, TS 1170.5:2025 Eqs 3.2–3.5: linear from PGA at T = 0 to Sa,s at 0.1 s, Sa,s to Tc,
Sa,s·Tc/T to Td, Sa,s·Tc/T·(Td/T)^0.5 beyond. Any other site takes its PGA, Sa,s, Tc and Td
as given. Site classes I–VI are stated by the user (the Vs30 classification is not encoded).

In the unified model's A–V–D terms Amax = Sa,s, Vmax = Sa,s·g·Tc/2π; beyond Td the spectral
displacement grows as T^0.5: the spectrum has no displacement plateau (no Dmax).

Not built in: an equivalent static method (this tool does not cite one for TS 1170.5; the
sheet gives the site spectrum and the spectral values at T1), the period rule (T1 is given),
the near-fault and other adjustments of the specification.
"""

from __future__ import annotations

import csv
import difflib
import functools
import re
from dataclasses import dataclass
from importlib import resources
from typing import Any

import numpy as np

from actions_cli.citations import Document, PAPER, Ref, Refs, register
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
    plateau_velocity,
)


TS1170_5 = register(
    Document(
        "ts1170.5",
        "TS 1170.5:2025, Structural design actions — Part 5: Earthquake actions — New Zealand (Technical "
        "Specification). Standards New Zealand, 2025. Table 3.1 site parameters as published by GNS Science "
        "(GNS-Science/TS1170.5-SDP, deliverables/v2/TS1170-5_Table3-1_2025.csv).",
        ("TS 1170.5:2025", "TS 1170.5"),
    )
)
"""The standard this module implements, registered here (actions_cli.citations.register)."""

STANDARD = "TS 1170.5:2025"
NAME = "ts1170.5"
TABLE_3_1 = Ref(TS1170_5, "Table 3.1")
DATA_FILE = "ts1170_5_table_3_1_2025.csv"
#: How the data are cited.
DATA_SOURCE = "Standards New Zealand " + TABLE_3_1.in_prose() + ", as published by GNS Science"
SITE_CLASSES: tuple[str, ...] = ("I", "II", "III", "IV", "V", "VI")
#: Table 3.1's annual probabilities of exceedance (return periods, years).
RETURN_PERIODS: tuple[int, ...] = (25, 50, 100, 250, 500, 1000, 2500)
#: End of the short-period rise of the spectrum (s).
RAMP_END_PERIOD = 0.1
RETURN_PERIOD_RTOL = 0.01
EQS = Ref(TS1170_5, "Eqs 3.2–3.5")


@dataclass(frozen=True)
class SiteParameters:
    """One class of one row of Table 3.1: PGA and Sa,s in g, Tc and Td in s."""

    pga: float
    sas: float
    tc: float
    td: float


@dataclass(frozen=True)
class Row:
    """One row of Table 3.1: a location at an annual probability, with M, D and the six classes."""

    location: str
    return_period: int
    magnitude: float
    distance: str  # km as printed ("0.0", ">20", "n/a")
    classes: dict[str, SiteParameters]


_NON_ALNUM = re.compile(r"[^0-9a-z]+")


def _key(name: Any) -> str:
    return _NON_ALNUM.sub("", str(name).casefold())


@functools.cache
def table_3_1() -> dict[tuple[str, int], Row]:
    """Table 3.1 by (normalised location name, return period)."""
    text = resources.files("actions_cli.provisions").joinpath("data", DATA_FILE).read_text(encoding="utf-8-sig")
    rows: dict[tuple[str, int], Row] = {}
    for rec in csv.DictReader(text.splitlines()):
        rp = int(rec["apoe"].strip().removeprefix("1/"))
        classes = {
            c: SiteParameters(
                float(rec[f"{c}-PGA"]), float(rec[f"{c}-Sas"]), float(rec[f"{c}-Tc"]), float(rec[f"{c}-Td"])
            )
            for c in SITE_CLASSES
        }
        rows[(_key(rec["location_ascii"]), rp)] = Row(rec["location"], rp, float(rec["M"]), rec["D"], classes)
        rows.setdefault((_key(rec["location"]), rp), rows[(_key(rec["location_ascii"]), rp)])
    return rows


@functools.cache
def locations() -> dict[str, str]:
    """Normalised name → the location's name as Table 3.1 prints it."""
    return {k: row.location for (k, _), row in table_3_1().items()}


def location_name(location: Any) -> str:
    """The Table 3.1 name of ``location`` (case and punctuation ignored); an unknown name
    raises ProvisionLookupError with the nearest listed names."""
    names = locations()
    found = names.get(_key(location))
    if found is None:
        near = difflib.get_close_matches(_key(location), list(names), n=3, cutoff=0.0)
        raise ProvisionLookupError(
            f"{TABLE_3_1}: location {location!r} is not listed; nearest listed names: "
            f"{', '.join(names[k] for k in near)}. For another site give site.pga, site.sas, site.tc and site.td."
        )
    return found


def site_class_name(site_class: Any) -> str:
    return listed(
        site_class,
        SITE_CLASSES,
        f"{STANDARD}: unknown site class {site_class!r}; expected one of {', '.join(SITE_CLASSES)} "
        "(Vs30 ≥ 750, 450–750, 300–450, 250–300, 200–250, 150–200 m/s)",
    )


def return_period(annual_probability: float) -> int:
    """The Table 3.1 return period of an annual probability of exceedance (within 1 %)."""
    found = listed_return_period(annual_probability, RETURN_PERIODS, RETURN_PERIOD_RTOL)
    if found is None:
        listed_periods = ", ".join(f"1/{r}" for r in RETURN_PERIODS)
        raise ProvisionLookupError(
            f"{TABLE_3_1}: no site parameters for an annual probability of exceedance of "
            f"1/{1.0 / float(annual_probability):.4g}; the table lists {listed_periods}. For another probability "
            "give site.pga, site.sas, site.tc and site.td."
        )
    return found


def site_row(location: str, annual_probability: float) -> Row:
    """The row of Table 3.1 for a location and an annual probability of exceedance."""
    name = location_name(location)
    return table_3_1()[(_key(name), return_period(annual_probability))]


def site_parameters(location: str, annual_probability: float, site_class: str) -> SiteParameters:
    """PGA (g), Sa,s (g), Tc (s), Td (s) of Table 3.1."""
    return site_row(location, annual_probability).classes[site_class_name(site_class)]


_ARGS = {"period": "s", "pga": "m/s^2", "sas": "m/s^2", "tc": "s", "td": "s"}
_SHOW = {"pga": "g0", "sas": "g0"}


@formula(
    ref=EQS,
    latex=r"S_a = PGA + (S_{a,s} - PGA)\,\frac{T}{0.1\,\mathrm{s}}",
    subst=r"<pga> + (<sas> - <pga>) \times \frac{<period>}{0.1\,\mathrm{s}}",
    units={**_ARGS, "t0": "s"},
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def rise(period, pga, sas, tc, td, t0=RAMP_END_PERIOD):
    """The short-period rise from PGA at T = 0 to Sa,s at T = t0 = 0.1 s (TS 1170.5 Eq. 3.2)."""
    return pga + (sas - pga) * period / t0


@formula(
    ref=EQS,
    latex=r"S_a = S_{a,s}",
    subst=r"<sas>",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def plateau(period, pga, sas, tc, td):
    return sas


@formula(
    ref=EQS,
    latex=r"S_a = S_{a,s}\,\frac{T_c}{T}",
    subst=r"<sas> \times \frac{<tc>}{<period>}",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def velocity(period, pga, sas, tc, td):
    return sas * tc / period


@formula(
    ref=EQS,
    latex=r"S_a = S_{a,s}\,\frac{T_c}{T}\left(\frac{T_d}{T}\right)^{0.5}",
    subst=r"<sas> \times \frac{<tc>}{<period>} \times \left(\frac{<td>}{<period>}\right)^{0.5}",
    units=_ARGS,
    result_unit="m/s^2",
    display="g0",
    show=_SHOW,
)
def long_period(period, pga, sas, tc, td):
    return sas * tc / period * np.sqrt(td / period)


#: The elastic site spectrum Sa(T), TS 1170.5:2025 Eqs 3.2–3.5 (branches tried in order).
SPECTRUM = Piecewise(
    name="Sa(T)",
    ref=EQS,
    branches=(
        Branch(r"0 \le T < 0.1\,\mathrm{s}", lambda period, **_: np.asarray(period) < RAMP_END_PERIOD, rise),
        Branch(r"0.1\,\mathrm{s} \le T < T_c", lambda period, tc, **_: np.asarray(period) < tc, plateau),
        Branch(r"T_c \le T < T_d", lambda period, td, **_: np.asarray(period) < td, velocity),
        Branch(r"T \ge T_d", lambda period, td, **_: np.asarray(period) >= td, long_period),
    ),
)


def hazard(case, log: Log) -> Hazard:
    """PGA, Sa,s, Tc, Td (Table 3.1 for a location, or given), with M and D of the row."""
    site = case.site
    cls = site_class_name(site.site_class)
    p = case.annual_probability
    g = STANDARD_GRAVITY
    if site.location is not None:
        row = site_row(site.location, p)
        par = row.classes[cls]
        where = f"{row.location}, P = 1/{row.return_period}, site class {cls}"
        note = (
            ""
            if _key(row.location) == _key(site.location) and row.location == site.location
            else f"'{site.location}' read as '{row.location}'"
        )
        ref = TABLE_3_1.plus(" (data as published by GNS Science)")
        pga = log.rule(
            f"Peak ground acceleration ({where})",
            ref,
            "PGA",
            par.pga * g,
            "m/s^2",
            display="g0",
            note=note,
            key="peak_ground_acceleration",
        )
        sas = log.rule(
            f"Short-period spectral acceleration ({where})", ref, "S_{a,s}", par.sas * g, "m/s^2", display="g0"
        )
        tc = log.rule(f"Spectral acceleration corner period ({where})", ref, "T_c", par.tc, "s")
        td = log.rule(f"Spectral velocity corner period ({where})", ref, "T_d", par.td, "s")
        log.rule(
            f"Magnitude and distance of the row ({row.location}, P = 1/{row.return_period})",
            ref,
            r"M,\ D",
            f"M = {row.magnitude:g}; D = {row.distance} km",
        )
        log.note(
            f"Site parameters of {row.location} from {DATA_SOURCE} (the publisher's data file of the table); "
            "site class as stated by the user (the Vs30 "
            "classification is not encoded)."
        )
        probability = 1.0 / row.return_period
    else:
        ref = Ref(TS1170_5, "(value given by user)")
        pga = log.rule(
            "Peak ground acceleration: value given by user",
            ref,
            "PGA",
            site.pga,
            "m/s^2",
            display="g0",
            key="peak_ground_acceleration",
        )
        sas = log.rule(
            "Short-period spectral acceleration: value given by user", ref, "S_{a,s}", site.sas, "m/s^2", display="g0"
        )
        tc = log.rule("Spectral acceleration corner period: value given by user", ref, "T_c", site.tc, "s")
        td = log.rule("Spectral velocity corner period: value given by user", ref, "T_d", site.td, "s")
        log.note(f"Site parameters PGA, Sa,s, Tc and Td given by the user for site class {cls}.")
        probability = p
    return Hazard({"pga": pga, "sas": sas, "tc": tc, "td": td, "class": cls}, probability, pga)


def _arguments(h: Hazard, period) -> dict[str, Any]:
    q = h.parameters
    return {"period": period, "pga": q["pga"], "sas": q["sas"], "tc": q["tc"], "td": q["td"]}


def spectrum(case, h: Hazard, log: Log) -> ElasticSpectrum:
    """Amax = Sa,s, T_c1 = Tc, Vmax = Sa,s·Tc/2π, T_c2 = Td; no Dmax (displacement grows as T^0.5)."""
    q = h.parameters
    amax = log.rule(
        "Maximum spectral acceleration (the plateau)",
        Refs(EQS.plus(" (the plateau)"), Ref(PAPER, "Sec. 2")),
        r"A_{max} = S_{a,s}",
        q["sas"],
        "m/s^2",
        display="g0",
        key="max_acceleration",
    )
    log.rule("First corner period (end of the plateau)", EQS, r"T_{c1} = T_c", q["tc"], "s", key="corner_period_1")
    log.rule(
        "Second corner period (end of the constant velocity branch)",
        EQS,
        r"T_{c2} = T_d",
        q["td"],
        "s",
        key="corner_period_2",
    )
    vmax = log.formula(
        "Maximum spectral velocity (the constant velocity branch)",
        plateau_velocity,
        key="max_velocity",
        amax=amax,
        t1=q["tc"],
    )
    log.rule(
        "Maximum spectral displacement: none (no displacement plateau)",
        EQS,
        r"RSD = \left(\frac{T}{2\pi}\right)^2 S_a \propto T^{0.5}\ (T \ge T_d)",
        "none: RSD grows as T^0.5 beyond Td",
    )
    return ElasticSpectrum(
        label=f"{STANDARD}, site class {q['class']}",
        rsa=lambda t: SPECTRUM(**_arguments(h, np.asarray(t, dtype=float))),
        amax=amax,
        vmax=vmax,
        dmax=None,
        t1=q["tc"],
        t2=q["td"],
        pga=h.pga,
        construct=(
            f"{STANDARD}'s spectrum in the unified model's terms (Sec. 2): Amax = Sa,s on the plateau to Tc, "
            "constant velocity Vmax = Sa,s·g·Tc/2π from Tc to Td; beyond Td, Sa = Sa,s·Tc/T·(Td/T)^0.5, so the "
            "spectral displacement grows as T^0.5: there is no displacement plateau (no Dmax), unlike the "
            "paper's tri-linear construct. Below 0.1 s the spectrum rises linearly from PGA."
        ),
        piecewise=SPECTRUM,
        arguments=lambda t: _arguments(h, t),
    )


def equivalent_static(case, spec: ElasticSpectrum, t1: float, log: Log) -> StaticActions | None:
    """None: no equivalent static method is built in for TS 1170.5 (the scope says so)."""
    log.note(
        f"{STANDARD} gives the site hazard; this sheet gives the elastic site spectrum and the spectral values "
        "at T1 only. No equivalent static method is applied (the design actions follow the structural design "
        "standard used with the specification: check them there)."
    )
    return None


CODE = SeismicCode(
    name=NAME,
    title=Ref(TS1170_5).in_prose(),
    hazard=hazard,
    spectrum=spectrum,
    period=given_period,  # the period formulas are not built in
    equivalent_static=equivalent_static,
    scope=(
        Ref(TS1170_5).in_prose()
        + ": the site parameters of Table 3.1 (or given) and the elastic site spectrum, with the "
        "spectral values at T1. Not covered: an equivalent static method, the design spectrum and its "
        "structural factors, near-fault and basin adjustments, the vertical spectrum, the period rule (give T1)."
    ),
    built_in="Table 3.1 (" + DATA_SOURCE + "): PGA, Sa,s, Tc, Td, M, D for its locations, 1/25 … 1/2500, classes I–VI",
    document=TS1170_5,
    case_fields=("annual_probability",),
)
