"""Code loads against the design force: the loads compared (built-in EN 1991-1-7 and national
values, overridden or custom, with their sources and heights of application), the demand /
code-load ratio F_d / F_code (JSON key ``utilisation:<id>``), the impact speed each load
covers (every model linear in the speed, checked by re-running them all, 2DOF included), the
speed on leaving the carriageway that it allows (EN 1991-1-7:2006+A1:2014 Annex C, C.3), and the
comparison table and its notes."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from actions_cli.cases.pier_collision import CodeLoadEntry, PierCollisionCase
from actions_cli.citations import given_reference
from actions_cli.errors import CalculationError
from actions_cli.mechanics import collision
from actions_cli.mechanics.collision import covered_speed, utilisation
from actions_cli.provisions.en1991_1_7 import speed_leaving_carriageway
from actions_cli.sheet import CaseSheet, Quantity, Table

from .base import BaseActions, CodeLoadMoment, record_code_load_moments, solve_code_load_moments
from .common import q
from .demands import demand_curves
from .pier import PierModel
from .results import CODE_LOAD, COVERED_SPEED, UTILISATION

COVERED_SPEED_RTOL = 1e-9
"""Relative tolerance on F_d(v_c) = F_code when checking the covered speeds."""


def ratio_label(key: str) -> str:
    """Label of the ``utilisation:<key>`` result on the sheet."""
    return UTILISATION.item(key).label


RATIO_NOTE = (
    "Demand / code-load ratio = F_d / F_code: this vehicle's first-principles design force over the "
    "code's equivalent static load. Above 1, the code load does not cover the first-principles "
    "demand; it is not a member utilisation (no resistance is checked on this sheet)."
)


def solve_covered_speeds(m, k, nu, M, K, zeta, vr, Fd, F_code, rule="envelope"):
    """Impact speeds at which the design force equals each code load, checked numerically.

    Every model is positively homogeneous of degree 1 in the speed (linear springs, a
    contact that opens and closes at zero force), so v = vr·F_code/F_d; the demand models are
    re-run at those speeds and refined where they miss
    (:func:`actions_cli.mechanics.collision.speeds_for_forces`). Returns (speeds, largest
    relative miss after the solve).
    """
    return collision.speeds_for_forces(
        lambda v: demand_curves(m, k, nu, M, K, zeta, v, rule)["design"], vr, Fd, F_code, COVERED_SPEED_RTOL
    )


@dataclass(frozen=True)
class CodeLoadRow:
    """A code load as compared on the sheet."""

    key: str
    name: str
    force: float
    height: float | None
    reference: str
    force_source: str
    height_source: str
    height_range: tuple[float, float] | None = None
    note: str = ""  # what the code says of a built-in load (direction, heights, where it applies)

    def height_text(self, missing: str = "not stated") -> str:
        """Where the code load acts: its height, its range, or that it is not stated."""
        if self.height is not None:
            return q(self.height, "m")
        if self.height_range is not None:
            return f"{self.height_range[0]:g}–{self.height_range[1]:g} m (range)"
        return missing


def code_load_rows(case: PierCollisionCase) -> tuple[list[CodeLoadRow], bool]:
    """The code loads compared; returns (rows, whether the default set)."""
    entries, default = case.code_load_entries()
    return [_code_load_row(e) for e in entries], default


def record_code_load_inputs(sheet: CaseSheet, rows: list[CodeLoadRow], default: bool) -> None:
    """The code loads compared, as inputs on the sheet."""
    for r in rows:
        sheet.given(r"F_{code}", f"code load: {r.name}", r.force, "N", r.force_source)
        if r.height is not None:
            sheet.given(r"h_{code}", f"height of application: {r.name}", r.height, "m", r.height_source)
    stated = [f"{r.name}: {r.note}" for r in rows if r.note]
    if stated:
        sheet.notes.append("Code loads as their codes state them — " + " ".join(stated))
    if default:
        sheet.notes.append(
            "Code loads: no `code_loads` given, so the default set is compared: " + ", ".join(r.key for r in rows) + "."
        )


def _code_load_row(e: CodeLoadEntry) -> CodeLoadRow:
    b = e.builtin
    user = "value given by user"
    given = given_reference(e.reference) if e.reference is not None else None  # the user's own text
    if b is None:
        source = "given (" + given + ")"  # type: ignore[operator]
        return CodeLoadRow(e.key, e.name, e.force, e.height, given, source, source)  # type: ignore[arg-type]
    ref = given or b.reference
    force_src = user if e.force is not None else b.reference + f" ({b.confidence})"
    if e.height is not None:
        height_src = user
    else:
        height_src = b.reference + f" ({b.height_confidence or b.confidence})"
        if b.height_range is not None:
            lo, hi = b.height_range
            height_src += f"; range {lo:g}–{hi:g} m"
    return CodeLoadRow(
        b.id,
        e.name or b.name,
        e.force if e.force is not None else b.force,
        e.height if e.height is not None else b.height,
        ref,
        force_src,
        height_src,
        None if e.height is not None else b.height_range,
        b.note,
    )


@dataclass(frozen=True)
class CodeLoadComparison:
    """Each code load against the design force (SI): ratio, covered speed, and the solve's check."""

    ratios: list[float]  # F_d / F_code
    speeds_ratio: list[float]  # v_r·F_code/F_d (linearity in speed)
    speeds: list[float]  # the covered speeds, solved by re-running every model [m/s]
    miss: float  # the largest relative miss of F_d(v_c) = F_code after the solve
    drift: float  # the largest relative difference between speeds and speeds_ratio
    before: list[float]  # speed on leaving the carriageway that each load covers [m/s] (with an approach)
    moments: tuple[CodeLoadMoment, ...] = ()  # by base moment, per load (empty: no base actions)


def solve_code_loads(
    loads: list[CodeLoadRow], *, F_d, vr, a, s, m, k, nu, pier: PierModel, rule: str, base: BaseActions | None = None
):
    """Each code load against the design force (pure); None when no code loads are compared."""
    if not loads:
        return None
    ratios = [float(utilisation(Fd=F_d, Fc=r.force)) for r in loads]
    speeds_ratio = [float(covered_speed(vr=vr, Fc=r.force, Fd=F_d)) for r in loads]
    speeds, miss = solve_covered_speeds(m, k, nu, pier.M, pier.K, pier.zeta, vr, F_d, [r.force for r in loads], rule)
    if not miss <= 1e-6:
        raise CalculationError(f"could not solve for the speeds covered by the code loads (miss {miss:.3g})")
    drift = float(np.max(np.abs(np.asarray(speeds) / np.asarray(speeds_ratio) - 1.0)))
    before = []
    if a is not None and s is not None:
        before = [float(speed_leaving_carriageway(vc=vc, a=a, s=s)) for vc in speeds]
    moments = tuple(solve_code_load_moments(base, loads, vr))
    return CodeLoadComparison(ratios, speeds_ratio, [float(v) for v in speeds], miss, drift, before, moments)


def record_code_loads(
    sheet: CaseSheet,
    loads: list[CodeLoadRow],
    c: CodeLoadComparison | None,
    *,
    F_d,
    vr,
    a,
    s,
    pier: PierModel,
    default: bool,
    base: BaseActions | None = None,
) -> None:
    """Each code load against the design force (and the design base moment) on the sheet."""
    if c is None:
        sheet.notes.append("No code loads compared (`code_loads: []`).")
        return
    _utilisations(sheet, loads, c, F_d=F_d, vr=vr)
    _covered_speeds(sheet, loads, c)
    record_code_load_moments(sheet, base, loads, c.moments, vr=vr)
    for r, vc, v0c in zip(loads, c.speeds, c.before, strict=False):
        sheet.step(
            f"Speed on leaving the carriageway that {r.name} covers",
            speed_leaving_carriageway,
            value=v0c,
            vc=vc,
            a=a,
            s=s,
        )
    _table(sheet, loads, c, F_d=F_d, pier=pier, default=default, base=base)
    _governing_speeds(sheet, loads, c)
    _height_notes(sheet, loads, pier, base)


def _utilisations(sheet: CaseSheet, loads: list[CodeLoadRow], c: CodeLoadComparison, *, F_d, vr) -> None:
    """Demand / code-load ratio and covered speed (v_r·F_code/F_d) of each load, with a warning
    where the ratio is above 1."""
    sheet.notes.append(RATIO_NOTE)
    for r, u, vc in zip(loads, c.ratios, c.speeds_ratio, strict=True):
        sheet.step(f"Demand / code-load ratio for {r.name}", utilisation, value=u, Fd=F_d, Fc=r.force)
        sheet.step(
            f"Impact speed at which the design force equals {r.name}",
            covered_speed,
            value=vc,
            vr=vr,
            Fc=r.force,
            Fd=F_d,
        )
        sheet.report(CODE_LOAD.item(r.key, name=r.name), r.force)
        sheet.report(UTILISATION.item(r.key), u)
        if u > 1.0:
            sheet.warn(
                f"The design force {q(F_d, 'N')} exceeds the code load {r.name}, F_code = {q(r.force, 'N')}: "
                f"demand / code-load ratio {u:.3g}, so the code load does not cover this first-principles "
                f"demand; it covers this vehicle only up to an impact speed of {q(vc, 'm/s', 'km/h')}."
            )


def _covered_speeds(sheet: CaseSheet, loads: list[CodeLoadRow], c: CodeLoadComparison) -> None:
    """The covered speeds solved and checked by re-running every model, as results."""
    sheet.record(  # a numerical check of the solve above (no closed form)
        "Check: every model re-run at each covered speed (2DOF included) gives F_d(v_c) = F_code",
        "Numerical check of the linearity in speed (one vectorised 2DOF run)",
        r"\max_i \left|F_d(v_{c,i})/F_{code,i} - 1\right|",
        Quantity(c.miss, ""),
        note=f"the solved speeds differ from v_r·F_code/F_d by at most {c.drift:.1e} (relative)",
    )
    for r, vc in zip(loads, c.speeds, strict=True):
        sheet.report(COVERED_SPEED.item(r.key), vc)


def _table(
    sheet: CaseSheet,
    loads: list[CodeLoadRow],
    c: CodeLoadComparison,
    *,
    F_d,
    pier: PierModel,
    default: bool,
    base: BaseActions | None,
) -> None:
    """The table of the code loads compared with the design force (and base moment)."""
    by_moment = any(m.M is not None for m in c.moments)
    header = ["Code load", "Force", "Applied at", "Impact at", "Demand / code-load ratio"]
    if by_moment:
        header += ["Base moment", "Base moment ratio"]
    header.append("Impact speed covered")
    if c.before:
        header.append("Speed on leaving the carriageway")
    rows = []
    impact = q(pier.impact_height, "m") if pier.impact_height is not None else "not given (give pier.impact_height)"
    for i, r in enumerate(loads):
        row = [
            f"{r.name} [{r.key}]",
            q(r.force, "N"),
            r.height_text("not stated (give its height)"),
            impact,
            f"{F_d / r.force:.3g}",
        ]
        speed = q(c.speeds[i], "m/s", "km/h")
        if by_moment:
            mo = c.moments[i]
            if mo.M is None:
                row += ["—", "—"]
            else:
                row += [f"{q(mo.M, 'N*m', 'kN*m')} at {q(mo.h, 'm')}", f"{mo.ratio:.3g}"]
                speed = _speed_text(c.speeds[i], mo.speed)
        row.append(speed)
        if c.before:
            row.append(q(c.before[i], "m/s", "km/h"))
        rows.append(row)
    sheet.tables.append(
        Table(
            "Code loads compared with the design force"
            + (" and base moment" if by_moment else "")
            + (" (default set)" if default else ""),
            "sources in the inputs table; moments and speeds from the steps above",
            header,
            rows,
        )
    )


def _governs(by_force: float, by_moment: float) -> str:
    """Which comparison limits the covered speed: the lesser speed's (alike within round-off)."""
    if math.isclose(by_force, by_moment, rel_tol=1e-9):
        return "force and base moment alike"
    return "base moment governs" if by_moment < by_force else "force governs"


def _speed_text(by_force: float, by_moment: float) -> str:
    """The covered speed, the lesser of by force and by base moment, saying which governs."""
    return f"{q(min(by_force, by_moment), 'm/s', 'km/h')} ({_governs(by_force, by_moment)})"


def _governing_speeds(sheet: CaseSheet, loads: list[CodeLoadRow], c: CodeLoadComparison) -> None:
    """Which comparison, force or base moment, limits the speed each code load covers."""
    parts = []
    for r, vf, mo in zip(loads, c.speeds, c.moments, strict=False):
        if mo.speed is None:
            continue
        parts.append(
            f"{r.name} up to {q(min(vf, mo.speed), 'm/s', 'km/h')} ({_governs(vf, mo.speed)}: "
            f"{q(vf, 'm/s', 'km/h')} by force, "
            f"{q(mo.speed, 'm/s', 'km/h')} by base moment)"
        )
    if parts:
        sheet.notes.append(
            "Impact speed each code load covers, the lesser of the speeds at which the design force and the design "
            "base moment equal the code load's (`covered_speed:<id>` is the one by force): " + "; ".join(parts) + "."
        )


def _height_notes(sheet: CaseSheet, loads: list[CodeLoadRow], pier: PierModel, base: BaseActions | None) -> None:
    """Notes on code loads applied away from the impact height, or with no height built in."""
    if pier.impact_height is not None:
        h = pier.impact_height
        differ = [
            r
            for r in loads
            if (r.height is not None and abs(r.height - h) > 0.05)
            or (r.height is None and r.height_range is not None and not r.height_range[0] <= h <= r.height_range[1])
        ]
        if differ:
            sheet.notes.append(
                f"Code loads applied at heights other than the impact height ({q(pier.impact_height, 'm')}): "
                + ", ".join(f"{r.name} at {r.height_text()}" for r in differ)
                + ". Compare action effects (base shear, moment) as well as forces"
                + (": base moments are compared in the steps and table above." if base is not None else ".")
            )
    missing = [r.key for r in loads if r.height is None and r.height_range is None]
    if missing:
        sheet.notes.append(
            "No height of application built in for "
            + ", ".join(missing)
            + ": give it in the entry, e.g. `{id: ..., height: 1.2 m}`."
        )


def no_impact_code_loads(sheet: CaseSheet, loads: list[CodeLoadRow]) -> None:
    """The code loads when the vehicle stops before the pier: each with a demand / code-load ratio of 0."""
    for r in loads:
        sheet.report(CODE_LOAD.item(r.key, name=r.name), r.force)
        sheet.report(UTILISATION.item(r.key), 0.0)
    sheet.tables.append(
        Table(
            "Code loads (no impact)",
            "see the inputs for each load's source",
            ["Code load", "Force", "Applied at", "Demand / code-load ratio"],
            [[r.name, q(r.force, "N"), r.height_text(), "0"] for r in loads],
        )
    )
