"""Step 3, the structure: period, Sp/μ, EDC, seismic weight, base shear and level forces.

AS 1170.4–2007 Cl 6.2.3 (T1 = 1.25·kt·hn^0.75, or as given), Section 1 (scope: importance
level 1 is exempt from earthquake design), Table 6.5(A) (Sp/μ for steel and concrete),
Table 2.1 (EDC, 2007 form, or as stated), Cl 6.2 (Wt = Σ Wi, the design coefficient
kpZ·Ch(T1)·Sp/μ and V), Cl 6.3 (Fi = kF,i·V with k from T1), Cl 5.3 (EDC I: Fi = 0.1 Wi, so
the design coefficient is 0.1) and statics (storey shears and overturning moments).
"""

from __future__ import annotations

from actions_cli.citations import AS1170_4, Ref, Refs
import math
from dataclasses import dataclass

import numpy as np

from actions_cli import units
from actions_cli.cases.seismic import SeismicCase
from actions_cli.commands.seismic.common import STD, check, dimless, num
from actions_cli.commands.seismic.spectrum import AtPeriod, record_at_period, solve_at_period
from actions_cli.mechanics import spectrum as avd
from actions_cli.provisions import as1170_4
from actions_cli.sheet import CaseSheet, Quantity, Table
from actions_cli.units import format_number
from actions_cli.commands.seismic.results import RESULTS

NOT_DETERMINED = "not determined"
#: Text of the design results of an importance level 1 structure (exempt by Section 1).
NOT_REQUIRED = "not required (IL1)"


@dataclass(frozen=True)
class Structure:
    """Step 3 solved (SI): period, spectrum at T1, EDC, design coefficient, V and level forces."""

    kt: float | None  # Cl 6.2.3 period coefficient (height and system given)
    t_formula: float | None  # Eq. 6.2(7)
    t: float  # T1 used
    spec: avd.TrilinearSpectrum  # the site's spectrum (step 2)
    at: AtPeriod
    exempt: bool  # importance level 1, no category stated (Section 1)
    sp_mu: float | None
    hn: float | None
    edc_table: tuple[str, str] | None  # (category, the Table 2.1 row taken)
    edc: str | None  # the category used (stated, or from Table 2.1), or None
    edc_reason: str  # why no category could be found ("" otherwise)
    cd: float | None  # Cl 6.2.1 design coefficient
    wt_levels: float | None  # Σ Wi of the stated levels
    wt: float | None  # the seismic weight used
    heights: np.ndarray | None
    weights: np.ndarray | None
    k: float | None  # Cl 6.3 distribution exponent (not EDC I)
    forces: np.ndarray | None  # level forces Fi (bottom first)
    v: float | None  # base shear


def _solve_period(case: SeismicCase) -> tuple[float | None, float | None, float]:
    st = case.structure
    kt = t_formula = None
    if st.height is not None and st.system is not None:
        kt = as1170_4.period_coefficient(st.system)
        t_formula = float(as1170_4.fundamental_period(kt=kt, hn=st.height))
    return kt, t_formula, (st.period if st.period is not None else t_formula)


def _solve_edc(case: SeismicCase, kpz: float, hn: float | None) -> tuple[tuple[str, str] | None, str | None, str]:
    il, table, reason = case.importance_level, None, ""
    if il is not None and as1170_4.exempt_from_earthquake_design(il):
        pass
    elif il is not None and hn is not None:
        table = as1170_4.earthquake_design_category(il, kpz, case.site.subsoil_class, hn)
    else:
        reason = "no structure height hn" if hn is None else "no importance level"
        if hn is None and il is None:
            reason = "no structure height hn and no importance level"
    stated = case.earthquake_design_category
    return table, (stated if stated is not None else (table[0] if table else None)), reason


def _solve_height(case: SeismicCase) -> float | None:
    st = case.structure
    if st.height is None and st.levels is not None:
        return st.levels[-1].height
    return st.height


def solve_structure(case: SeismicCase, spec: avd.TrilinearSpectrum, kpz: float) -> Structure:
    """The structure's values (pure). An importance level 1 structure with no stated category is
    exempt from earthquake design (Section 1): its period and spectral values are given, its
    design coefficient and base shear are the text "not required (IL1)" on the sheet, and it
    has no level forces."""
    st = case.structure
    kt, t_formula, t = _solve_period(case)
    at = solve_at_period(case, spec, kpz, t)
    exempt = il1_exempt(case)
    hn = None if exempt else _solve_height(case)
    edc_table, edc, reason = _solve_edc(case, kpz, hn)
    if exempt:
        edc = None
    sp_mu = cd = wt_levels = wt = heights = weights = k = forces = v = None
    if not exempt:
        sp_mu = float(as1170_4.performance_over_ductility(sp=st.performance_factor, mu=st.ductility))
        cd = float(as1170_4.base_shear_coefficient(kpz=kpz, ch=at.ch, sp=st.performance_factor, mu=st.ductility))
        if st.levels is not None:
            heights = np.array([lv.height for lv in st.levels])
            weights = np.array([lv.weight for lv in st.levels])
            wt_levels = float(sum(lv.weight for lv in st.levels))
        wt = st.seismic_weight if st.seismic_weight is not None else wt_levels
    if wt is not None and edc == "I":
        if weights is not None:
            forces = np.asarray(as1170_4.edc1_level_force(weight=weights), dtype=float)
            v = float(np.sum(forces))
        else:
            v = float(as1170_4.edc1_base_shear(wt=wt))
    elif wt is not None:
        v = float(as1170_4.base_shear(coefficient=cd, wt=wt))
        if weights is not None:
            k = float(as1170_4.distribution_exponent(t1=t))
            forces = np.asarray(as1170_4.level_forces(v=v, weights=weights, heights=heights, k=k), dtype=float)
            check(float(np.sum(forces)), v, "level forces sum to V")
    return Structure(
        kt,
        t_formula,
        t,
        spec,
        at,
        exempt,
        sp_mu,
        hn,
        edc_table,
        edc,
        reason,
        cd,
        wt_levels,
        wt,
        heights,
        weights,
        k,
        forces,
        v,
    )


def _period(sheet: CaseSheet, case: SeismicCase, sol: Structure) -> None:
    st = case.structure
    formula_period, t = sol.t_formula, sol.t
    if sol.kt is not None:
        kt = sol.kt
        sheet.given("k_t", "period coefficient", kt, "", Ref(AS1170_4, "Cl 6.2.3", name="AS 1170.4"))
        # a table look-up: kt of Cl 6.2.3 for the structural system
        sheet.record(f"Period coefficient for the system '{st.system}'", Ref(AS1170_4, "Cl 6.2.3"), "k_t", dimless(kt))
        note = "for comparison only: the given period is used" if st.period is not None else ""
        sheet.step(
            "Fundamental natural period",
            as1170_4.fundamental_period,
            value=formula_period,
            kt=kt,
            hn=st.height,
            note=note,
        )
    if st.period is not None:
        # a given value: the user's period replaces the formula's
        sheet.record(
            "Fundamental natural period: value given by user", "Value given by user", "T_1", Quantity(st.period, "s")
        )
        if formula_period is not None:
            sheet.notes.append(
                f"The given period T1 = {st.period:.4g} s is used; Eq. 6.2(7) gives "
                f"{formula_period:.4g} s for the stated height and system."
            )
    sheet.report(RESULTS["period"], t)


def _sp_mu(sheet: CaseSheet, case: SeismicCase, sol: Structure) -> None:
    st = case.structure
    mu, sp = st.ductility, st.performance_factor
    listed = as1170_4.is_listed_sp_mu(mu, sp)
    pairs = ", ".join(f"μ = {m:g} with Sp = {s:g}" for m, s in as1170_4.SP_MU_STEEL_CONCRETE)
    sheet.step(
        "Structural performance factor over ductility",
        as1170_4.performance_over_ductility,
        value=sol.sp_mu,
        sp=sp,
        mu=mu,
        note="a combination listed in Table 6.5(A)" if listed else "not a listed combination",
    )
    if not listed:
        same_mu = [s for m, s in as1170_4.SP_MU_STEEL_CONCRETE if math.isclose(m, mu, abs_tol=1e-6)]
        extra = ""
        if same_mu:
            extra = f" For μ = {mu:g} the table lists Sp = {same_mu[0]:g}; Sp = {sp:g} is " + (
                "conservative." if sp > same_mu[0] else "NOT conservative."
            )
        sheet.warn(
            f"(μ, Sp) = ({mu:g}, {sp:g}) is not a combination listed in Table 6.5(A) for steel and "
            f"concrete ({pairs}).{extra} For other systems or materials read Table 6.5(A)/(B) and "
            "state both values."
        )


def il1_exempt(case: SeismicCase) -> bool:
    """Importance level 1 with no category stated: exempt from earthquake design (Section 1)."""
    il = case.importance_level
    return il is not None and as1170_4.exempt_from_earthquake_design(il) and case.earthquake_design_category is None


def _edc_from_table(sheet: CaseSheet, il: int, table: tuple[str, str], kpz_floor: float | None) -> str:
    """The category of Table 2.1 (2007 form), recorded with the row taken and the amendment note."""
    cat, rule = table
    # a table look-up: Table 2.1 (the row taken is the note)
    sheet.record(
        "Earthquake design category",
        Ref(AS1170_4, f"{as1170_4.TABLE_2_1}"),
        r"\text{EDC} = f(\text{IL},\ k_pZ,\ \text{site class},\ h_n)",
        cat,
        note=rule.removeprefix(f"{STD} {as1170_4.TABLE_2_1}: "),
    )
    rows = as1170_4.unreachable_edc_rows(il, kpz_floor)
    lost = ""
    if rows:
        which = "one band" if len(rows) == 1 else f"{len(rows)} bands"
        lost = (
            f" With kpZ ≥ {kpz_floor:.3g} in this case, {which} of the 2007 table can no longer be "
            f"reached ({'; '.join(rows)})."
        )
    sheet.notes.append(
        f"The earthquake design category is looked up in {as1170_4.TABLE_2_1}: Amendment 2 amended "
        "Table 2.1 and the amended table is not built in, while the Amendment 2 minimum values of Z "
        f"and kpZ are applied.{lost} Check the category against the current Table 2.1, and state "
        "earthquake_design_category in the case to override it."
    )
    sheet.warn(
        f"The earthquake design category EDC {cat} comes from the 2007 form of Table 2.1: Amendment 2 "
        "amended the table and the amended form could not be verified. Check the category against the "
        "current Table 2.1 (state earthquake_design_category to fix it)."
    )
    return cat


def _edc(sheet: CaseSheet, case: SeismicCase, sol: Structure, kpz_floor: float | None) -> None:
    """EDC from Table 2.1 and/or as stated ("I", "II", "III" or not determined).

    Importance level 1 is exempt by the standard's scope (Section 1): recorded as such, with
    no category unless one is stated.
    """
    il, edc, reason = case.importance_level, sol.edc, sol.edc_reason
    computed = None
    if il is not None and as1170_4.exempt_from_earthquake_design(il):
        # a rule: the scope exempts importance level 1
        sheet.record(
            "Earthquake design: importance level 1",
            as1170_4.SCOPE,
            r"\text{IL} = 1",
            NOT_REQUIRED,
            note="importance level 1 structures are exempt from earthquake design",
        )
    elif sol.edc_table is not None:
        computed = _edc_from_table(sheet, il, sol.edc_table, kpz_floor)
    stated = case.earthquake_design_category
    if stated is not None:
        # a given value: the category stated in the case
        sheet.record(
            "Earthquake design category: value given by user",
            Ref(AS1170_4, "Table 2.1 (value given by user)"),
            r"\text{EDC}",
            stated,
        )
        if il is not None and as1170_4.exempt_from_earthquake_design(il):
            sheet.warn(
                f"Importance level 1 is exempt from earthquake design ({as1170_4.SCOPE}); the stated "
                f"EDC {stated} is used, so the structure is designed for earthquake actions by choice."
            )
        elif computed is not None and stated != computed:
            sheet.warn(f"The stated EDC {stated} differs from Table 2.1's EDC {computed}; the stated EDC is used.")
    if edc is not None:
        sheet.report(RESULTS["earthquake_design_category"], edc)
    elif il1_exempt(case):
        sheet.report(RESULTS["earthquake_design_category"], NOT_REQUIRED)
    else:
        sheet.report(RESULTS["earthquake_design_category"], NOT_DETERMINED)
        sheet.warn(
            f"The earthquake design category cannot be determined ({reason}"
            + (", importance level 4" if il == 4 else "")
            + "): Table 2.1 needs the importance level and the structure height hn. The design "
            "forces follow the equivalent static analysis; state structure.height or "
            "earthquake_design_category."
        )
        sheet.notes.append(
            f"Earthquake design category not determined ({reason}): Table 2.1 needs the "
            "importance level and the structure height; state earthquake_design_category "
            "to fix it."
        )


def _weight(sheet: CaseSheet, case: SeismicCase, sol: Structure) -> None:
    st = case.structure
    if st.levels is None:
        return
    wt_levels = sol.wt_levels
    terms = " + ".join(units.format_number(lv.weight / 1e3, 6, True) for lv in st.levels)
    # a rule of Cl 6.2: Wt is the sum of the stated level weights, written out term by term
    sheet.record(
        "Seismic weight as the sum of the level weights",
        Ref(AS1170_4, "Cl 6.2 (Wt = Σ Wi)"),
        r"W_t = \sum_i W_i",
        Quantity.from_si(wt_levels, "N", "kN"),
        substituted=rf"({terms})\,\mathrm{{kN}}",
        note=f"{len(st.levels)} levels",
    )
    if st.seismic_weight is None:
        return
    diff = abs(wt_levels - st.seismic_weight) / st.seismic_weight
    # a rule: the input consistency check (1 %) of the two stated weights
    sheet.record(
        "Check: the level weights agree with the given seismic weight",
        "Input consistency (within 1 %)",
        r"\frac{|\sum W_i - W_t|}{W_t}",
        Quantity(100 * diff, "%"),
        note="the given Wt is used for V; the level weights distribute it",
    )


def _level_table(
    sheet: CaseSheet, title: str, ref: str, heights, weights, forces, share=None, k: float | None = None
) -> None:
    shears = as1170_4.storey_shears(forces)
    moments = as1170_4.overturning_moments(forces, heights)
    header = ["level", "hᵢ (m)", "Wᵢ (kN)"]
    if share is not None:
        header.append(f"Wᵢ·hᵢ^k, k = {k:.3g} (kN·m^k)")
    header += ["Fᵢ (kN)", "storey shear below (kN)", "overturning moment at hᵢ (kN·m)"]
    rows = []
    n = len(heights)
    for i in reversed(range(n)):
        row = [str(i + 1), format_number(heights[i], 4, True), num(weights[i] / 1e3)]
        if share is not None:
            row.append(num(share[i] / 1e3))
        row += [num(forces[i] / 1e3), num(shears[i] / 1e3), num(moments[i + 1] / 1e3)]
        rows.append(row)
    base = ["base", "0", ""] + ([""] if share is not None else []) + ["", num(shears[0] / 1e3), num(moments[0] / 1e3)]
    rows.append(base)
    sheet.tables.append(Table(title, ref, header, rows))


def _edc1_level_forces(sheet: CaseSheet, sol: Structure) -> None:
    """EDC I, Cl 5.3: Fi = 0.1 Wi at each level, their sum V and the level table."""
    heights, weights, forces, v = sol.heights, sol.weights, sol.forces, sol.v
    sheet.step_vector(
        "EDC I: horizontal force at each level (simplified method)",
        as1170_4.edc1_level_force,
        substituted=r"0.1 \times W_i",
        values=forces,
        weight=weights,
    )
    sheet.report(RESULTS["level_forces"], forces)
    # a rule (statics): V is the sum of the level forces recorded in the step above
    sheet.record(
        "EDC I: total horizontal force",
        Ref(AS1170_4, "Cl 5.3 (statics: sum of Fi)"),
        r"V = \sum_i F_i",
        Quantity.from_si(v, "N", "kN"),
    )
    _level_table(
        sheet,
        "EDC I level forces, storey shears and overturning moments (level 1 = bottom)",
        Refs(Ref(AS1170_4, "Cl 5.3 (Fi = 0.1 Wi)"), "statics"),
        heights,
        weights,
        forces,
    )


def _level_forces(sheet: CaseSheet, sol: Structure) -> None:
    """Cl 6.3: the exponent k, Fi at each level (summing to V) and the level table."""
    heights, weights, forces, k = sol.heights, sol.weights, sol.forces, sol.k
    sheet.step("Exponent of the vertical distribution", as1170_4.distribution_exponent, value=k, t1=sol.t)
    sheet.step_vector(
        "Horizontal equivalent static force at each level",
        as1170_4.level_forces,
        values=forces,
        v=sol.v,
        weights=weights,
        heights=heights,
        k=k,
    )
    sheet.report(RESULTS["level_forces"], forces)
    _level_table(
        sheet,
        "Level forces, storey shears and overturning moments (level 1 = bottom)",
        Refs(Ref(AS1170_4, "Cl 6.3"), "statics"),
        heights,
        weights,
        forces,
        share=weights * heights**k,
        k=k,
    )


def _base_shear(sheet: CaseSheet, case: SeismicCase, sol: Structure) -> None:
    _weight(sheet, case, sol)
    if sol.wt is None:
        sheet.notes.append(
            "No seismic weight given (structure.seismic_weight or structure.levels): the base "
            "shear and level forces are not computed."
        )
        return
    if sol.edc == "I":
        if sol.weights is not None:
            _edc1_level_forces(sheet, sol)
        else:
            sheet.step(
                "EDC I: total horizontal force (simplified method)", as1170_4.edc1_base_shear, value=sol.v, wt=sol.wt
            )
        sheet.report(RESULTS["base_shear"], sol.v)
        return
    sheet.step("Equivalent static base shear", as1170_4.base_shear, value=sol.v, coefficient=sol.cd, wt=sol.wt)
    sheet.report(RESULTS["base_shear"], sol.v)
    if sol.weights is not None:
        _level_forces(sheet, sol)


def _height(sheet: CaseSheet, case: SeismicCase, sol: Structure) -> None:
    """The structure height hn: given, or the height of the top level (recorded), or None."""
    st = case.structure
    hn = sol.hn
    if st.height is None and st.levels is not None:
        # a rule: without structure.height, hn is the height of the top level
        sheet.record(
            "Structure height taken as the height of the top level",
            Ref(AS1170_4, "(hn: height of the structure above the base)"),
            "h_n",
            Quantity(hn, "m"),
            note="no structure.height given",
        )
    elif hn is not None and st.levels is not None and st.levels[-1].height > hn * (1 + 1e-9):
        sheet.warn(
            f"The top level ({st.levels[-1].height:g} m) is above the structure height "
            f"hn = {hn:g} m: check the heights."
        )


def _design_coefficient(sheet: CaseSheet, case: SeismicCase, kpz: float, sol: Structure) -> None:
    """The Cl 6.2.1 coefficient and the design coefficient result: in EDC I the Cl 5.3 one
    (0.1), which produces the base shear, the Cl 6.2.1 one otherwise."""
    st, cd = case.structure, sol.cd
    edc1 = sol.edc == "I"
    sheet.step(
        "Equivalent static design coefficient (for information: EDC I uses Cl 5.3)"
        if edc1
        else "Design coefficient (horizontal design action coefficient)",
        as1170_4.base_shear_coefficient,
        value=cd,
        kpz=kpz,
        ch=sol.at.ch,
        sp=st.performance_factor,
        mu=st.ductility,
    )
    if not edc1:
        sheet.report(RESULTS["design_coefficient"], cd, "Design coefficient kpZ·Ch(T1)·Sp/μ")
        return
    c1 = as1170_4.EDC1_FORCE_COEFFICIENT
    # a rule of Cl 5.3: Fi = 0.1 Wi makes V/Wt = 0.1 (a constant, nothing computed)
    sheet.record(
        "EDC I: design coefficient of the simplified method",
        Ref(AS1170_4, "Cl 5.3 (EDC I: Fi = 0.1 Wi)"),
        r"\frac{V}{W_t} = \frac{\sum_i F_i}{\sum_i W_i}",
        dimless(c1),
        substituted=r"\frac{\sum_i 0.1\,W_i}{\sum_i W_i}",
        note="the coefficient that gives the base shear; the equivalent static C_d above is for information only",
    )
    sheet.report(RESULTS["design_coefficient"], c1, "Design coefficient V/Wt (EDC I, Cl 5.3)")


def record_structure(sheet: CaseSheet, case: SeismicCase, kpz: float, sol: Structure, kpz_floor: float | None) -> None:
    """Step 3 on the sheet."""
    _period(sheet, case, sol)
    record_at_period(sheet, case, sol.spec, kpz, sol.at)
    if sol.exempt:
        _edc(sheet, case, sol, kpz_floor)
        sheet.report(RESULTS["design_coefficient"], NOT_REQUIRED)
        sheet.report(RESULTS["base_shear"], NOT_REQUIRED)
        return
    _sp_mu(sheet, case, sol)
    _height(sheet, case, sol)
    _edc(sheet, case, sol, kpz_floor)
    _design_coefficient(sheet, case, kpz, sol)
    if sol.edc == "III":
        sheet.warn(
            "EDC III: check when the standard requires a dynamic analysis (Section 7); this "
            "sheet gives the equivalent static analysis only."
        )
    _base_shear(sheet, case, sol)
