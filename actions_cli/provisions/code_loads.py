"""Built-in code collision loads on bridge supports, by id, for comparison with a pier's
computed design force.

Ids: ``aashto-lrfd-3.6.5`` (600 kip, 6th edition of 2012 and later), ``aashto-lrfd-3.6.5-2007``
(400 kip, editions before the 6th: the id keeps the year of the last such edition),
``en1991-1-7-table-4.1:<category>`` for motorway, country, urban, courtyard-cars,
courtyard-lorries (Fdx, the force in the direction of normal travel; Fdy in
``perpendicular_force``), ``en1991-1-7-table-4.1:<category>:fdy`` (Fdy, perpendicular to the
direction of travel, as a load of its own), and ``as5100.2-2004`` (2000 kN). The data live in the document
modules; this module only names them.
"""

from __future__ import annotations

from dataclasses import dataclass

from actions_cli.errors import ProvisionLookupError
from actions_cli.provisions import aashto_lrfd, as5100_2, en1991_1_7


@dataclass(frozen=True)
class CodeLoad:
    """An equivalent static collision load from a code.

    ``force`` in N; ``height`` of application above ground or carriageway in m, or None when
    the code (as far as verified) gives none and the user must state it; ``height_range``
    (m, m) when the code gives a range; ``perpendicular_force`` (N) when the code gives a
    second, non-concurrent component. ``confidence`` grades the force, ``height_confidence``
    the height.
    """

    id: str
    name: str
    force: float
    height: float | None
    reference: str
    confidence: str
    note: str = ""
    height_confidence: str | None = None
    height_range: tuple[float, float] | None = None
    perpendicular_force: float | None = None


def _en_table_4_1(row: en1991_1_7.Table41Row, component: str = "fdx") -> CodeLoad:
    """The Table 4.1 row as a code load: Fdx (direction of normal travel) or Fdy (perpendicular)."""
    if row.vehicle == "lorry":
        lo, hi = en1991_1_7.LORRY_IMPACT_HEIGHT_RANGE
        height_note = (
            f"applied between {lo:g} m and {hi:g} m above the carriageway (Cl 4.3.1): check the "
            "most onerous height in that range, or state one"
        )
        height_range = en1991_1_7.LORRY_IMPACT_HEIGHT_RANGE
    else:
        height_note = f"applied {en1991_1_7.CAR_IMPACT_HEIGHT:g} m above the carriageway (Cl 4.3.1)"
        height_range = None
    pair = (
        f"Fdx = {row.fdx / 1e3:g} kN in the direction of normal travel; Fdy = {row.fdy / 1e3:g} kN "
        "perpendicular to it, not concurrent with Fdx"
    )
    if component == "fdx":
        id_, name, force = f"en1991-1-7-table-4.1:{row.key}", f"EN 1991-1-7 Table 4.1, {row.description} (Fdx)", row.fdx
    else:
        id_ = f"en1991-1-7-table-4.1:{row.key}:fdy"
        name = f"EN 1991-1-7 Table 4.1, {row.description} (Fdy, perpendicular to travel)"
        force = row.fdy
    return CodeLoad(
        id=id_,
        name=name,
        force=force,
        height=en1991_1_7.impact_height(row.vehicle),
        reference=row.reference,
        confidence=row.confidence,
        note=f"{pair}; {height_note}.",
        height_confidence="Medium",
        height_range=height_range,
        perpendicular_force=row.fdy if component == "fdx" else None,
    )


_LOADS: tuple[CodeLoad, ...] = (
    CodeLoad(
        id="aashto-lrfd-3.6.5",
        name="AASHTO LRFD 3.6.5 vehicle collision, 6th edition (2012) and later (600 kip)",
        force=aashto_lrfd.COLLISION_FORCE,
        height=aashto_lrfd.COLLISION_HEIGHT,
        reference=aashto_lrfd.REFERENCE,
        confidence="High",
        note=(
            "600 kip equivalent static force at 5 ft above ground, 0–15° to the edge of pavement,"
            " on piers within 30 ft of the roadway edge (from the 2012 edition on; earlier editions"
            " give 400 kip at 4 ft)."
        ),
        height_confidence="Medium",
    ),
    CodeLoad(
        id="aashto-lrfd-3.6.5-2007",
        name="AASHTO LRFD 3.6.5 vehicle collision, editions before the 6th of 2012 (400 kip)",
        force=aashto_lrfd.COLLISION_FORCE_2007,
        height=aashto_lrfd.COLLISION_HEIGHT_2007,
        reference=aashto_lrfd.REFERENCE_2007,
        confidence="High",
        note="400 kip equivalent static force at 4 ft above ground (the editions before that of 2012).",
        height_confidence="Medium",
    ),
    *(_en_table_4_1(row) for row in en1991_1_7.TABLE_4_1.values()),
    *(_en_table_4_1(row, "fdy") for row in en1991_1_7.TABLE_4_1.values()),
    CodeLoad(
        id="as5100.2-2004",
        name="AS 5100.2-2004 collision load on supports",
        force=as5100_2.COLLISION_LOAD,
        height=as5100_2.COLLISION_HEIGHT,
        reference=as5100_2.REFERENCE,
        confidence=as5100_2.CONFIDENCE,
        note=as5100_2.NOTE,
    ),
)

CODE_LOADS: dict[str, CodeLoad] = {load.id: load for load in _LOADS}
"""Built-in code loads by id."""


def code_load_ids() -> list[str]:
    """The ids of the built-in code loads, in a fixed order."""
    return list(CODE_LOADS)


def code_load(id: str) -> CodeLoad:
    """The built-in code load ``id``; ProvisionLookupError lists the valid ids."""
    try:
        return CODE_LOADS[id]
    except KeyError:
        raise ProvisionLookupError(f"no built-in code load {id!r}; valid ids: {', '.join(CODE_LOADS)}") from None
