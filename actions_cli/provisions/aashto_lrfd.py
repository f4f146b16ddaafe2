"""AASHTO LRFD Bridge Design Specifications, Article 3.6.5 — vehicle collision force on
bridge piers and abutments.

- 2012 (6th) edition and later: equivalent static force 600 kip (2669 kN), High; applied at
  5 ft (1.52 m) above ground, at 0–15° to the edge of pavement, Medium.
- Editions before the 6th (2012), e.g. 2007: 400 kip, High; at 4 ft above ground, Medium.
- Background crash-test vehicle: 80 000 lb tractor-trailer at 50 mph. Its equivalent
  crushing stiffness is not published with the article, so none is built in: the user
  states it.

Exact unit conversions: 1 kip = 4448.2216152605 N, 1 ft = 0.3048 m, 1 lb = 0.45359237 kg,
1 mile = 1609.344 m.
"""

from __future__ import annotations
from actions_cli.citations import AASHTO_LRFD, Ref


KIP = 4448.2216152605
"""One kip (1000 lbf) in N."""
FOOT = 0.3048
"""One foot in m."""
POUND = 0.45359237
"""One pound (mass) in kg."""
MPH = 1609.344 / 3600.0
"""One mile per hour in m/s."""

COLLISION_FORCE = 600.0 * KIP
"""AASHTO LRFD 3.6.5 (2012 and later): 600 kip equivalent static force, in N. High."""
COLLISION_HEIGHT = 5.0 * FOOT
"""Height of the 600 kip force above ground, 5 ft, in m. Medium."""
COLLISION_ANGLE_RANGE_DEG = (0.0, 15.0)
"""Direction of the force: 0–15° to the edge of pavement, in degrees. Medium."""
REFERENCE = Ref(AASHTO_LRFD, "Art. 3.6.5")

COLLISION_FORCE_2007 = 400.0 * KIP
"""AASHTO LRFD 3.6.5 (editions before the 6th, 2012): 400 kip, in N. High."""
COLLISION_HEIGHT_2007 = 4.0 * FOOT
"""Height of the 400 kip force above ground, 4 ft, in m. Medium."""
REFERENCE_2007 = Ref(
    AASHTO_LRFD, "Art. 3.6.5", name="AASHTO LRFD Bridge Design Specifications (editions before the 6th, 2012)"
)

TEST_VEHICLE_MASS = 80_000.0 * POUND
"""Background test vehicle: 80 000 lb tractor-trailer (36 287 kg), in kg."""
TEST_VEHICLE_SPEED = 50.0 * MPH
"""Background test vehicle speed: 50 mph (22.352 m/s), in m/s."""
TEST_VEHICLE_STIFFNESS = None
"""Crushing stiffness of the test vehicle: not published with Art. 3.6.5; the user states it."""
TEST_VEHICLE_REFERENCE = Ref(
    AASHTO_LRFD, "3.6.5 (2012) background: 80 000 lb tractor-trailer at 50 mph", name="AASHTO LRFD", sep=" "
)
