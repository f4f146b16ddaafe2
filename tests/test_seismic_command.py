"""`actions seismic`: the command end to end (CLI, JSON, sheets, figures, bad input).

Expected values are restated from the tables of AS 1170.4–2007 (with Amendment 2), the
paper's Table 1, or hand calculations shown in the comments; none is produced by the code
under test.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap

import pytest

from conftest import EXAMPLES, assert_rejected
from test_contract import CONTRACT_KEYS as CONTRACTS

G = 9.80665


def seismic(
    *,
    site="{location: Melbourne, subsoil_class: Be}",
    top="importance_level: 2",
    structure: str | None = "{height: 18 m, system: concrete_moment_frame, seismic_weight: 10000 kN}",
    extra: str = "",
    name: str = "c",
) -> str:
    """A one-case seismic file; ``top`` and ``extra`` are YAML lines at the case's level."""
    lines = ["command: seismic", "cases:", f"  - name: {name}", f"    site: {site}"]
    lines += [f"    {line}" for line in textwrap.dedent(top).strip().splitlines()]
    if structure is not None:
        lines.append(f"    structure: {structure}")
    lines += [f"    {line}" for line in textwrap.dedent(extra).strip().splitlines() if line]
    return "\n".join(lines) + "\n"


@pytest.fixture
def run(cli, case_file, tmp_path):
    """Run `actions seismic FILE --json` on YAML text; return (exit code, case JSON list, result)."""

    def go(text: str, *args: str):
        path = case_file(text, "case.yaml")
        result = cli("seismic", path, "--json", "--format", "none", *args)
        doc = json.loads(result.stdout) if result.exit_code == 0 else None
        return result.exit_code, (doc["cases"] if doc else None), result

    return go


def results(run, text: str) -> dict:
    code, cases, result = run(text)
    assert code == 0, result.stderr
    return cases[0]["results"]


def q(value: dict, unit: str | None = None) -> float:
    """A JSON quantity's value, converted to ``unit`` when given."""
    if unit is None or unit == value["unit"]:
        return value["value"]
    from actions_cli.units import convert

    return convert(value["value"], value["unit"], unit)


# ---------------------------------------------------------------------------------------
# The paper's Table 1 (tri-linear construct), through the command
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("cls", "fa", "fv", "printed"),
    [
        ("Be", 1.0, 1.0, (0.24, 0.069, 0.104)),  # paper Table 1, class B
        ("De", 1.25, 3.5, (0.30, 0.242, 0.363)),  # paper Table 1, class D
    ],
)
def test_paper_table_1_through_the_command(run, cls, fa, fv, printed):
    text = seismic(
        site=f"{{hazard_factor: 0.08, subsoil_class: {cls}}}",
        structure=None,
        extra=f"spectrum: {{model: trilinear, fa: {fa}, fv: {fv}}}",
    )
    code, cases, result = run(text)
    assert code == 0, result.stderr
    r = cases[0]["results"]
    assert r["c1"]["unit"] == "g0" and r["c2"]["unit"] == "g0*s" and r["c3"]["unit"] == "g0*s^2"
    for key, value in zip(("c1", "c2", "c3"), printed, strict=True):
        assert q(r[key]) == pytest.approx(value, rel=5e-3), key  # printed to 2–3 figures, g = 9.81
    # Vmax = 1.8 × 750 × 0.08 × Fv mm/s; T2 = 1.5 s
    assert q(r["max_velocity"], "mm/s") == pytest.approx(108 * fv, rel=1e-9)
    assert q(r["corner_period_2"], "s") == 1.5
    # no structure: a site spectrum only
    assert "base_shear" not in r and "period" not in r
    warnings = " ".join(cases[0]["warnings"])
    assert "tri-linear construct, not AS 1170.4 Table 6.4" in warnings


def test_paper_d_is_stated_to_match_ee_not_de(cli, case_file, tmp_path):
    text = seismic(
        site="{hazard_factor: 0.08, subsoil_class: De}",
        structure=None,
        extra="spectrum: {model: trilinear, fa: 1.25, fv: 3.5}",
    )
    out = tmp_path / "r"
    result = cli("seismic", case_file(text, "d.yaml"), "-o", out, "--format", "md")
    assert result.exit_code == 0, result.stderr
    md = (out / "d.md").read_text()
    assert "class Ee" in md and "not the stated class De" in md
    assert "no 0–0.1 s ramp" in md and "3·Z·Fa" in md
    assert "paper's tri-linear construct" in md  # the model line says which model was used


# ---------------------------------------------------------------------------------------
# The Melbourne office example, by hand
# ---------------------------------------------------------------------------------------


def test_melbourne_office_by_hand(run):
    r = results(run, (EXAMPLES / "seismic" / "melbourne-office.yaml").read_text())
    # Z = 0.08, P = 1/500, kp = 1, kpZ = 0.08
    assert q(r["hazard_factor"]) == pytest.approx(0.08)
    assert q(r["probability_factor"]) == pytest.approx(1.0)
    assert q(r["kpz"]) == pytest.approx(0.08)
    # Table 6.4, Be, kpZ = 0.08 → Amax = 0.08·2.94 = 0.235 g, Vmax = 0.08·0.88·g/2π = 110 mm/s,
    # Dmax = 0.08·1.32·g/4π² = 26.2 mm
    assert q(r["max_acceleration"], "g0") == pytest.approx(0.235, abs=5e-4)
    assert q(r["max_velocity"], "mm/s") == pytest.approx(110, rel=1e-2)
    assert q(r["max_displacement"], "mm") == pytest.approx(26.2, abs=0.05)
    # T1 = 1.25 × 0.075 × 18^0.75 = 0.81927 s; Ch = 0.88/0.81927 = 1.07413
    assert q(r["period"], "s") == pytest.approx(0.81927, rel=1e-4)
    assert q(r["spectral_shape_factor"]) == pytest.approx(1.07413, rel=1e-4)
    # on the velocity branch RSV = Vmax; RSD = T/2π × RSV = 14.327 mm
    assert q(r["spectral_velocity"], "mm/s") == pytest.approx(q(r["max_velocity"], "mm/s"), rel=1e-9)
    assert q(r["spectral_displacement"], "mm") == pytest.approx(14.327, rel=1e-4)
    # Cd = 0.08 × 1.07413 × 0.77/2 = 0.033083; V = 0.033083 × 28 500 kN = 942.87 kN
    assert q(r["design_coefficient"]) == pytest.approx(0.033083, rel=1e-4)
    assert q(r["base_shear"], "kN") == pytest.approx(942.87, rel=1e-4)
    assert r["earthquake_design_category"] == "II"
    # k = 1.15963; Fi = 62.657, 129.88, 202.50, 278.97, 268.85 kN (bottom first)
    forces = [q(f, "kN") for f in r["level_forces"]]
    assert forces == pytest.approx([62.657, 129.88, 202.50, 278.97, 268.85], rel=1e-4)


# ---------------------------------------------------------------------------------------
# ESA storey forces
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "levels",
    [
        [(3.0, 1000)],
        [(3.0, 1000), (6.0, 1000)],
        [(4.0, 6000), (7.5, 6000), (11.0, 6000), (14.5, 6000), (18.0, 4500)],
        [(3.5 * (i + 1), 2000 + 100 * i) for i in range(30)],
    ],
)
@pytest.mark.parametrize("period", ["0.3 s", "1.2 s", "3 s"])
def test_storey_forces_sum_to_base_shear(run, levels, period):
    lv = ", ".join(f"{{height: {h} m, weight: {w} kN}}" for h, w in levels)
    text = seismic(
        structure=f"{{period: {period}, ductility: 2, performance_factor: 0.77, levels: [{lv}]}}",
        top="importance_level: 2\nearthquake_design_category: II",
    )
    r = results(run, text)
    forces = [q(f, "kN") for f in r["level_forces"]]
    assert len(forces) == len(levels)
    assert sum(forces) == pytest.approx(q(r["base_shear"], "kN"), rel=1e-12)
    # base shear on Σ Wi when only levels are given
    assert q(r["base_shear"], "kN") == pytest.approx(q(r["design_coefficient"]) * sum(w for _, w in levels))
    if period == "0.3 s":  # k = 1: Fi ∝ Wi·hi
        share = [w * h for h, w in levels]
        expected = [q(r["base_shear"], "kN") * s / sum(share) for s in share]
        assert forces == pytest.approx(expected, rel=1e-12)


def test_storey_table_on_the_sheet(cli, case_file, tmp_path):
    # V = 100 kN-scale check of the statics: W = 1000 kN at 3 m and 6 m, T = 0.3 s (k = 1)
    text = seismic(
        structure="{period: 0.3 s, levels: [{height: 3 m, weight: 1000 kN}, {height: 6 m, weight: 1000 kN}]}",
        top="importance_level: 2\nearthquake_design_category: II",
    )
    out = tmp_path / "r"
    assert cli("seismic", case_file(text, "t.yaml"), "-o", out, "--format", "md").exit_code == 0
    md = (out / "t.md").read_text()
    assert "storey shear below (kN)" in md and "overturning moment at hᵢ (kN·m)" in md
    assert "| base | 0 |" in md


def test_edc_i_uses_the_simplified_method(run):
    # Melbourne Be IL2, hn = 6 m ≤ 12 m → EDC I: Fi = 0.1 Wi = 50 kN, 30 kN; V = 80 kN
    text = seismic(
        structure="{period: 0.3 s, height: 6 m, levels: [{height: 3 m, weight: 500 kN}, {height: 6 m, weight: 300 kN}]}"
    )
    r = results(run, text)
    assert r["earthquake_design_category"] == "I"
    assert [q(f, "kN") for f in r["level_forces"]] == pytest.approx([50.0, 30.0])
    assert q(r["base_shear"], "kN") == pytest.approx(80.0)


# ---------------------------------------------------------------------------------------
# EDC boundaries, through the command
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("z", "il", "hn", "edc"),
    [
        # IL2, Be, kpZ = 0.08 ≤ 0.11: ≤ 12 m → I, 12–50 m → II, ≥ 50 m → III
        (0.08, 2, "12 m", "I"),
        (0.08, 2, "12.01 m", "II"),
        (0.08, 2, "49.9 m", "II"),
        (0.08, 2, "50 m", "III"),
        # IL2, Be, 0.11 < kpZ = 0.12 ≤ 0.17: < 50 m → II, ≥ 50 m → III (never I)
        (0.12, 2, "5 m", "II"),
        (0.12, 2, "49.9 m", "II"),
        (0.12, 2, "50 m", "III"),
        # IL2, Be, kpZ = 0.18 > 0.17: < 25 m → II, ≥ 25 m → III
        (0.18, 2, "24.9 m", "II"),
        (0.18, 2, "25 m", "III"),
        # IL3, P = 1/1000 → kp 1.3: kpZ = 0.104 ≤ 0.17 → < 50 m II
        (0.08, 3, "5 m", "II"),
        (0.08, 3, "50 m", "III"),
    ],
)
def test_edc_boundaries(run, z, il, hn, edc):
    text = seismic(
        site=f"{{hazard_factor: {z}, subsoil_class: Be}}",
        top=f"importance_level: {il}",
        structure=f"{{height: {hn}, system: other}}",
    )
    assert results(run, text)["earthquake_design_category"] == edc


def test_edc_il4(run):
    # IL4 with P = 1/2500: kp = 1.8, kpZ = 1.8 × 0.08 = 0.144 raised to 0.15 (Table 3.3); hn < 12 m → II
    base = dict(site="{hazard_factor: 0.08, subsoil_class: Be}", top="importance_level: 4\nannual_probability: 1/2500")
    r = results(run, seismic(structure="{height: 11.9 m, system: other}", **base))
    assert r["earthquake_design_category"] == "II"
    assert q(r["probability_factor"]) == pytest.approx(1.8)
    assert q(r["kpz"]) == pytest.approx(0.15)  # 1.8 × 0.08 = 0.144 raised to (kpZ)min = 0.15
    r = results(run, seismic(structure="{height: 12 m, system: other}", **base))
    assert r["earthquake_design_category"] == "III"


def test_edc_il1_not_required(run):
    code, cases, _ = run(seismic(top="importance_level: 1"))
    assert code == 0
    assert cases[0]["results"]["earthquake_design_category"] == "not required (IL1)"
    assert any("Importance level 1" in w for w in cases[0]["warnings"])


def test_edc_stated_by_user_and_disagreement_warns(run):
    code, cases, _ = run(seismic(top="importance_level: 2\nearthquake_design_category: III"))
    assert code == 0
    assert cases[0]["results"]["earthquake_design_category"] == "III"  # stated value used
    assert any("differs from Table 2.1's EDC II" in w for w in cases[0]["warnings"])


def test_a_period_alone_gives_the_spectrum(run):
    code, cases, _ = run(seismic(structure="{period: 0.5 s}"))
    assert code == 0
    r = cases[0]["results"]
    assert r["earthquake_design_category"] == "not determined"
    assert "base_shear" not in r  # no weight
    # Be, T = 0.5 s: Ch = 0.88/0.5 = 1.76; RSA = 0.1408 g; Cd with defaults μ = Sp = 1: 0.1408
    assert q(r["spectral_shape_factor"]) == pytest.approx(1.76)
    assert q(r["spectral_acceleration"], "g0") == pytest.approx(0.1408)
    assert q(r["design_coefficient"]) == pytest.approx(0.1408)
    # defaults (μ, Sp) = (1, 1) are not a Table 6.5(A) pair: warned, and said to be conservative
    assert any("(μ, Sp) = (1, 1)" in w and "conservative" in w for w in cases[0]["warnings"])


def test_esa_uses_the_plateau_below_0_1_s(run):
    # Be, T = 0.05 s: ESA Ch = 2.94 (plateau); the modal ramp would give 1 + 19.4 × 0.05 = 1.97
    r = results(run, seismic(structure="{period: 0.05 s}"))
    assert q(r["spectral_shape_factor"]) == pytest.approx(2.94)


# ---------------------------------------------------------------------------------------
# Hazard chain
# ---------------------------------------------------------------------------------------


def test_amendment_2_minimum_z_applied_and_stated(run):
    r = results(run, seismic(site="{location: Brisbane, subsoil_class: De}", structure="{period: 1.2 s}"))
    assert q(r["hazard_factor"]) == pytest.approx(0.08)  # Table 3.2: 0.05, raised to 0.08


def test_amendment_2_minimum_can_be_switched_off_with_a_warning(run):
    code, cases, _ = run(
        seismic(
            site="{location: Brisbane, subsoil_class: De, minimum_hazard_factor: false}",
            structure="{period: 1.2 s}",
            top="importance_level: 2\nannual_probability: 1/1000",
        )
    )
    assert code == 0
    r = cases[0]["results"]
    assert q(r["hazard_factor"]) == pytest.approx(0.05)
    # kp = 1.3: 1.3 × 0.05 = 0.065 raised to the Table 3.3 minimum 0.10 for 1/1000
    assert q(r["kpz"]) == pytest.approx(0.10)
    assert any("minimum Z = 0.08 was not applied" in w for w in cases[0]["warnings"])


def test_probability_factor_given_skips_table_3_1(run):
    code, cases, _ = run(seismic(top="probability_factor: 1.1\nannual_probability: 1/700", structure="{period: 0.5 s}"))
    assert code == 0
    case = cases[0]
    assert q(case["results"]["probability_factor"]) == pytest.approx(1.1)
    assert q(case["results"]["kpz"]) == pytest.approx(0.088)
    titles = [s["title"] for s in case["steps"]]
    assert "Probability factor: value given by user" in titles
    refs = [s["reference"] for s in case["steps"] if s["title"].startswith("Probability factor")]
    assert refs == ["AS 1170.4–2007 Cl 3.1 (value given by user; Table 3.1 not used)"]


def test_kp_without_probability_warns_minimum_not_checked(run):
    code, cases, _ = run(seismic(top="probability_factor: 1.0", structure="{period: 0.5 s}"))
    assert code == 0
    assert any("minimum kpZ was not checked" in w for w in cases[0]["warnings"])


def test_spectrum_ordinates_table(cli, case_file, tmp_path):
    text = seismic(structure=None, extra="spectrum: {periods: [0 s, 0.05 s, 0.5 s, 2 s]}")
    out = tmp_path / "r"
    assert cli("seismic", case_file(text, "o.yaml"), "-o", out, "--format", "md").exit_code == 0
    md = (out / "o.md").read_text()
    assert "Spectral ordinates" in md
    # Be, kpZ 0.08, with the ramp: T = 0.05 s: Ch = 1 + 19.4 × 0.05 = 1.97, RSA = 0.1576 g
    assert "| 0.05 | 1.970 | 0.1576 |" in md
    # T = 2 s: Ch = 1.32/4 = 0.33; RSD = Dmax = 26.23 mm
    assert "| 2 | 0.3300 | 0.02640 |" in md and "26.23 |" in md


# ---------------------------------------------------------------------------------------
# Unified view (paper Table 2)
# ---------------------------------------------------------------------------------------

SHED = "{period: 0.4 s, height: 6 m, ductility: 2, performance_factor: 0.77, seismic_weight: 300 kN}"


def test_unified_view_impact_governs(run):
    # 4 t at 10 km/h, hard, on M = 300 kN/g = 30 591.5 kg, T = 0.4 s:
    # V = 4000 × 2.7778/34 591.5 = 0.32121 m/s; F = M × 2π × V/T = 154.35 kN > V = 0.1 × 300 = 30 kN
    r = results(
        run, seismic(structure=SHED, extra="impact: {projectile: {mass: 4000 kg, velocity: 10 km/h, restitution: 0}}")
    )
    assert q(r["base_shear"], "kN") == pytest.approx(30.0)
    assert q(r["impact_reaction_force"], "kN") == pytest.approx(154.35, rel=1e-4)
    assert q(r["impact_displacement"], "mm") == pytest.approx(20.449, rel=1e-4)
    assert r["governing_action"] == "impact"


def test_unified_view_earthquake_governs(run):
    # 1 t at 1 m/s on M = 10 t: V = 0.090909 m/s; F = 10 000 × 2π × 0.090909/0.4 = 14.280 kN < 30 kN
    r = results(
        run,
        seismic(
            structure=SHED,
            extra="impact: {projectile: {mass: 1000 kg, velocity: 1 m/s, restitution: 0}, target_mass: 10 t}",
        ),
    )
    assert q(r["impact_reaction_force"], "kN") == pytest.approx(14.280, rel=1e-4)
    assert r["governing_action"] == "earthquake"


def test_unified_view_soft_projectile_takes_the_larger_impact_force(run):
    code, cases, _ = run(
        seismic(
            structure=SHED,
            extra="impact: {projectile: {mass: 4000 kg, velocity: 10 km/h, restitution: 0, stiffness: 500 kN/m}}",
        )
    )
    assert code == 0
    r = cases[0]["results"]
    # generalised model: Tm = 0.56199 s ≥ T, cap F = M × 2π/Tm × V = 109.86 kN
    cap = [s for s in cases[0]["steps"] if s["title"].startswith("Impact: force cap")]
    assert q(cap[0]["result"], "kN") == pytest.approx(109.86, rel=1e-4)
    assert q(r["impact_reaction_force"], "kN") >= 109.86 * (1 - 1e-4)
    th = [s for s in cases[0]["steps"] if "2DOF time history: peak reaction" in s["title"]]
    if th:  # the impact command's time history: the larger of the two is compared
        assert q(r["impact_reaction_force"], "kN") == pytest.approx(max(109.86, q(th[0]["result"], "kN")), rel=1e-4)
    assert r["governing_action"] == "impact"


def test_unified_view_writes_the_combined_figure(cli, case_file, tmp_path):
    text = seismic(structure=SHED, extra="impact: {projectile: {mass: 1000 kg, velocity: 1 m/s, restitution: 0}}")
    out = tmp_path / "r"
    assert cli("seismic", case_file(text, "u.yaml"), "-o", out).exit_code == 0
    names = sorted(p.name for p in (out / "u_figures").glob("*.svg"))
    assert len(names) == 5 and any(n.endswith("unified-action-diagram.svg") for n in names)


# ---------------------------------------------------------------------------------------
# JSON, reports, determinism, laziness
# ---------------------------------------------------------------------------------------

CONTRACT_KEYS = set(CONTRACTS["seismic"])  # the README's list, declared once in test_contract


def test_json_output_keys(cli):
    path = EXAMPLES / "seismic" / "melbourne-office.yaml"
    result = cli("seismic", path, "--json", "--format", "none")
    assert result.exit_code == 0
    doc = json.loads(result.stdout)
    assert doc["command"] == "seismic" and doc["file"] == str(path)
    r = doc["cases"][0]["results"]
    # exactly the contract's keys for an AS 1170.4 case without an impact (PGA: other codes only)
    assert set(r) == CONTRACT_KEYS - {"peak_ground_acceleration"}
    from actions_cli.units import registry

    assert r["spectral_acceleration"]["unit"] == "g0"
    assert isinstance(r["earthquake_design_category"], str)
    assert isinstance(r["level_forces"], list) and all(set(f) == {"value", "unit"} for f in r["level_forces"])
    for key, value in r.items():
        for v in value if isinstance(value, list) else [value]:
            if isinstance(v, dict):
                assert isinstance(v["value"], float) and math.isfinite(v["value"]), key
                registry().Unit(v["unit"])
    for step in doc["cases"][0]["steps"]:
        assert step["reference"], step["title"]  # every step names its source


def test_result_keys_are_declared():
    from actions_cli.commands import seismic as cmd

    assert CONTRACT_KEYS <= set(cmd.RESULT_KEYS)
    assert set(cmd.RESULT_KEYS) - CONTRACT_KEYS == {"impact_reaction_force", "impact_displacement", "governing_action"}


@pytest.mark.usefixtures("drawn_afresh")
def test_four_figures_and_deterministic_output(cli, tmp_path):
    path = EXAMPLES / "seismic" / "melbourne-office.yaml"
    a, b = tmp_path / "a", tmp_path / "b"
    assert cli("seismic", path, "-o", a, "--quiet").exit_code == 0
    assert cli("seismic", path, "-o", b, "--quiet").exit_code == 0
    svgs = sorted((a / "melbourne-office_figures").glob("*.svg"))
    assert [p.name.rsplit("-", 1)[-1] for p in svgs] == ["diagram.svg", "rsa.svg", "rsd.svg", "rsv.svg"]
    for rel in ["melbourne-office.md", "melbourne-office.html"] + [f"melbourne-office_figures/{p.name}" for p in svgs]:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel
    html = (a / "melbourne-office.html").read_text()
    assert html.count("<svg") >= 4 and "<math" in html


def test_json_does_not_import_matplotlib(tmp_path):
    code = (
        "import sys\n"
        "from actions_cli.cli import main\n"
        f"sys.argv = ['actions', 'seismic', {str(EXAMPLES / 'seismic' / 'melbourne-office.yaml')!r}, "
        "'--json', '--format', 'none']\n"
        "try:\n    main()\nexcept SystemExit:\n    pass\n"
        "assert 'matplotlib' not in sys.modules, 'matplotlib imported'\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr


def test_check_examples_seismic_pass(cli):
    result = cli("check", EXAMPLES / "seismic")
    assert result.exit_code == 0, result.stdout + result.stderr
    assert " 0 not met" in result.stdout


# ---------------------------------------------------------------------------------------
# Bad input: exit 2, one clear message naming the key, no traceback, no report files
# ---------------------------------------------------------------------------------------

BAD = [
    (
        "unknown-class",
        seismic(site="{location: Melbourne, subsoil_class: Fe}"),
        ["cases[0].site.subsoil_class", "unknown site sub-soil class 'Fe'", "Ae, Be, Ce, De, Ee"],
    ),
    (
        "unknown-location",
        seismic(site="{location: Melborne, subsoil_class: Be}"),
        ["cases[0].site.location", "'Melborne' is not listed", "Melbourne"],
    ),
    (
        "probability-not-in-table-3-1",
        seismic(top="annual_probability: 1/700"),
        ["cases[0].annual_probability", "Table 3.1", "1/500"],
    ),
    (
        "il4-without-probability",
        seismic(top="importance_level: 4"),
        ["cases[0].importance_level", "importance level 4", "annual_probability"],
    ),
    (
        "negative-height",
        seismic(structure="{height: -18 m, system: other}"),
        ["cases[0].structure.height", "greater than 0"],
    ),
    (
        "levels-without-weights",
        seismic(structure="{period: 0.5 s, levels: [{height: 3 m}]}"),
        ["cases[0].structure.levels[0].weight", "required"],
    ),
    (
        "weights-disagree",
        seismic(
            structure="{period: 0.5 s, seismic_weight: 2000 kN, "
            "levels: [{height: 3 m, weight: 1000 kN}, {height: 6 m, weight: 1021 kN}]}"
        ),
        ["cases[0].structure", "seismic_weight", "levels", "1.05%", "within 1%"],
    ),
    (
        "levels-not-ascending",
        seismic(structure="{period: 0.5 s, levels: [{height: 6 m, weight: 1 kN}, {height: 3 m, weight: 1 kN}]}"),
        ["cases[0].structure.levels", "must increase"],
    ),
    (
        "location-and-hazard-factor",
        seismic(site="{location: Melbourne, hazard_factor: 0.08, subsoil_class: Be}"),
        ["cases[0].site", "not both"],
    ),
    ("no-hazard", seismic(site="{subsoil_class: Be}"), ["cases[0].site", "location"]),
    ("height-without-system", seismic(structure="{height: 10 m}"), ["cases[0].structure", "'system'"]),
    (
        "unknown-system",
        seismic(structure="{height: 10 m, system: steel_moment_fram}"),
        ["cases[0].structure.system", "steel_moment_frame"],
    ),
    ("no-period-source", seismic(structure="{ductility: 2}"), ["cases[0].structure", "'period'"]),
    ("no-probability-source", seismic(top="earthquake_design_category: II"), ["cases[0]", "importance_level"]),
    (
        "working-life-not-built-in",
        seismic(top="importance_level: 2\ndesign_working_life: 100 years"),
        ["cases[0].design_working_life", "50-year", "annual_probability"],
    ),
    (
        "working-life-without-unit",
        seismic(top="importance_level: 2\ndesign_working_life: 50"),
        ["cases[0].design_working_life", "50 years"],
    ),
    ("trilinear-without-fv", seismic(extra="spectrum: {model: trilinear, fa: 1}"), ["cases[0].spectrum", "fv"]),
    ("fa-with-as1170-4", seismic(extra="spectrum: {fa: 1.25}"), ["cases[0].spectrum", "trilinear"]),
    (
        "trilinear-t1-beyond-t2",
        seismic(extra="spectrum: {model: trilinear, fa: 1, fv: 8}"),
        ["cases[0].spectrum", "exceeds T2"],
    ),
    ("unknown-model", seismic(extra="spectrum: {model: nzs1170.5}"), ["cases[0].spectrum.model", "trilinear"]),
    ("importance-level-5", seismic(top="importance_level: 5"), ["cases[0].importance_level"]),
    (
        "ductility-below-1",
        seismic(structure="{period: 0.5 s, ductility: 0.5}"),
        ["cases[0].structure.ductility", "at least 1"],
    ),
    (
        "impact-without-weight",
        seismic(
            structure="{period: 0.5 s}", extra="impact: {projectile: {mass: 1 t, velocity: 1 m/s, restitution: 0}}"
        ),
        ["cases[0]", "seismic_weight"],
    ),
    (
        "impact-without-structure",
        seismic(structure=None, extra="impact: {projectile: {mass: 1 t, velocity: 1 m/s, restitution: 0}}"),
        ["cases[0]", "'structure'"],
    ),
    (
        "impact-bad-projectile",
        seismic(extra="impact: {projectile: {mass: 1 t, restitution: 0}}"),
        ["cases[0].impact.projectile", "velocity"],
    ),
    ("misspelt-key", seismic(top="importance_levle: 2"), ["importance_levle", "did you mean 'importance_level'"]),
    ("unknown-expect-key", seismic(extra="expect: {base_sheer: 1 kN}"), ["base_sheer", "did you mean 'base_shear'"]),
]


@pytest.mark.parametrize("name, text, fragments", BAD, ids=[b[0] for b in BAD])
def test_bad_seismic_input_exits_2_cleanly(tmp_path, cli, name, text, fragments):
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "reports"
    assert_rejected(cli("seismic", path, "-o", out), path, out, fragments)


def test_bad_input_message_has_the_line(tmp_path, cli):
    path = tmp_path / "bad.yaml"
    path.write_text(
        "command: seismic\ncases:\n  - name: c\n    site:\n      location: Melborne\n"
        "      subsoil_class: Be\n    importance_level: 2\n"
    )
    result = cli("seismic", path, "-o", tmp_path / "r")
    assert f"{path}:5: cases[0].site.location" in result.stderr
