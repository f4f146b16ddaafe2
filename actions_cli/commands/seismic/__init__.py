"""`actions seismic`: earthquake actions to AS 1170.4–2007 in the A–V–D form of the unified model.

Turns a validated :class:`~actions_cli.cases.seismic.SeismicCase` into a
:class:`~actions_cli.sheet.CaseSheet`:

1. site hazard: Z (Table 3.2 (2007) or given, Amendment 2 minimum), P (AS/NZS 1170.0
   Appendix F, Table F2, or given), kp (Table 3.1 or given), kpZ with the Cl 3.3 and
   Table 3.3 minimum;
2. spectrum: Table 6.4 (model ``as1170.4``) or the paper's tri-linear construct (model
   ``trilinear``) as Amax, Vmax, Dmax, the corner periods T_c1, T_c2 (the paper's T1, T2),
   C1, C2, C3, with RSA, RSV and RSD at the structure's period T1 (Eq. 2a–2c) and optional
   ordinates at listed periods;
3. structure: period (given or Cl 6.2.3), Sp/μ against Table 6.5(A), EDC (Table 2.1 in its
   2007 form, or stated), design coefficient, base shear, level forces, storey shears,
   overturning moments (Cl 6.2–6.3; EDC I by the Cl 5.3 simplified method Fi = 0.1 Wi;
   importance level 1 exempt from earthquake design by Section 1, the scope);
4. unified view (paper Sec. 6, Table 2): an impact on the same structure through the
   impact command's generalised model, and which action governs;
5. four figures (paper Figure 1: RSA, RSV log–log, RSD, action diagram) and, with an
   impact, the combined action diagram.

Every sheet states the edition it applies (AS 1170.4–2007 including Amendment 2) and that
AS 1170.4:2024 is not implemented.

All code logic lives in :mod:`actions_cli.provisions` and :mod:`actions_cli.mechanics`;
this package only sequences it and records each step with its clause. This module holds the
command's public names, :func:`solve` (every value, SI, no sheet: a :class:`SeismicResult`),
:func:`record` (the sheet) and :func:`build`; each step is a module of its own with its
``solve_*`` and ``record_*``:

* :mod:`.inputs`: the list of given inputs;
* :mod:`.hazard`: 1, Z, P, kp and kpZ (Cl 3.1–3.3, Tables 3.1–3.3; AS/NZS 1170.0 Table F2);
* :mod:`.spectrum`: 2, Table 6.4 or the tri-linear construct, RSA/RSV/RSD, ordinates;
* :mod:`.structure`: 3, T1, Sp/μ, EDC, Wt, V, level forces (Section 1, Table 2.1, Cl 5.3,
  6.2–6.3);
* :mod:`.unified`: 4, the impact on the same structure (paper Sec. 6, Table 2);
* :mod:`.figures`: 5, the curves the figures draw and their :class:`~actions_cli.sheet.FigureSpec`;
* :mod:`.results`: the results (key, label, unit), declared once;
* :mod:`._common`: the number formats and checks the steps share.
"""

from __future__ import annotations

from dataclasses import dataclass

from actions_cli.cases.seismic import SeismicCase
from actions_cli.commands.seismic import codes, hazard, spectrum
from actions_cli.commands.seismic._common import CORNER_NOTE, EDITION_NOTE
from actions_cli.commands.seismic.figures import add_figures
from actions_cli.commands.seismic.inputs import record_inputs
from actions_cli.commands.seismic.results import RESULTS
from actions_cli.commands.seismic.structure import Structure, il1_exempt, record_structure, solve_structure
from actions_cli.commands.seismic.unified import UnifiedView, record_unified, solve_unified
from actions_cli.provisions import as1170_4
from actions_cli.provisions import seismic as seismic_codes
from actions_cli.results import reporting_units
from actions_cli.sheet import CaseSheet

COMMAND = "seismic"

RESULT_KEYS = reporting_units(RESULTS)  # result key → the unit it is reported in (commands.RESULT_KEYS_DOC)


NOT_COVERED = (
    "Not covered by this sheet: a minimum base shear (no such clause is built in: check the "
    "standard), torsion and accidental eccentricity, inter-storey drift and P-delta effects, "
    "parts and components, vertical earthquake actions, and dynamic (modal or time-history) "
    "analysis. Table 6.5(A) is built in for steel and concrete only; site sub-soil class is as "
    "stated (the Cl 4.2 classification rules are not encoded)."
)


def _model_text(case: SeismicCase, edc: str | None) -> str:
    cls = case.site.subsoil_class
    if case.spectrum.model == "as1170.4":
        text = (
            f"AS 1170.4–2007 Table 6.4 spectrum, site class {cls}, in the acceleration–velocity–"
            "displacement form of the unified model (Sec. 2)"
        )
    else:
        f = case.spectrum
        text = (
            f"The paper's tri-linear construct (Unified model, Sec. 2) with Fa = {f.fa:g}, Fv = {f.fv:g} "
            f"— not AS 1170.4 Table 6.4 (stated class {cls} used for Table 2.1 and the comparison)"
        )
    if il1_exempt(case):
        text += (
            f"; importance level 1: exempt from earthquake design ({as1170_4.SCOPE}), the hazard and "
            "spectrum are given for information"
        )
    elif case.structure is not None:
        if edc == "I":
            text += "; EDC I: simplified method Fi = 0.1 Wi (Cl 5.3) for the design forces"
        else:
            text += "; equivalent static analysis (Cl 6.2–6.3)"
    if case.impact is not None:
        text += "; unified view with an impact on the structure (Sec. 6, Table 2)"
    if case.edition != as1170_4.DEFAULT_EDITION:
        return (
            f"{text}. Edition selected: {as1170_4.EDITION_2024}, with the hazard factor given and the "
            f"other steps as in {as1170_4.EDITION} (no 2024 value could be confirmed)"
        )
    return f"{text}. Edition: {as1170_4.EDITION}; {as1170_4.NOT_IMPLEMENTED_EDITION} is not implemented"


@dataclass(frozen=True)
class SeismicResult:
    """Everything a seismic sheet shows, solved (SI): steps 1–4."""

    hazard: hazard.Hazard
    site: spectrum.SiteSpectrum
    structure: Structure | None  # None: no structure given (the site spectrum only)
    unified: UnifiedView | None  # the impact on the same structure (a case with `impact:`)


def solve(case: SeismicCase) -> SeismicResult | codes.CodeResult:
    """The seismic case's values (pure: no sheet); a case under another code than AS 1170.4
    is solved through the seismic-code interface (:mod:`.codes`)."""
    if case.code != seismic_codes.DEFAULT:
        return codes.solve(case)
    h = hazard.solve_hazard(case)
    site = spectrum.solve_spectrum(case, h.kpz)
    structure = solve_structure(case, site.spec, h.kpz) if case.structure is not None else None
    unified = None
    if structure is not None and case.impact is not None:
        unified = solve_unified(case, structure.t, structure.v)
    return SeismicResult(h, site, structure, unified)


def record(sheet: CaseSheet, case: SeismicCase, result: SeismicResult | codes.CodeResult) -> CaseSheet:
    """Lay the solved seismic case out on ``sheet``."""
    if isinstance(result, codes.CodeResult):
        return codes.record(sheet, case, result)
    record_inputs(sheet, case)
    if case.edition == as1170_4.DEFAULT_EDITION:
        sheet.notes.append(EDITION_NOTE)
    else:
        sheet.notes.append(as1170_4.EDITION_2024_NOTE)
        sheet.warn(
            f"Edition {as1170_4.EDITION_2024} selected: no value specific to it is built in (none could be "
            "confirmed); Z is as given and every other step applies AS 1170.4–2007 including Amendment 2: "
            "check each against the 2024 edition."
        )
    sheet.notes.append(
        f"Site sub-soil class {case.site.subsoil_class} as stated by the user (Cl 4.2 classification not encoded)."
    )
    if il1_exempt(case):
        sheet.warn(
            f"Importance level 1: {as1170_4.SCOPE} exempts importance level 1 structures from earthquake "
            "design: no design coefficient, base shear or level forces are given, and the hazard and "
            "the spectrum are shown for information only. State "
            "earthquake_design_category to design the structure for earthquake actions all the same."
        )
    kpz, structure = result.hazard.kpz, result.structure
    hazard.record_hazard(sheet, case, result.hazard)
    spectrum.record_spectrum(sheet, case, kpz, result.site)
    sheet.notes.append(CORNER_NOTE)
    if structure is not None:
        record_structure(sheet, case, kpz, structure, result.hazard.kpz_floor)
        if result.unified is not None:
            record_unified(sheet, case, result.unified)
    else:
        sheet.notes.append(
            "No structure given: the sheet gives the site spectrum only (no period, design coefficient or base shear)."
        )
    sheet.notes.append(NOT_COVERED)
    sheet.model = _model_text(case, structure.edc if structure is not None else None)
    add_figures(sheet, case, result.site.spec, kpz, structure.t if structure is not None else None, result.unified)
    sheet.solution = result
    return sheet


def build(case: SeismicCase) -> CaseSheet:
    """The calculation sheet of one seismic case."""
    return record(CaseSheet(name=case.name, command=COMMAND), case, solve(case))
