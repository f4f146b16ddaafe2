"""The vehicle and its speed at the pier: the vehicle inputs (preset or given), EN 1991-1-7:2006
Annex C, C.3 (stopping distance, speed after the approach, and C.3 solved for the speed on
leaving the carriageway)."""

from __future__ import annotations

import numpy as np

from actions_cli.cases.pier_collision import PierCollisionCase
from actions_cli.formula import formula
from actions_cli.provisions import en1991_1_7 as en
from actions_cli.sheet import CaseSheet, Quantity

from .common import q, shown


@formula(
    ref="EN 1991-1-7:2006 Annex C, C.3, solved for v0",
    latex=r"v_{0,c} = \sqrt{v_c^2 + 2\,a\,s}",
    subst=r"\sqrt{(<vc>)^2 + 2 \cdot <a> \cdot <s>}",
    units={"vc": "m/s", "a": "m/s^2", "s": "m"},
    result_unit="m/s",
    display="km/h",
)
def speed_leaving_carriageway(vc, a, s):
    """Speed on leaving the carriageway that gives the impact speed vc after the approach."""
    return np.sqrt(vc**2 + 2.0 * a * s)


def vehicle_inputs(sheet: CaseSheet, case: PierCollisionCase) -> tuple[float, float, float, float]:
    """The vehicle's mass, speed, crushing stiffness and restitution on the sheet; returns (m, v0, k, nu)."""
    v = case.vehicle
    preset = v.preset_data
    if preset is not None:
        sheet.given_text(
            r"\text{vehicle}",
            "design vehicle preset",
            f"{preset.id}: {preset.name}",
            f"{preset.reference} ({preset.confidence})",
        )
    m, src = v.value("mass")
    sheet.given("m", "vehicle mass", m, "kg", src, display="t")
    v0, src = v.value("speed")
    sheet.given("v_0", "vehicle speed", v0, "m/s", src, display="km/h")
    k, src = v.value("stiffness")
    sheet.given("k", "equivalent crushing stiffness of the vehicle", k, "N/m", src)
    nu, src = v.value("restitution")
    sheet.given(r"\nu", "coefficient of restitution", nu, "", src)
    return m, v0, k, nu


def impact_speed(sheet: CaseSheet, case: PierCollisionCase, v0: float) -> tuple[float, float | None, float | None]:
    """Speed at the pier (EN 1991-1-7 Annex C, C.3); returns (vr, a, s)."""
    ap = case.approach
    if ap is None:
        sheet.record(  # a rule: no approach, no speed lost
            "Speed of the vehicle at the pier: no approach given",
            "EN 1991-1-7:2006 Annex C, C.3 with s = 0",
            r"v_r = v_0",
            Quantity.from_si(v0, "m/s", "km/h"),
        )
        return v0, None, None
    s = sheet.given("s", "distance travelled after leaving the carriageway", ap.distance, "m")
    if ap.deceleration is not None:
        a = sheet.given("a", "deceleration over the approach", ap.deceleration, "m/s^2")
    else:
        preset = case.vehicle.preset_data
        a = sheet.given(
            "a",
            "deceleration over the approach",
            preset.deceleration,
            "m/s^2",  # type: ignore[union-attr]
            f"preset {preset.id}",
        )  # type: ignore[union-attr]
    if a > 0:
        s_b = sheet.step("Stopping distance of the vehicle", shown(en.stopping_distance), v0=v0, a=a)
        if en.stops_before(v0, a, s):
            sheet.record(  # a rule (Annex C, C.3)
                "The vehicle stops before it reaches the pier",
                "EN 1991-1-7:2006 Annex C, C.3",
                r"s \geq s_b \;\Rightarrow\; v_r = 0",
                Quantity.from_si(0.0, "m/s", "km/h"),
                note=f"s = {q(s, 'm')} ≥ s_b = {q(s_b, 'm')}: no impact",
            )
            return 0.0, a, s
    vr = sheet.step("Speed of the vehicle at the pier", shown(en.approach_speed), v0=v0, a=a, s=s, display="km/h")
    return vr, a, s
