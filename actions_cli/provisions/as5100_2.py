"""AS 5100.2-2004 Bridge design, Part 2: Design loads — Clause 10.2, collision load on
bridge supports.

Supports not protected by appropriate barriers take a minimum equivalent static ultimate
load of 2000 kN, combined with the ultimate dead load. The height of application could not
be verified from public sources, so none is built in (``COLLISION_HEIGHT = None``): the user
states it.

AS 5100.2:2017 Clause 11 value: not verified (Low) — never built in; the user states it.
"""

from __future__ import annotations
from actions_cli.citations import AS5100_2, Ref


COLLISION_LOAD = 2000e3
"""AS 5100.2-2004 Cl 10.2 minimum equivalent static ultimate collision load, in N. Medium."""
COLLISION_HEIGHT = None
"""Height of application: not verified (None); the user states it."""
REFERENCE = Ref(AS5100_2, "Cl 10.2")
CONFIDENCE = "Medium"
NOTE = (
    "Minimum equivalent static ultimate load on supports not behind appropriate barriers,"
    " combined with the ultimate dead load. Height of application not built in: state it."
    " AS 5100.2:2017 Cl 11 is not built in (not verified): state its value if it applies."
)
