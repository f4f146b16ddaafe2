"""What the seismic and pier-collision sheets say.

The references are those of the published documents (AS 1170.4–2007 with Amendment 2,
AS/NZS 1170.0 Appendix F, EN 1991-1-7:2006+A1:2014 Annex C), checked against secondary public
sources; each test names the wording it guards. Numbers are hand calculations shown in the
comments.
"""

from __future__ import annotations

import json
import re
import textwrap
from pathlib import Path

import pytest
from conftest import EXAMPLE_FILES, EXAMPLES, ROOT, assert_rejected, computed, one_case, rendered

from actions_cli import runner as rn
from actions_cli.commands.pier_collision import code_loads as pier_code_loads
from actions_cli.provisions import as1170_4 as a4
from actions_cli.provisions import en1991_1_7 as en
from actions_cli.sheet import Quantity

EDITION = "AS 1170.4–2007 including Amendment 2 (2018)"
NOT_2024 = "AS 1170.4:2024 is not implemented"


def _sheets(tmp_path: Path, text: str, command: str = "seismic"):
    path = tmp_path / "case.yaml"
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return rn.compute(rn.load_file(path, command))


def _case(body: str, name: str = "c") -> str:
    """A one-case seismic file; ``body`` holds the case's fields (YAML at case level)."""
    return one_case("seismic", body, name)


MELBOURNE = "site: {location: Melbourne, subsoil_class: Be}"

#: A 30 t lorry at 25 m/s on a stiff 20 t pier (the generalised model does not apply).
PIER = """\
command: pier-collision
cases:
  - name: lorry
    vehicle: {mass: 30 t, speed: 25 m/s, stiffness: 300 kN/m}
    pier: {mass: 20 t, stiffness: 100 MN/m}
    code_loads: [en1991-1-7-table-4.1:motorway]
"""


def _step(sheet, title_start: str):
    found = [s for s in sheet.steps if s.title.startswith(title_start)]
    assert len(found) == 1, [s.title for s in sheet.steps]
    return found[0]


def _num(sheet, key: str) -> float:
    value = sheet.results[key].value
    assert isinstance(value, Quantity), (key, value)
    return value.value


# --------------------------------------------------------------------------- references


def test_minimum_kpz_and_minimum_z_cite_amendment_2(tmp_path):
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 2\nstructure: {{period: 0.5 s}}"))
    assert _step(s, "Minimum kpZ").reference == "AS 1170.4–2007 Amdt 2 (2018), Cl 3.3 and Table 3.3"
    z_min = _step(s, "Amendment 2 minimum hazard design factor")
    assert z_min.reference == "AS 1170.4–2007 Amdt 2 (2018)"  # Amendment 2 did not amend Cl 3.2
    for step in s.steps:
        assert "Cl 3.1, Table 3.3" not in step.reference
        if "Amendment 2" in step.title or "Amdt 2" in step.reference:
            assert "Cl 3.2" not in step.reference, step


def test_table_3_2_is_labelled_2007_and_the_sheet_says_to_check_it(tmp_path):
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 2"))
    assert _step(s, "Hazard design factor of the site").reference == "AS 1170.4–2007 Cl 3.2, Table 3.2 (2007)"
    assert any(r.source == "AS 1170.4 Table 3.2 (2007)" for r in s.inputs if r.symbol == "Z")
    (note,) = [n for n in s.notes if "Table 3.2 (2007)" in n]
    assert "check the value against the current table" in note and "site.hazard_factor" in note


def test_a_stated_hazard_factor_has_no_table_3_2_note(tmp_path):
    (s,) = _sheets(tmp_path, _case("site: {hazard_factor: 0.09, subsoil_class: Be}\nimportance_level: 2"))
    assert not [n for n in s.notes if "Table 3.2 (2007)" in n]


def test_annual_probability_cites_appendix_f_table_f2(tmp_path):
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 3"))
    step = _step(s, "Annual probability of exceedance for importance level 3")
    assert step.reference == "AS/NZS 1170.0 Appendix F, Table F2 (Australia)"
    (row,) = [r for r in s.inputs if r.symbol == "P"]
    assert row.source == "AS/NZS 1170.0 Appendix F, Table F2"
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nannual_probability: 1/1000"))
    assert _step(s, "Annual probability of exceedance: value given by user").reference.startswith(
        "AS/NZS 1170.0 Appendix F, Table F2"
    )
    for step in s.steps:
        assert "1170.0 Table 3.3" not in step.reference


def test_en_1991_1_7_references():
    assert en.annex_c_force.ref == "EN 1991-1-7:2006+A1:2014 Annex C, Eq. (C.1)"
    assert en.annex_c_duration.ref == "EN 1991-1-7:2006+A1:2014 Annex C"  # no verified equation number


def test_pier_sheet_cites_annex_c_as_verified(tmp_path):
    (s,) = _sheets(tmp_path, PIER, "pier-collision")
    assert _step(s, "EN 1991-1-7 Annex C hard-impact force").reference == "EN 1991-1-7:2006+A1:2014 Annex C, Eq. (C.1)"
    assert _step(s, "EN 1991-1-7 Annex C force duration").reference == "EN 1991-1-7:2006+A1:2014 Annex C"
    assert all("C.2" not in step.reference for step in s.steps)
    (models,) = [t for t in s.tables if t.title == "Demand models side by side"]
    assert ["EN 1991-1-7 Annex C", "EN 1991-1-7 Annex C, Eq. (C.1)"] == models.rows[2][:2]


# --------------------------------------------------------------------------- edition


@pytest.mark.parametrize("path", sorted((EXAMPLES / "seismic").glob("*.yaml")), ids=lambda p: p.stem)
def test_every_seismic_example_sheet_states_its_edition(path):
    for s in rn.compute(rn.load_file(path, "seismic")):
        (note,) = [n for n in s.notes if n.startswith(("Edition:", "Edition selected:"))]
        if note.startswith("Edition selected:"):  # edition: 2024, applied as the 2007 edition with Amdt 2
            assert (
                "AS 1170.4:2024" in s.model
                and "AS 1170.4:2024" in note
                and EDITION in s.model
                and "Amendment 2" in note
            )
            continue
        if s.scope:  # a case under another seismic code: that code and its edition
            title = s.solution.code.title
            assert title in s.model and title in note, (s.model, note)
            continue
        assert EDITION in s.model and NOT_2024 in s.model, s.model
        assert EDITION in note and NOT_2024 in note


def test_il1_and_trilinear_sheets_state_their_edition(tmp_path):
    text = _case(f"{MELBOURNE}\nimportance_level: 1", "il1") + textwrap.indent(
        "- name: tri\n  site: {hazard_factor: 0.08, subsoil_class: Be}\n  importance_level: 2\n"
        "  spectrum: {model: trilinear, fa: 1, fv: 1}\n",
        "  ",
    )
    sheets = _sheets(tmp_path, text)
    assert len(sheets) == 2
    for s in sheets:
        assert EDITION in s.model and NOT_2024 in s.model
        assert any(n.startswith("Edition:") and NOT_2024 in n for n in s.notes)


# --------------------------------------------------------------------------- Table 2.1


def test_edc_lookup_states_the_2007_form_and_the_unreachable_band(tmp_path):
    # IL2, P = 1/500: kpZ ≥ max(1.0 × 0.08, 0.08) = 0.08, so the 2007 band kpZ ≤ 0.05 (De, Ee) is lost
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 2\nstructure: {{period: 0.5 s, height: 10 m}}"))
    assert _step(s, "Earthquake design category").reference == "AS 1170.4–2007 Table 2.1 (2007 form)"
    (note,) = [n for n in s.notes if "Table 2.1 (2007 form)" in n]
    assert "Amendment 2 amended Table 2.1" in note
    assert "kpZ ≥ 0.08" in note and "one band of the 2007 table can no longer be reached" in note
    assert "IL2, site classes De, Ee: kpZ ≤ 0.05" in note
    assert "earthquake_design_category" in note  # the override


def test_edc_lookup_for_il3_names_its_own_unreachable_band(tmp_path):
    # IL3, P = 1/1000: kp = 1.3, kpZ ≥ max(1.3 × 0.08, 0.10) = 0.104 > 0.08 (IL3 De/Ee limit)
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 3\nstructure: {{period: 0.5 s, height: 10 m}}"))
    (note,) = [n for n in s.notes if "Table 2.1 (2007 form)" in n]
    assert "kpZ ≥ 0.104" in note and "IL3, site classes De, Ee: kpZ ≤ 0.08" in note


def test_a_stated_edc_without_a_lookup_has_no_table_2_1_note(tmp_path):
    (s,) = _sheets(
        tmp_path,
        _case(f"{MELBOURNE}\nimportance_level: 2\nearthquake_design_category: II\nstructure: {{period: 0.5 s}}"),
    )
    assert s.results["earthquake_design_category"].value == "II"
    assert not [n for n in s.notes if "Table 2.1 (2007 form)" in n]


def test_the_category_override_is_validated(cli, case_file, tmp_path):
    # the override the Table 2.1 note points to: only I, II or III, reported with file:line
    path = case_file(_case(f"{MELBOURNE}\nimportance_level: 2\nearthquake_design_category: IV"))
    out = tmp_path / "out"
    result = cli("seismic", path, "-o", out)
    assert_rejected(result, path, out, [":6: cases[0].earthquake_design_category:", "'I', 'II' or 'III'", "'IV'"])


@pytest.mark.parametrize(
    ("il", "floor", "rows"),
    [
        (2, 0.08, ["IL2, site classes De, Ee: kpZ ≤ 0.05"]),
        (2, 0.05, []),  # a limit equal to the floor is still reached
        (2, None, []),
        (
            2,
            0.10,  # below 0.10: the IL2 first-row limits 0.05 (De, Ee) and 0.08 (Ce), and De/Ee's 0.05–0.08 band
            [
                "IL2, site class Ce: kpZ ≤ 0.08",
                "IL2, site classes De, Ee: kpZ ≤ 0.05",
                "IL2, site classes De, Ee: 0.05 < kpZ ≤ 0.08",
            ],
        ),
        (3, 0.10, ["IL3, site classes De, Ee: kpZ ≤ 0.08"]),
        (3, 0.08, []),
        (4, 0.15, []),  # IL4 has no kpZ bands
        (1, 0.08, []),
    ],
)
def test_unreachable_edc_rows(il, floor, rows):
    assert a4.unreachable_edc_rows(il, floor) == rows


@pytest.mark.parametrize(
    ("kp", "p", "z_min", "expected"),
    [
        (1.0, 1 / 500, True, 0.08),  # 1.0 × 0.08 and Table 3.3's 0.08
        (1.3, 1 / 1000, True, 0.104),  # 1.3 × 0.08 = 0.104 > Table 3.3's 0.10
        (1.3, 1 / 1000, False, 0.10),  # Table 3.3 only
        (0.75, 1 / 250, True, 0.06),  # 0.75 × 0.08; Table 3.3 lists no 1/250
        (1.8, 1 / 2500, True, 0.15),  # 1.8 × 0.08 = 0.144 < Table 3.3's 0.15
        (1.0, None, False, None),
    ],
)
def test_minimum_kpz_allowed(kp, p, z_min, expected):
    got = a4.minimum_kpz_allowed(kp, p, z_min)
    assert got == (None if expected is None else pytest.approx(expected, rel=1e-12))


# --------------------------------------------------------------------------- importance level 1

IL1_SHED = f"""\
{MELBOURNE}
importance_level: 1
structure:
  period: 0.4 s
  height: 6 m
  seismic_weight: 300 kN
  levels: [{{height: 3 m, weight: 150 kN}}, {{height: 6 m, weight: 150 kN}}]
"""


def test_il1_is_exempt_and_no_base_shear_is_presented(tmp_path):
    (s,) = _sheets(tmp_path, _case(IL1_SHED))
    r = s.results
    for key in ("earthquake_design_category", "design_coefficient", "base_shear"):
        assert r[key].value == "not required (IL1)", key
    assert "level_forces" not in r
    # the hazard and spectrum stay informative: IL1 → P = 1/250, kp = 0.75, kpZ = 0.06 (no
    # Table 3.3 floor for 1/250); Be at T = 0.4 s: Ch = 0.88/0.4 = 2.2, RSA = 0.132 g
    assert _num(s, "kpz") == pytest.approx(0.06)
    assert _num(s, "spectral_acceleration") == pytest.approx(0.132)
    step = _step(s, "Earthquake design: importance level 1")
    assert step.reference == "AS 1170.4–2007, Section 1 (scope)" and step.result == "not required (IL1)"
    titles = " ".join(st.title for st in s.steps)
    assert "base shear" not in titles and "Design coefficient" not in titles and "EDC I" not in titles
    (warning,) = [w for w in s.warnings if w.startswith("Importance level 1")]
    assert "Section 1 (scope)" in warning and "exempts importance level 1 structures from earthquake design" in warning
    assert "exempt from earthquake design" in s.model


def test_il1_json_keeps_its_keys_as_text(cli, case_file):
    result = cli("seismic", case_file(_case(IL1_SHED)), "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    r = json.loads(result.stdout)["cases"][0]["results"]
    assert r["base_shear"] == r["design_coefficient"] == "not required (IL1)"
    assert r["kpz"] == {"value": pytest.approx(0.06), "unit": ""}


def test_il1_with_a_stated_category_is_designed_by_choice(tmp_path):
    # kpZ = 0.06, Ch = 2.2, μ = Sp = 1: Cd = 0.132; V = 0.132 × 300 kN = 39.6 kN
    (s,) = _sheets(tmp_path, _case(IL1_SHED + "earthquake_design_category: II"))
    assert s.results["earthquake_design_category"].value == "II"
    assert _num(s, "base_shear") == pytest.approx(39.6)
    assert any("stated EDC II is used" in w and "Section 1 (scope)" in w for w in s.warnings)


def test_il1_with_an_impact_compares_nothing_with_a_base_shear(tmp_path):
    body = IL1_SHED + "impact:\n  projectile: {mass: 4000 kg, velocity: 10 km/h, restitution: 0}"
    (s,) = _sheets(tmp_path, _case(body))
    assert s.results["governing_action"].value == "impact (no earthquake design: importance level 1)"
    (fig,) = [f for f in s.figures if f.name == "unified-action-diagram"]
    svg = fig.render()
    assert "no design base shear: importance level 1" in svg and "design base shear V =" not in svg


def test_il1_spectrum_only_case_says_it_is_exempt(tmp_path):
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 1"))
    assert any(w.startswith("Importance level 1") for w in s.warnings)
    assert "base_shear" not in s.results


# --------------------------------------------------------------------------- symbols


def _latex(sheet) -> list[str]:
    return [st.latex for st in sheet.steps]


def test_corner_periods_are_t_c1_and_t_c2_on_a_table_6_4_sheet(tmp_path):
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 2\nstructure: {{period: 0.5 s}}"))
    assert _step(s, "First corner period").latex.startswith(r"T_{c1} = ")
    assert _step(s, "Second corner period").latex == r"T_{c2}"
    assert _step(s, "Coefficient C2 of Eq. (1b)").latex == r"C_2 = C_1\,T_{c1}"
    assert s.results["corner_period_1"].label == "First corner period T_c1"
    assert s.results["corner_period_2"].label == "Second corner period T_c2"
    # T_1 is left only for the fundamental period: C_h(T_1), C_d = ... C_h(T_1) ...
    for latex in _latex(s):
        assert "T_2" not in latex
        for m in re.finditer(r"T_1", latex):
            assert latex[m.start() - 4 : m.start()] in ("C_h(", "T = ") or latex.startswith("T_1"), latex
    # the Table 6.4 rule text of the Ch step names the corner period T_c1
    assert "T_c1 < T ≤ 1.5 s" in _step(s, "Spectral shape factor at the structure's period").note
    assert any(
        n.startswith("Symbols:") and "The unified model paper calls the corner periods T1 and T2" in n for n in s.notes
    )


def test_corner_periods_on_a_trilinear_sheet(tmp_path):
    (s,) = _sheets(
        tmp_path,
        _case(
            "site: {hazard_factor: 0.08, subsoil_class: Be}\nimportance_level: 2\n"
            "spectrum: {model: trilinear, fa: 1, fv: 1}"
        ),
    )
    assert _step(s, "First corner period").latex.startswith(r"T_{c1} = ")
    assert _step(s, "Second corner period").latex == r"T_{c2}"
    assert (
        _step(s, "Maximum spectral displacement (paper's construct)").latex == r"D_{max} = V_{max}\,\frac{T_{c2}}{2\pi}"
    )
    assert _step(s, "Coefficient C3 of Eq. (1c)").latex == r"C_3 = C_2\,T_{c2}"
    assert not [x for x in _latex(s) if "T_1" in x or "T_2" in x]
    (table,) = [t for t in s.tables if t.title.startswith("Paper's tri-linear construct")]
    assert ["T_c1 (s)", "T_c2 (s)"] == [row[0] for row in table.rows if row[0].startswith("T")]


def test_figures_label_the_corner_periods_t_c1_and_t_c2(tmp_path):
    (s,) = _sheets(tmp_path, _case(f"{MELBOURNE}\nimportance_level: 2\nstructure: {{period: 0.5 s}}"))
    figures = {f.name: f for f in s.figures}
    # Be: T_c1 = 0.88/2.94 = 0.2993 s, T_c2 = 1.5 s; mathtext labels keep their source in an SVG comment
    for name in ("rsa", "rsv", "rsd"):
        svg = figures[name].render()
        assert "<!-- $T_{c1}$ = 0.2993 s -->" in svg and "<!-- $T_{c2}$ = 1.5 s -->" in svg, name
        assert "T₁" not in svg and "T₂" not in svg
    svg = figures["action-diagram"].render()
    assert "radial line $T_{c1}$ = 0.2993 s" in svg and "radial line $T_{c2}$ = 1.5 s" in svg
    assert "T₁" not in svg and "T₂" not in svg


# --------------------------------------------------------------------------- EDC I coefficient

EDC1_SHED = f"""\
{MELBOURNE}
importance_level: 2
structure: {{period: 0.4 s, height: 6 m, ductility: 2, performance_factor: 0.77, seismic_weight: 300 kN}}
"""


def test_edc_i_reports_the_coefficient_that_produced_the_base_shear(tmp_path):
    # IL2, Be, kpZ = 0.08 ≤ 0.11, hn = 6 m ≤ 12 m → EDC I: V = 0.1 × 300 kN = 30 kN, V/Wt = 0.1;
    # the ESA coefficient 0.08 × 2.2 × 0.77/2 = 0.06776 is for information only
    (s,) = _sheets(tmp_path, _case(EDC1_SHED))
    assert s.results["earthquake_design_category"].value == "I"
    assert _num(s, "design_coefficient") == pytest.approx(0.1)
    assert _num(s, "base_shear") == pytest.approx(30.0)
    assert "EDC I" in s.results["design_coefficient"].label
    step = _step(s, "EDC I: design coefficient of the simplified method")
    assert step.reference.startswith("AS 1170.4–2007 Cl 5.3") and step.result == Quantity(0.1, "")
    esa = _step(s, "Equivalent static design coefficient (for information")
    assert esa.result.value == pytest.approx(0.06776)
    assert not [st for st in s.steps if st.title.startswith("Equivalent static base shear")]
    # V is written V (not F_i) where the whole weight is used: 0.1 × 300 kN = 30 kN
    total = _step(s, "EDC I: total horizontal force")
    assert total.latex.startswith("V = ") and total.result.value == pytest.approx(30.0)
    assert a4.edc1_base_shear(300e3) == pytest.approx(30e3)


def test_edc_i_terminal_row_shows_0_1_not_the_esa_coefficient(cli, case_file):
    result = cli("seismic", case_file(_case(EDC1_SHED)), "--format", "none")
    assert result.exit_code == 0, result.output
    assert "0.1000" in result.stdout and "30.00" in result.stdout
    assert "0.06776" not in result.stdout


def test_esa_design_coefficient_is_unchanged(tmp_path):
    # hn = 13 m > 12 m → EDC II: the design coefficient is the ESA one, 0.06776
    (s,) = _sheets(tmp_path, _case(EDC1_SHED.replace("height: 6 m", "height: 13 m")))
    assert s.results["earthquake_design_category"].value == "II"
    assert _num(s, "design_coefficient") == pytest.approx(0.06776)
    assert _num(s, "base_shear") == pytest.approx(0.06776 * 300)


# --------------------------------------------------------------------------- pier wording


def test_pier_sheet_calls_it_a_demand_code_load_ratio(tmp_path, cli):
    (s,) = _sheets(tmp_path, PIER, "pier-collision")
    key = "utilisation:en1991-1-7-table-4.1:motorway"  # JSON key kept
    assert s.results[key].label == "Demand / code-load ratio F_d / F_code for en1991-1-7-table-4.1:motorway"
    # design force: the 2DOF reaction ≈ 2389 kN (independent solve_ivp 2388.68 kN for elastic contact;
    # the vehicle's ν = 0 unloads rigidly and gives 0.3 % less) over 1000 kN
    assert _num(s, key) == pytest.approx(2.389, rel=0.005)
    step = _step(s, "Demand / code-load ratio for EN 1991-1-7 Table 4.1, Motorways and main roads (Fdx)")  # the title
    assert step.latex == r"\frac{F_d}{F_{code}}"
    (note,) = [n for n in s.notes if n.startswith("Demand / code-load ratio")]
    assert "Above 1, the code load does not cover the first-principles demand" in note
    (warning,) = [w for w in s.warnings if "exceeds the code load" in w]
    ratio = _num(s, key)
    assert f"demand / code-load ratio {ratio:.3g}" in warning and "utilisation" not in warning.lower()
    (table,) = [t for t in s.tables if t.title.startswith("Code loads compared")]
    assert "Demand / code-load ratio" in table.header
    out = tmp_path / "r"
    assert cli("pier-collision", tmp_path / "case.yaml", "-o", out, "--format", "md").exit_code == 0
    md = (out / "case.md").read_text(encoding="utf-8")
    # the word appears only in the JSON key and in the note that says what the ratio is not
    assert "tilisation" not in md.replace(f"`{key}`", "").replace("not a member utilisation", "")


def test_pier_no_impact_ratio_label(tmp_path):
    text = PIER.replace("    code_loads:", "    approach: {distance: 200 m, deceleration: 3 m/s^2}\n    code_loads:")
    (s,) = _sheets(tmp_path, text, "pier-collision")
    key = "utilisation:en1991-1-7-table-4.1:motorway"
    assert s.results[key].label == pier_code_loads.ratio_label("en1991-1-7-table-4.1:motorway")
    assert _num(s, key) == 0.0


# --------------------------------------------------------------------------- citation hygiene

#: The files of this change: nothing in them may cite the project's own notes.
OWN = [
    *sorted((ROOT / "actions_cli" / "commands" / "seismic").glob("*.py")),
    *sorted((ROOT / "actions_cli" / "commands" / "pier_collision").glob("*.py")),
    *sorted((ROOT / "actions_cli" / "provisions").glob("*.py")),
    ROOT / "actions_cli" / "report" / "figures" / "seismic.py",
    *sorted((ROOT / "actions_cli" / "report" / "figures").glob("*.py")),
    *sorted((EXAMPLES / "seismic").glob("*.yaml")),
    *sorted((EXAMPLES / "pier-collision").glob("*.yaml")),
]
#: "provisions" as the name of the Python package is fine; as a document it is not.
_PACKAGE = re.compile(r"actions_cli[./]provisions|from actions_cli import provisions|\bprovisions import")


@pytest.mark.parametrize("path", OWN, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_citation_of_unpublished_notes(path):
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        text = _PACKAGE.sub("", line).lower()
        # the folder names are spelt in two parts so that this check does not cite them itself
        forbidden = ("provisions", "/work/" + "shared", "shared/" + "reference")
        assert not any(word in text for word in forbidden), f"{path.name}:{n}: {line}"


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: f"{p.parent.name}-{p.stem}")
def test_no_example_sheet_cites_unpublished_notes(path):
    """Every example's Markdown and HTML sheets name neither the team's notes on the standards
    nor their folder (a user has neither)."""
    files = rendered(path)
    for name in (f"{path.stem}.md", f"{path.stem}.html"):
        text = files[name].lower()
        assert "provisions" not in text and "shared" not in text, name


LATEX_IN_TEXT = re.compile(r"\\[A-Za-z]+|\\[,;]|[_^]\{")
"""A LaTeX command, a thin space or a sub/superscript group: math belongs in a step's formula,
which is typeset; a step's title, reference and note are set as text, where it would be printed
raw ("T\\_C &lt; T \\le T\\_D")."""


@pytest.mark.parametrize(
    "path", sorted(p for p in EXAMPLES.rglob("*.yaml") if p.name != "package.yaml"), ids=lambda p: p.stem
)
def test_no_step_text_of_an_example_is_latex(path):
    for sheet in computed(path)[1]:
        for step in sheet.steps:
            for what, text in (("title", step.title), ("reference", step.reference), ("note", step.note)):
                assert not LATEX_IN_TEXT.search(text), f"{sheet.name}: step {step.number} {what}: {text!r}"
