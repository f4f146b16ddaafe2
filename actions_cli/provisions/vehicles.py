"""Cited design-vehicle presets for pier collision, by id.

- ``en1991-1-7:motorway-lorry``, ``en1991-1-7:urban-lorry``, ``en1991-1-7:courtyard-car``,
  ``en1991-1-7:parking-car``: EN 1991-1-7 Table C.1 (mass, design speed, deceleration 3 m/s²;
  Medium) with the Annex C vehicle stiffness k = 300 kN/m (recommended for lorries; Medium)
  for all four, cars included (state a car's own k where it is known). For example, Eq. (C.1)
  with these values gives 1500 kg at 20 km/h → F = 5.556·√(300e3·1500) = 117.9 kN (plain
  arithmetic, not a worked example of the standard). The EN values are recommended values a
  National Annex may replace.
- ``aashto:test-vehicle``: the AASHTO LRFD 3.6.5 background 80 000 lb tractor-trailer at
  50 mph; no stiffness is built in (``stiffness = None``): the user states it.
"""

from __future__ import annotations

from dataclasses import dataclass

from actions_cli.citations import Refs
from actions_cli.errors import ProvisionLookupError
from actions_cli.provisions import aashto_lrfd, en1991_1_7


@dataclass(frozen=True)
class Vehicle:
    """A design vehicle: mass (kg), speed (m/s), crushing stiffness (N/m) or None (user states it)."""

    id: str
    name: str
    mass: float
    speed: float
    stiffness: float | None
    reference: str
    deceleration: float | None = None
    confidence: str = "Medium"


def _en(row: en1991_1_7.DesignVehicle) -> Vehicle:
    return Vehicle(
        id=f"en1991-1-7:{row.key}",
        name=f"EN 1991-1-7 Table C.1, {row.description}",
        mass=row.mass,
        speed=row.speed,
        stiffness=en1991_1_7.LORRY_STIFFNESS,
        reference=Refs(row.reference, "k: " + en1991_1_7.LORRY_STIFFNESS_REF.in_prose()),
        deceleration=row.deceleration,
        confidence=row.confidence,
    )


VEHICLES: dict[str, Vehicle] = {
    v.id: v
    for v in (
        *(_en(row) for row in en1991_1_7.TABLE_C1.values()),
        Vehicle(
            id="aashto:test-vehicle",
            name="AASHTO LRFD 3.6.5 background test vehicle (80 000 lb at 50 mph)",
            mass=aashto_lrfd.TEST_VEHICLE_MASS,
            speed=aashto_lrfd.TEST_VEHICLE_SPEED,
            stiffness=aashto_lrfd.TEST_VEHICLE_STIFFNESS,
            reference=aashto_lrfd.TEST_VEHICLE_REFERENCE,
        ),
    )
}
"""Built-in design vehicles by id."""


def vehicle_preset_ids() -> list[str]:
    """The ids of the built-in design vehicles, in a fixed order."""
    return list(VEHICLES)


def vehicle_preset(id: str) -> Vehicle:
    """The built-in design vehicle ``id``; ProvisionLookupError lists the valid ids."""
    try:
        return VEHICLES[id]
    except KeyError:
        raise ProvisionLookupError(f"no built-in design vehicle {id!r}; valid ids: {', '.join(VEHICLES)}") from None
