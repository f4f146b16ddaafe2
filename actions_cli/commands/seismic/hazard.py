"""Step 1, the site hazard: Z, the annual probability P, kp and kpZ.

AS 1170.4–2007 Cl 3.2 and Table 3.2 in its 2007 form (Z by location, or as given),
Amendment 2 (2018) (the minimum Z = 0.08; it did not amend Cl 3.2), AS/NZS 1170.0 Appendix F,
Table F2 (P from the importance level and design working life, or as given), AS 1170.4
Cl 3.1 and Table 3.1 (kp, or as given), Amendment 2 Cl 3.3 and Table 3.3 (the minimum kpZ
for P).
"""

from __future__ import annotations

from actions_cli.citations import AS1170_4, Ref
from dataclasses import dataclass

from actions_cli.cases.seismic import SeismicCase
from actions_cli.commands.seismic.common import dimless, num, probability_text
from actions_cli.provisions import as1170_0, as1170_4
from actions_cli.sheet import CaseSheet
from actions_cli.commands.seismic.results import RESULTS

TABLE_3_2 = Ref(AS1170_4, as1170_4.TABLE_3_2, name="AS 1170.4")
AMDT_2 = as1170_4.AMENDMENT_2
TABLE_F2 = as1170_0.TABLE_F2


@dataclass(frozen=True)
class Hazard:
    """The site hazard (step 1), dimensionless."""

    location: str | None  # the Table 3.2 entry (None: Z given)
    z_table: float  # Z of Table 3.2, or as given
    z: float  # with the Amendment 2 minimum (where applied)
    z_raised: bool
    p: float | None  # annual probability of exceedance (None: not known)
    kp: float
    kpz_raw: float  # kp·Z
    kpz: float  # with the Table 3.3 minimum
    kpz_min: float | None  # the Table 3.3 minimum for P (None: none applies)
    kpz_raised: bool
    kpz_floor: float | None  # the least kpZ the Amendment 2 minimum values allow (Table 2.1 note)


def solve_hazard(case: SeismicCase) -> Hazard:
    """Z, P, kp and kpZ of the case (pure)."""
    site = case.site
    location = None
    if site.location is not None:
        location, z_table = as1170_4.hazard_factor_for(site.location)
    else:
        z_table = site.hazard_factor
    z, z_raised = as1170_4.hazard_factor_with_minimum(z_table) if site.minimum_hazard_factor else (z_table, False)
    p = case.annual_probability
    if p is None and case.importance_level is not None:
        p = as1170_0.earthquake_annual_probability(case.importance_level, case.design_working_life)
    kp = case.probability_factor if case.probability_factor is not None else as1170_4.probability_factor(p)
    kpz_raw = float(as1170_4.kpz_product(kp=kp, z=z))
    kpz, kpz_min, kpz_raised = as1170_4.kpz_with_minimum(kpz_raw, p)
    floor = as1170_4.minimum_kpz_allowed(kp, p, site.minimum_hazard_factor)
    return Hazard(location, z_table, z, z_raised, p, kp, kpz_raw, kpz, kpz_min, kpz_raised, floor)


def record_hazard(sheet: CaseSheet, case: SeismicCase, h: Hazard) -> None:
    """Step 1 on the sheet: Z, P, kp and kpZ."""
    _design_factor(sheet, case, h)
    _annual_probability(sheet, case, h)
    _design_kpz(sheet, case, h)


def _design_factor(sheet: CaseSheet, case: SeismicCase, h: Hazard) -> None:
    site, z_table, z = case.site, h.z_table, h.z
    if h.location is not None:
        name = h.location
        note = "" if name == site.location else f"'{site.location}' read as the Table 3.2 entry '{name}'"
        sheet.given("Z", f"hazard design factor, {name}", z_table, "", TABLE_3_2)
        # a table look-up: Table 3.2
        sheet.record(
            f"Hazard design factor of the site ({name})",
            Ref(AS1170_4, f"Cl 3.2, {as1170_4.TABLE_3_2}"),
            rf"Z = Z_{{\text{{Table 3.2}}}}(\text{{{name}}})",
            dimless(z_table),
            note=note,
        )
        sheet.notes.append(
            f"Z = {z_table:g} for {name} is the value of {TABLE_3_2}. Amendment 2 amended Table 3.2 "
            "(some entries were removed): check the value against the current table, and state "
            "site.hazard_factor in the case to override it."
        )
    else:
        # a given value
        sheet.record(
            "Hazard design factor: value given by user",
            Ref(AS1170_4, "Cl 3.2 (value given by user)"),
            "Z",
            dimless(z_table),
        )
    if site.minimum_hazard_factor:
        raised = h.z_raised
        zmin = as1170_4.MINIMUM_HAZARD_FACTOR
        # a rule: Amendment 2's minimum Z
        sheet.record(
            "Amendment 2 minimum hazard design factor",
            AMDT_2,
            r"Z = \max(Z, Z_{min})",
            dimless(z),
            substituted=rf"\max({num(z_table, 3)}, {num(zmin, 3)})",
            note=("raised to the minimum" if raised else "not less than the minimum: unchanged"),
        )
        if raised:
            sheet.notes.append(f"Z = {z_table:g} raised to the Amendment 2 minimum Z = {zmin:g}.")
    else:
        # a rule: the minimum Z not applied, by the user's choice
        sheet.record(
            "Amendment 2 minimum hazard design factor: not applied (by user)",
            AMDT_2.plus(" (not applied: site.minimum_hazard_factor is false)"),
            "Z",
            dimless(z),
        )
        sheet.warn(
            "The Amendment 2 minimum Z = 0.08 was not applied (site.minimum_hazard_factor: false): "
            "confirm that the site lies where the amendment does not set it."
        )
    sheet.report(RESULTS["hazard_factor"], z)


def _annual_probability(sheet: CaseSheet, case: SeismicCase, h: Hazard) -> None:
    p = h.p
    if case.annual_probability is not None:
        note = "overrides the importance level" if case.importance_level is not None else ""
        # a given value
        sheet.record(
            "Annual probability of exceedance: value given by user",
            TABLE_F2.plus(" (value given by user)"),
            "P",
            f"{probability_text(p)} ({p:.6g})",
            note=note,
        )
    elif case.importance_level is not None:
        il, life = case.importance_level, case.design_working_life
        sheet.given_text("P", "annual probability of exceedance", f"{probability_text(p)} ({p:.6g})", TABLE_F2)
        # a table look-up: AS/NZS 1170.0 Table F2
        sheet.record(
            f"Annual probability of exceedance for importance level {il}",
            TABLE_F2.plus(" (Australia)"),
            rf"P = P(\text{{IL}}\,{il},\ {life:g}\ \text{{years}})",
            f"{probability_text(p)} ({p:.6g})",
        )


def _design_kpz(sheet: CaseSheet, case: SeismicCase, h: Hazard) -> None:
    """kpZ with the Table 3.3 minimum."""
    kp, p, kpz, kpz_raw, floor, raised = h.kp, h.p, h.kpz, h.kpz_raw, h.kpz_min, h.kpz_raised
    if case.probability_factor is not None:
        # a given value
        sheet.record(
            "Probability factor: value given by user",
            Ref(AS1170_4, "Cl 3.1 (value given by user; Table 3.1 not used)"),
            "k_p",
            dimless(kp),
        )
    else:
        sheet.given("k_p", "probability factor", kp, "", Ref(AS1170_4, "Table 3.1", name="AS 1170.4"))
        # a table look-up: Table 3.1
        sheet.record(
            "Probability factor",
            Ref(AS1170_4, "Cl 3.1, Table 3.1"),
            rf"k_p = k_p(P = {probability_text(p)})",
            dimless(kp),
        )
    sheet.report(RESULTS["probability_factor"], kp)
    sheet.step("Hazard: kp times Z", as1170_4.kpz_product, value=kpz_raw, kp=kp, z=h.z)
    ref = AMDT_2.plus(", Cl 3.3 and Table 3.3")
    if floor is None:
        why = (
            "P is not known (kp given without annual_probability or importance_level)"
            if p is None
            else f"Table 3.3 sets no minimum for P = {probability_text(p)}"
        )
        # a rule: Table 3.3 sets no minimum here
        sheet.record("Minimum kpZ: none applies", ref, r"k_pZ", dimless(kpz), note=why)
        if p is None:
            sheet.warn(
                "The Table 3.3 minimum kpZ was not checked: state annual_probability (or "
                "importance_level) with probability_factor."
            )
    else:
        # a rule: Table 3.3's minimum kpZ
        sheet.record(
            "Minimum kpZ",
            ref,
            r"k_pZ = \max(k_pZ, (k_pZ)_{min})",
            dimless(kpz),
            substituted=rf"\max({num(kpz_raw)}, {num(floor, 3)})",
            note=("raised to the minimum" if raised else "not less than the minimum: unchanged"),
        )
        if raised:
            sheet.notes.append(
                f"kpZ = {kpz_raw:.4g} raised to the Table 3.3 minimum {floor:g} for P = {probability_text(p)}."
            )
    sheet.report(RESULTS["kpz"], kpz)
