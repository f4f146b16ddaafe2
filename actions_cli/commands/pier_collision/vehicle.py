"""The vehicle and its speed at the pier: the vehicle inputs (preset or given),
EN 1991-1-7:2006+A1:2014 Annex C, C.3 (stopping distance, speed after the approach, and C.3
solved for the speed on leaving the carriageway)."""

from __future__ import annotations

from dataclasses import dataclass


from actions_cli.citations import EN1991_1_7, Ref
from actions_cli.cases.pier_collision import PierCollisionCase
from actions_cli.provisions import en1991_1_7 as en
from actions_cli.sheet import CaseSheet, Quantity

from .common import q, shown


@dataclass(frozen=True)
class Vehicle:
    """The vehicle (SI): preset or given values."""

    m: float  # mass [kg]
    v0: float  # speed on leaving the carriageway [m/s]
    k: float  # equivalent crushing stiffness [N/m]
    nu: float  # coefficient of restitution


@dataclass(frozen=True)
class Approach:
    """The speed at the pier (EN 1991-1-7:2006+A1:2014 Annex C, C.3)."""

    vr: float  # impact speed [m/s] (0: the vehicle stops before the pier)
    a: float | None  # deceleration over the approach [m/s²] (None: no approach given)
    s: float | None  # distance to the pier [m]
    s_b: float | None  # stopping distance [m] (a > 0)
    stops: bool = False  # the vehicle stops before it reaches the pier (Annex C, C.3)


def solve_vehicle(case: PierCollisionCase) -> Vehicle:
    v = case.vehicle
    return Vehicle(v.value("mass")[0], v.value("speed")[0], v.value("stiffness")[0], v.value("restitution")[0])


def solve_approach(case: PierCollisionCase, v0: float) -> Approach:
    """Speed at the pier (EN 1991-1-7 Annex C, C.3), pure."""
    ap = case.approach
    if ap is None:
        return Approach(v0, None, None, None)
    s = ap.distance
    a = ap.deceleration if ap.deceleration is not None else case.vehicle.preset_data.deceleration  # type: ignore[union-attr]
    s_b = None
    if a > 0:
        s_b = float(en.stopping_distance(v0=v0, a=a))
        if en.stops_before(v0, a, s):
            return Approach(0.0, a, s, s_b, stops=True)
    return Approach(float(en.approach_speed(v0=v0, a=a, s=s)), a, s, s_b)


def vehicle_inputs(sheet: CaseSheet, case: PierCollisionCase) -> None:
    """The vehicle's mass, speed, crushing stiffness and restitution in the inputs table."""
    v = case.vehicle
    preset = v.preset_data
    if preset is not None:
        sheet.given_text(
            r"\text{vehicle}",
            "design vehicle preset",
            f"{preset.id}: {preset.name}",
            preset.reference + f" ({preset.confidence})",
        )
    m, src = v.value("mass")
    sheet.given("m", "vehicle mass", m, "kg", src, display="t")
    v0, src = v.value("speed")
    sheet.given("v_0", "vehicle speed", v0, "m/s", src, display="km/h")
    k, src = v.value("stiffness")
    sheet.given("k", "equivalent crushing stiffness of the vehicle", k, "N/m", src)
    nu, src = v.value("restitution")
    sheet.given(r"\nu", "coefficient of restitution", nu, "", src)


def record_approach(sheet: CaseSheet, case: PierCollisionCase, v0: float, ap: Approach) -> None:
    """Speed at the pier (EN 1991-1-7 Annex C, C.3) on the sheet."""
    if case.approach is None:
        sheet.record(  # a rule: no approach, no speed lost
            "Speed of the vehicle at the pier: no approach given",
            Ref(EN1991_1_7, "Annex C, C.3 with s = 0"),
            r"v_r = v_0",
            Quantity.from_si(v0, "m/s", "km/h"),
        )
        return
    a, s = ap.a, ap.s
    sheet.given("s", "distance travelled after leaving the carriageway", s, "m")
    if case.approach.deceleration is not None:
        sheet.given("a", "deceleration over the approach", a, "m/s^2")
    else:
        preset = case.vehicle.preset_data
        sheet.given("a", "deceleration over the approach", a, "m/s^2", f"preset {preset.id}")  # type: ignore[union-attr]
    if ap.s_b is not None:
        sheet.step("Stopping distance of the vehicle", shown(en.stopping_distance), value=ap.s_b, v0=v0, a=a)
        if ap.stops:
            sheet.record(  # a rule (Annex C, C.3)
                "The vehicle stops before it reaches the pier",
                Ref(EN1991_1_7, "Annex C, C.3"),
                r"s \geq s_b \;\Rightarrow\; v_r = 0",
                Quantity.from_si(0.0, "m/s", "km/h"),
                note=f"s = {q(s, 'm')} ≥ s_b = {q(ap.s_b, 'm')}: no impact",
            )
            return
    sheet.step(
        "Speed of the vehicle at the pier",
        shown(en.approach_speed),
        value=ap.vr,
        v0=v0,
        a=a,
        s=s,
        display="km/h",
    )
