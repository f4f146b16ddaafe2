"""The impact sheet: steps, results and warnings through the command (paper Sections 4–5)."""

from __future__ import annotations

import math

import pytest
from conftest import EXAMPLES, SECTION4, json_of


BOLLARD = (
    "command: impact\ncases:\n  - name: bollard\n"
    "    projectile: {mass: 1.2 t, velocity: 12 km/h, restitution: 0}\n"
    "    target: {mass: 80 kg, stiffness: 2400 kN/m, damping: 0 %}\n"
)


def test_hard_projectile_runs_the_rigid_contact_limit(case_file):
    case = json_of("impact", case_file(SECTION4))
    r = case["results"]
    # m ≪ M and ν = 1: one impact, then the target vibrates alone: the Section 4 numbers,
    # reduced only by the 0.5 % damping over a quarter period (exp(−ζπ/2) ≈ 0.992).
    assert r["th_reaction_force"]["value"] == pytest.approx(4.080 * 0.9922, rel=2e-3)
    assert r["reaction_force"]["value"] == pytest.approx(4.080, rel=1e-3)  # Section 4 governs
    assert r["governing_model"] == "Section 4 hard model"
    assert "th_contact_force" not in r and "projectile_period" not in r and "peak_force_cap" not in r
    assert r["th_reaction_force_min"]["value"] < 0  # the rebound


def test_heavy_hard_projectile_is_designed_for_the_rigid_contact_limit(case_file):
    case = json_of("impact", case_file(BOLLARD))
    r = case["results"]
    # ν = 0: the car stays on the bollard, V = mV0/(m+M) = 3.125 m/s and m + M vibrate on K:
    # F = V·√(K(m+M)) = 3.125 × √(2.4e6 × 1280) = 173.2 kN; Δ = V/√(K/(m+M)) = 72.17 mm.
    assert r["reaction_force"]["value"] == pytest.approx(173.205, rel=1e-6)
    assert r["displacement"]["value"] == pytest.approx(72.1688, rel=1e-6)
    assert r["simplified_force"]["value"] == pytest.approx(43.30, rel=1e-3)  # Section 4: M alone
    assert r["governing_model"] == "rigid-contact limit (2DOF)"
    # the bollard rebounds alone after the car leaves it at x = 0: −V·√(KM) = −43.30 kN
    assert r["th_reaction_force_min"]["value"] == pytest.approx(-43.301, rel=1e-4)
    assert any("Section 4 hard model (43.30 kN) is below" in w for w in case["warnings"])


def test_section5_time_history_on_the_sheet():
    case = json_of("impact", EXAMPLES / "impact" / "section5-two-dof.yaml")
    r = case["results"]
    # The paper's Section 5 example (Figures 10-11): peak reaction about 3.9 kN at about
    # 0.10 s; contact about 4.8 kN
    assert r["th_reaction_force"]["value"] == pytest.approx(3.9, rel=0.02)
    assert r["th_time_of_peak_reaction"]["value"] == pytest.approx(0.10, abs=0.005)
    assert r["th_contact_force"]["value"] == pytest.approx(4.8, rel=0.02)
    # the reaction does not exceed the generalised cap (9.1 kN) when m ≪ M: the paper's model governs
    assert r["th_reaction_force"]["value"] < r["peak_force_cap"]["value"]
    assert r["governing_model"] == "Section 5 generalised model"
    assert r["reaction_force"] == r["simplified_force"]
    titles = [s["title"] for s in case["steps"]]
    assert "Time history (2DOF): peak support reaction K·x + c·ẋ (spring and dashpot)" in titles
    assert "Design reaction force" in titles


def test_light_target_heavy_soft_projectile_design_is_the_time_history(case_file):
    # 30 kg (k = 100 kN/m, ν = 1) at 8 m/s on a 10 kg target, T = 0.03 s, ζ = 2 %: the
    # generalised model gives 6.93 kN, the 2DOF 14.3 kN: the design value is the 2DOF's.
    text = (
        "command: impact\ncases:\n  - name: light target\n"
        "    projectile: {mass: 30 kg, velocity: 8 m/s, restitution: 1, stiffness: 100 kN/m}\n"
        "    target: {mass: 10 kg, period: 0.03 s, damping: 2 %}\n"
    )
    case = json_of("impact", case_file(text))
    r = case["results"]
    assert r["simplified_force"]["value"] == pytest.approx(6.928, rel=1e-3)
    assert r["reaction_force"]["value"] == pytest.approx(14.27, rel=2e-3)
    assert r["reaction_force"] == r["th_reaction_force"]
    assert r["governing_model"] == "time history (2DOF)"
    assert any("generalised model (6.928 kN) is below" in w for w in case["warnings"])


def test_lorry_on_a_light_pier_design_is_the_time_history(case_file):
    # a heavy soft projectile on a stiff, light target: the cap falls below the 2DOF result
    text = (
        "command: impact\ncases:\n  - name: heavy\n"
        "    projectile: {mass: 30 t, velocity: 25 m/s, restitution: 0, stiffness: 300 kN/m}\n"
        "    target: {mass: 20 t, stiffness: 100 MN/m, damping: 5 %}\n"
    )
    r = json_of("impact", case_file(text))["results"]
    # generalised (Eq. 4a with ν = 0): M·2π/Tm·V = 20e3 × 2π/(2π√(30e3/3e5)) × 15 = 948.7 kN
    assert r["simplified_force"]["value"] == pytest.approx(948.7, rel=1e-3)
    # the elastic 2DOF gives 2.389 MN (solve_ivp, tests/validation/test_independent_solvers_twodof.py);
    # the rigid unloading of ν = 0 changes the response after the contact's largest compression only slightly
    assert r["th_reaction_force"]["value"] == pytest.approx(2389, rel=0.01)
    assert r["reaction_force"] == r["th_reaction_force"]


def test_design_model_choice_is_stated_and_warned(case_file):
    text = BOLLARD.replace("damping: 0 %}", "damping: 0 %}\n    design_model: simplified")
    case = json_of("impact", case_file(text))
    r = case["results"]
    assert r["reaction_force"]["value"] == pytest.approx(43.30, rel=1e-3)
    assert r["governing_model"] == "Section 4 hard model"
    assert any("chosen by design_model: simplified) is below the rigid-contact limit" in w for w in case["warnings"])
    step = next(s for s in case["steps"] if s["title"] == "Design reaction force")
    assert "design_model: simplified" in step["reference"]

    chosen_th = json_of("impact", case_file(SECTION4 + "    design_model: time-history\n"))
    r = chosen_th["results"]
    assert r["reaction_force"] == r["th_reaction_force"] and r["governing_model"] == "rigid-contact limit (2DOF)"
    assert any("below the Section 4 hard model" in w for w in chosen_th["warnings"])


def test_design_model_is_validated(cli, case_file):
    path = case_file(SECTION4 + "    design_model: largest\n")
    result = cli("impact", path, "--format", "none")
    assert result.exit_code == 2
    assert "design_model" in result.stderr and "Traceback" not in result.output


def test_restitution_is_honoured_by_the_time_history(case_file):
    # The sandbag example (ν = 0): its time history uses rigid unloading, stated on the sheet
    case = json_of("impact", EXAMPLES / "impact" / "section5-soft-projectile-capped.yaml")
    assert case["results"]["governing_model"] == "time history (2DOF)"
    assert not any("like for like" in w or "ν = 1" in w for w in case["warnings"])


def test_sheet_has_time_history_figure(tmp_path, cli):
    result = cli("impact", EXAMPLES / "impact" / "section5-two-dof.yaml", "-o", tmp_path)
    assert result.exit_code == 0
    names = sorted(p.name for p in (tmp_path / "section5-two-dof_figures").iterdir())
    assert names == [
        "01-section-5-soft-projectile-k-25-kn-m-action-diagram.svg",
        "01-section-5-soft-projectile-k-25-kn-m-time-history.svg",
    ]
    html = (tmp_path / "section5-two-dof.html").read_text()
    assert html.count("<svg") == 2


def test_duration_option(case_file):
    text = (
        "command: impact\ncases:\n  - name: c\n"
        "    projectile: {mass: 10 kg, velocity: 10 m/s, restitution: 1, stiffness: 25 kN/m}\n"
        "    target: {mass: 100 kg, period: 0.28 s, damping: 0.5 %}\n"
        "    time_history: {duration: 40 ms}\n"
    )
    r = json_of("impact", case_file(text))["results"]
    # stopped at 40 ms, before the reaction peaks (≈ 100 ms): the peak is at the end
    assert r["th_time_of_peak_reaction"]["value"] == pytest.approx(0.040, rel=1e-6)


def test_duration_before_the_first_peak_warns(case_file):
    text = SECTION4 + "    time_history: {duration: 1e-9 s}\n"
    case = json_of("impact", case_file(text))
    assert any("before the target's first displacement peak" in w for w in case["warnings"])


def test_toolbox_on_a_canopy_beam_is_designed_for_the_envelope(case_file):
    # 20 kg dropped 15 m onto a canopy beam (M = 183.3 kg, K = 3840 kN/m, k = 200 kN/m, ν = 0).
    # Generalised model: V0 = √(2·9.80665·15) = 17.153 m/s, V = 20·17.153/203.3 = 1.6875 m/s,
    # T = 2π√(183.3/3.84e6) = 0.04341 s < Tm = 2π√(20/2e5) = 0.06283 s: F = M·2πV/Tm = 30.93 kN.
    text = (
        "command: impact\ncases:\n  - name: toolbox\n"
        "    projectile: {mass: 20 kg, drop_height: 15 m, restitution: 0, stiffness: 200 kN/m}\n"
        "    target: {mass: 183.3 kg, stiffness: 3840 kN/m, damping: 2 %}\n"
    )
    case = json_of("impact", case_file(text))
    r = case["results"]
    assert r["simplified_force"]["value"] == pytest.approx(30.93, rel=1e-3)
    design = max(r["simplified_force"]["value"], r["th_reaction_force"]["value"])
    assert r["reaction_force"]["value"] == design
    # capped displacement (F/M)/(2π/T)² = (30.93e3/183.3)/(2π/0.04341)² = 8.054 mm; the design
    # displacement is the larger of it and the time history's
    simplified_displacement = 30.93e3 / 183.3 / (2 * math.pi / 0.04341) ** 2 * 1e3
    expected = max(simplified_displacement, r["th_displacement"]["value"])
    assert r["displacement"]["value"] == pytest.approx(expected, rel=2e-3)
