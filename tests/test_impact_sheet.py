"""The impact sheet: steps, results and warnings through the command (paper Sections 4–5)."""

from __future__ import annotations

import json

import pytest
from conftest import EXAMPLES, SECTION4


def _results(cli, path):
    result = cli("impact", path, "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)["cases"][0]


def test_hard_projectile_has_no_time_history(cli, case_file):
    case = _results(cli, case_file(SECTION4))
    assert "th_reaction_force" not in case["results"]
    assert "projectile_period" not in case["results"] and "peak_force_cap" not in case["results"]


def test_section5_time_history_on_the_sheet(cli):
    case = _results(cli, EXAMPLES / "impact" / "section5-two-dof.yaml")
    r = case["results"]
    # provisions.md: peak reaction about 3.9 kN at about 0.10 s; contact about 4.8 kN
    assert r["th_reaction_force"]["value"] == pytest.approx(3.9, rel=0.02)
    assert r["th_time_of_peak_reaction"]["value"] == pytest.approx(0.10, abs=0.005)
    assert r["th_contact_force"]["value"] == pytest.approx(4.8, rel=0.02)
    # the reaction does not exceed the generalised cap (9.1 kN) when m ≪ M
    assert r["th_reaction_force"]["value"] < r["peak_force_cap"]["value"]
    titles = [s["title"] for s in case["steps"]]
    assert any("2DOF time history" in t for t in titles)
    assert any("Generalised model against the 2DOF" in t for t in titles)


def test_unconservative_generalised_model_is_flagged(cli, case_file):
    # a heavy soft projectile on a stiff, light target: the cap falls below the 2DOF result
    text = (
        "command: impact\ncases:\n  - name: heavy\n"
        "    projectile: {mass: 30 t, velocity: 25 m/s, restitution: 0, stiffness: 300 kN/m}\n"
        "    target: {mass: 20 t, stiffness: 100 MN/m, damping: 5 %}\n"
    )
    case = _results(cli, case_file(text))
    r = case["results"]
    # provisions.md: generalised 949 kN (ν = 0), 2DOF about 2.39 MN
    assert r["reaction_force"]["value"] == pytest.approx(949, rel=5e-3)
    assert r["th_reaction_force"]["value"] == pytest.approx(2390, rel=0.01)
    assert any("unconservative" in w for w in case["warnings"])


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


def test_duration_option(cli, case_file):
    text = (
        "command: impact\ncases:\n  - name: c\n"
        "    projectile: {mass: 10 kg, velocity: 10 m/s, restitution: 1, stiffness: 25 kN/m}\n"
        "    target: {mass: 100 kg, period: 0.28 s, damping: 0.5 %}\n"
        "    time_history: {duration: 40 ms}\n"
    )
    r = _results(cli, case_file(text))["results"]
    # stopped at 40 ms, before the reaction peaks (≈ 100 ms): the peak is at the end
    assert r["th_time_of_peak_reaction"]["value"] == pytest.approx(0.040, rel=1e-6)


def test_restitution_difference_is_not_called_unconservative(cli):
    # ν = 0 given; the 2DOF contact is elastic. With ν = 1 the generalised cap (2.909 kN) is
    # above the 2DOF reaction, so the sheet names the restitution, not the model.
    case = _results(cli, EXAMPLES / "impact" / "section5-soft-projectile-capped.yaml")
    assert not any("unconservative" in w for w in case["warnings"])
    assert any("the difference is the restitution" in w for w in case["warnings"])
    nu1 = next(s for s in case["steps"] if s["title"] == "Generalised model's force with ν = 1")
    # 200 kg × 2π/0.62832 s × (20 × 2 × 8 / 220) m/s = 2909.1 N
    assert nu1["result"]["value"] == pytest.approx(2.9091, rel=1e-4)
