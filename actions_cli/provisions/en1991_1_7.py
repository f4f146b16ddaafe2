"""EN 1991-1-7:2006+A1:2014 (the consolidated edition, with Amendment A1 of 2014), Eurocode 1
Part 1-7: accidental actions — impact by road vehicles on supporting structures.

Table 4.1, Table C.1 and the vehicle stiffness k are recommended values that a National Annex
may replace, and Annex C is informative (:func:`national_annex_note`, on every sheet that uses
them).

- Annex C hard impact: F = vr·√(k·m), Eq. (C.1); duration Δt = √(m/k) (Annex C: its
  equation number could not be verified, so it is cited as "Annex C" only).
- Annex C, C.3 aberrant road vehicles: speed at the structure vr = √(v0² − 2·a·s); Table C.1
  design vehicles; equivalent vehicle stiffness k = 300 kN/m for lorries (the JCSS
  Probabilistic Model Code gives k = 300 ± 60 kN/m).
- Cl 4.3.1, Table 4.1: indicative equivalent static forces Fdx (direction of normal travel)
  and Fdy (perpendicular) on supporting structures.

Pure functions on SI floats / numpy arrays. References were checked against secondary public
sources (the standard itself was not available): Eq. (C.1) for the force; the duration and
the approach speed are cited by annex and clause only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actions_cli.citations import EN1991_1_7, JCSS, Ref
from actions_cli.errors import ProvisionLookupError
from actions_cli.formula import formula

KMH = 1.0 / 3.6
"""One km/h in m/s."""

EDITION = "EN 1991-1-7:2006+A1:2014"
"""The edition cited: the consolidated text with Amendment A1 (2014)."""


def national_annex_note(used: list[str]) -> str:
    """What a sheet that uses Annex C says about the standard's status (``used``: the
    recommended values it uses, e.g. ["Table 4.1", "Table C.1"])."""
    values = ""
    if used:
        listed = used[0] if len(used) == 1 else ", ".join(used[:-1]) + " and " + used[-1]
        values = f"; the values of {listed} used here are recommended values, which a National Annex may replace"
    return f"{EDITION}: Annex C is informative{values}. Check the National Annex that applies to the project."


# --------------------------------------------------------------------------- Annex C


@formula(
    ref=Ref(EN1991_1_7, "Annex C, Eq. (C.1)"),
    latex=r"F = v_r\sqrt{k\,m}",
    subst=r"<vr> \sqrt{<k> \cdot <m>}",
    units={"vr": "m/s", "k": "N/m", "m": "kg"},
    result_unit="N",
    display="kN",
)
def annex_c_force(vr, k, m):
    """Hard impact (rigid, immobile structure; object crushes linearly): F = vr·√(k·m)."""
    return vr * np.sqrt(k * m)


@formula(
    ref=Ref(EN1991_1_7, "Annex C"),
    latex=r"\Delta t = \sqrt{m/k}",
    subst=r"\sqrt{<m> / <k>}",
    units={"m": "kg", "k": "N/m"},
    result_unit="s",
)
def annex_c_duration(m, k):
    """Duration of the (rectangular) hard-impact force pulse: Δt = √(m/k)."""
    return np.sqrt(m / k)


@formula(
    ref=Ref(EN1991_1_7, "Annex C, C.3 (vr = 0 in the approach-speed expression)"),
    latex=r"s_b = \frac{v_0^2}{2a}",
    subst=r"\frac{<v0>^2}{2 \cdot <a>}",
    units={"v0": "m/s", "a": "m/s^2"},
    result_unit="m",
)
def stopping_distance(v0, a):
    """Distance in which a vehicle at v0 stops under constant deceleration a > 0: v0²/(2a)."""
    if np.any(a <= 0):
        raise ValueError(f"deceleration must be positive, got {a}")
    return v0**2 / (2.0 * a)


@formula(
    ref=Ref(EN1991_1_7, "Annex C, C.3"),
    latex=r"v_r = \sqrt{v_0^2 - 2\,a\,s}",
    subst=r"\sqrt{<v0>^2 - 2 \cdot <a> \cdot <s>}",
    units={"v0": "m/s", "a": "m/s^2", "s": "m"},
    result_unit="m/s",
)
def approach_speed(v0, a, s):
    """Speed at the structure after travelling s (m) at deceleration a from v0: √(v0² − 2as).

    Returns 0 where the vehicle stops before reaching the structure (s ≥ v0²/(2a)); use
    ``stops_before`` to tell that case apart. a ≥ 0 and s ≥ 0.
    """
    if np.any(a < 0) or np.any(s < 0):
        raise ValueError("deceleration and distance travelled must not be negative")
    remaining = v0**2 - 2.0 * a * s
    return np.sqrt(np.maximum(remaining, 0.0 * remaining))  # a zero in the same unit


@formula(
    ref=Ref(EN1991_1_7, "Annex C, C.3, solved for v0"),
    latex=r"v_{0,c} = \sqrt{v_c^2 + 2\,a\,s}",
    subst=r"\sqrt{(<vc>)^2 + 2 \cdot <a> \cdot <s>}",
    units={"vc": "m/s", "a": "m/s^2", "s": "m"},
    result_unit="m/s",
    display="km/h",
)
def speed_leaving_carriageway(vc, a, s):
    """Speed on leaving the carriageway that gives the impact speed vc after the approach."""
    return np.sqrt(vc**2 + 2.0 * a * s)


def stops_before(v0, a, s):
    """True where a vehicle at v0 decelerating at a stops within the distance s (vr = 0)."""
    return np.asarray(v0, dtype=float) ** 2 <= 2.0 * np.asarray(a, dtype=float) * np.asarray(s, dtype=float)


LORRY_STIFFNESS = 300e3
"""Equivalent vehicle stiffness k = 300 kN/m for lorries, in N/m.

EN 1991-1-7:2006+A1:2014 Annex C, C.3 (recommended value). Confidence Medium (JCSS Probabilistic
Model Code: 300 ± 60 kN/m, High).
"""
LORRY_STIFFNESS_REF = Ref(EN1991_1_7, "Annex C, C.3") + " (k = 300 kN/m; " + Ref(JCSS).in_prose() + " 300 ± 60 kN/m)"

TABLE_C1_DECELERATION = 3.0
"""Deceleration a = 3 m/s² of the Table C.1 design vehicles (m/s²). Medium."""


@dataclass(frozen=True)
class DesignVehicle:
    """A row of EN 1991-1-7 Table C.1: mass (kg), design speed v0 (m/s), deceleration (m/s²)."""

    key: str
    description: str
    mass: float
    speed: float
    deceleration: float
    reference: str = Ref(EN1991_1_7, "Annex C, Table C.1")
    confidence: str = "Medium"


TABLE_C1: dict[str, DesignVehicle] = {
    v.key: v
    for v in (
        DesignVehicle(
            "motorway-lorry",
            "Motorway, lorry",
            30_000.0,
            90 * KMH,
            TABLE_C1_DECELERATION,
        ),
        DesignVehicle(
            "urban-lorry",
            "Urban area, lorry",
            30_000.0,
            50 * KMH,
            TABLE_C1_DECELERATION,
        ),
        DesignVehicle(
            "courtyard-car",
            "Courtyards, cars only",
            1_500.0,
            20 * KMH,
            TABLE_C1_DECELERATION,
        ),
        DesignVehicle(
            "parking-car",
            "Parking garages, cars only",
            1_500.0,
            10 * KMH,
            TABLE_C1_DECELERATION,
        ),
    )
}
"""EN 1991-1-7 Table C.1 indicative design vehicles (Medium)."""


def table_c1(key: str) -> DesignVehicle:
    """The Table C.1 design vehicle ``key``; ProvisionLookupError lists the valid keys."""
    try:
        return TABLE_C1[key]
    except KeyError:
        raise ProvisionLookupError(
            f"EN 1991-1-7 Table C.1 has no design vehicle {key!r}; valid: {', '.join(TABLE_C1)}"
        ) from None


# --------------------------------------------------------------------------- Table 4.1

CAR_IMPACT_HEIGHT = 0.5
"""Cars: collision force at 0.5 m above the carriageway (EN 1991-1-7 Cl 4.3.1). Medium."""

LORRY_IMPACT_HEIGHT_RANGE = (0.5, 1.5)
"""Lorries: collision force between 0.5 m and 1.5 m above the carriageway (Cl 4.3.1). Medium."""


@dataclass(frozen=True)
class Table41Row:
    """EN 1991-1-7 Table 4.1: Fdx, Fdy (N) for a category of traffic; ``vehicle`` 'lorry' or 'car'."""

    key: str
    description: str
    fdx: float
    fdy: float
    vehicle: str
    reference: str = Ref(EN1991_1_7, "Cl 4.3.1, Table 4.1")
    confidence: str = "Medium"


TABLE_4_1: dict[str, Table41Row] = {
    r.key: r
    for r in (
        Table41Row("motorway", "Motorways and main roads", 1000e3, 500e3, "lorry"),
        Table41Row("country", "Country roads", 750e3, 375e3, "lorry"),
        Table41Row("urban", "Urban roads", 500e3, 250e3, "lorry"),
        Table41Row("courtyard-cars", "Courtyards and garages, cars", 50e3, 25e3, "car"),
        Table41Row("courtyard-lorries", "Courtyards and garages, lorries", 150e3, 75e3, "lorry"),
    )
}
"""EN 1991-1-7 Table 4.1 indicative equivalent static design forces (Medium)."""


def table_4_1(key: str) -> Table41Row:
    """The Table 4.1 row for the category ``key``; ProvisionLookupError lists the valid keys."""
    try:
        return TABLE_4_1[key]
    except KeyError:
        raise ProvisionLookupError(
            f"EN 1991-1-7 Table 4.1 has no category {key!r}; valid: {', '.join(TABLE_4_1)}"
        ) from None


def impact_height(vehicle: str) -> float | None:
    """Height (m) of the collision force above the carriageway (Cl 4.3.1).

    'car' → 0.5 m. 'lorry' → None: the force acts between 0.5 m and 1.5 m
    (``LORRY_IMPACT_HEIGHT_RANGE``). A single recommended height (a Note to Cl 4.3.1) is not
    verified from public sources, so none is built in: the designer checks the most
    onerous height in the range, or states one.
    """
    heights = {"car": CAR_IMPACT_HEIGHT, "lorry": None}
    try:
        return heights[vehicle]
    except KeyError:
        raise ProvisionLookupError(
            f"EN 1991-1-7 Cl 4.3.1 gives impact heights for {', '.join(heights)}, not {vehicle!r}"
        ) from None
