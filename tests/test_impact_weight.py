"""A dropped object keeps its weight, the whole support reaction and words that say what the
number is, through the impact command.

Expected values: the closed form of a plastic drop, and numbers computed independently in
tests/test_contact.py (event-driven solve_ivp of the 2DOF model with the projectile's weight).
"""

from __future__ import annotations

import json
import math

import pytest

from actions_cli.cases.impact import ImpactCase
from actions_cli.commands import impact
from actions_cli.report.document import _step_of

G = 9.80665

DROP = """\
command: impact
cases:
  - name: drop
    projectile: {{mass: 2 t, drop_height: 0.3 m, restitution: 0{extra}}}
    target: {{mass: 150 kg, stiffness: 8 MN/m, damping: 5 %}}
"""


def _results(cli, path):
    result = cli("impact", path, "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)["cases"][0]


def _case(data: dict) -> ImpactCase:
    return ImpactCase.model_validate({"name": "c", **data})


def test_dropped_load_keeps_its_weight(cli, case_file):
    case = _results(cli, case_file(DROP.format(extra="")))
    r = case["results"]
    # solve_ivp with the weight (tests/test_contact.py): R = Kx + cẋ = 309.749 kN, Δ = 38.706 mm
    assert r["reaction_force"]["value"] == pytest.approx(309.749, rel=1e-5)
    assert r["displacement"]["value"] == pytest.approx(38.706, rel=1e-5)
    assert r["th_acceleration"]["value"] == pytest.approx(462.455, rel=1e-5)
    assert r["governing_model"] == "rigid-contact limit (2DOF)"
    titles = [s["title"] for s in case["steps"]]
    assert any(t.startswith("Weight of the downward projectile") for t in titles)
    static = next(s for s in case["steps"] if s["title"].startswith("Static deflection"))
    assert static["result"]["value"] == pytest.approx(2000 * G / 8e6 * 1e3, rel=1e-12)  # mg/K in mm
    assert any("neglect the projectile's weight" in w for w in case["warnings"])


def test_horizontal_direction_leaves_the_weight_out(cli, case_file):
    r = _results(cli, case_file(DROP.format(extra=", direction: horizontal")))["results"]
    # the weightless time history: K·Δ = 289.906 kN (tests/test_contact.py), R a little above
    assert r["displacement"]["value"] * 8.0 == pytest.approx(289.906, rel=1e-5)  # mm × 8 kN/mm
    assert 289.906 < r["reaction_force"]["value"] < 289.906 * 1.001


def test_direction_defaults_and_choice():
    base = {"target": {"mass": "150 kg", "stiffness": "8 MN/m"}}
    drop = _case({"projectile": {"mass": "1 kg", "drop_height": "1 m", "restitution": 0}, **base})
    thrown = _case({"projectile": {"mass": "1 kg", "velocity": "1 m/s", "restitution": 0}, **base})
    down = _case(
        {"projectile": {"mass": "1 kg", "velocity": "1 m/s", "restitution": 0, "direction": "downward"}, **base}
    )
    assert drop.projectile.is_downward and not thrown.projectile.is_downward and down.projectile.is_downward
    assert impact.solve(down).weight.W == pytest.approx(G)
    assert impact.solve(thrown).weight is None


def test_plastic_drop_on_the_sheet_matches_the_closed_form():
    # undamped, no separation: x_max = mg/K + √((mg/K)² + (V/ω)²)
    m, M, K, h = 100.0, 1000.0, 1e6, 0.3
    case = _case(
        {
            "projectile": {"mass": f"{m} kg", "drop_height": f"{h} m", "restitution": 0},
            "target": {"mass": f"{M} kg", "stiffness": f"{K} N/m", "damping": "0 %"},
        }
    )
    V, w, x_st = m * math.sqrt(2 * G * h) / (m + M), math.sqrt(K / (m + M)), m * G / K
    result = impact.solve(case)
    assert result.run.displacement == pytest.approx(x_st + math.hypot(x_st, V / w), rel=1e-12)
    assert result.design.F == pytest.approx(K * (x_st + math.hypot(x_st, V / w)), rel=1e-12)


def test_labels_say_what_the_number_is(cli, case_file):
    case = _results(cli, case_file(DROP.format(extra="")))
    sheet = impact.build(_case({k: v for k, v in _drop_data().items()}))
    assert sheet.results["acceleration"].label == "Design pseudo-acceleration F/M"
    assert "physical" in sheet.results["th_acceleration"].label
    # the pseudo-acceleration F/M has its own step, and is far above the physical acceleration
    step = _step_of(sheet, sheet.results["acceleration"])
    assert step is not None and step.title.startswith("Design pseudo-acceleration F/M")
    assert case["results"]["acceleration"]["value"] > 4 * case["results"]["th_acceleration"]["value"]
    assert any("R = K·x + c·ẋ" in n for n in sheet.notes)


def _drop_data():
    return {
        "projectile": {"mass": "2 t", "drop_height": "0.3 m", "restitution": 0},
        "target": {"mass": "150 kg", "stiffness": "8 MN/m", "damping": "5 %"},
    }


CANTILEVER = {
    "projectile": {"mass": "20 kg", "velocity": "5 m/s", "restitution": 0, "stiffness": "200 kN/m"},
    "target": {
        "member": {
            "support": "cantilever",
            "length": "3 m",
            "impact_at": "3 m",
            "section": {"shape": "rectangular", "depth": "300 mm", "width": "200 mm", "axis": "major"},
            "material": "steel",
            "effective_mass": "both",
        },
        "damping": "2 %",
    },
}


def test_member_force_is_the_equivalent_static_force_and_its_basis_is_the_envelope():
    sheet = impact.build(_case(CANTILEVER))
    force = sheet.results["reaction_force"]
    assert force.label == "Design equivalent static force F at the impact point"
    # the cantilever's support shear equals F: the basis is the envelope, not that later step
    basis = _step_of(sheet, force)
    assert basis.title == "Design equivalent static force at the impact point: the envelope of the two idealisations"
    assert any(s.title.startswith("Support reaction") and s.result == force.value for s in sheet.steps)


def test_both_idealisations_give_each_design_value_its_own_step():
    sheet = impact.build(_case(CANTILEVER))
    for key, title in (
        ("displacement", "Design displacement: the envelope of the two idealisations"),
        ("acceleration", "Design pseudo-acceleration F/M: the envelope of the two idealisations"),
    ):
        step = _step_of(sheet, sheet.results[key])
        assert step is not None and step.title == title


def test_a_dropped_bag_on_a_canopy_member_keeps_its_weight():
    data = {**CANTILEVER, "projectile": {**CANTILEVER["projectile"]}}
    data["projectile"].pop("velocity")
    data["projectile"]["drop_height"] = "1.2755 m"  # V0 = 5 m/s
    down, level = impact.build(_case(data)), impact.build(_case(CANTILEVER))
    assert down.results["reaction_force"].value.value > level.results["reaction_force"].value.value
    assert any("Downward projectile" in n for n in down.notes)


def test_collision_pulse_refuses_a_downward_projectile(cli, case_file):
    path = case_file(
        "command: spectrum\ncases:\n  - name: pulse\n    pulse:\n      shape: collision\n"
        "      projectile: {mass: 50 kg, velocity: 0.65 m/s, restitution: 1, stiffness: 1880 N/m, "
        "direction: downward}\n      target: {mass: 1000 kg, period: 10 s, damping: 0 %}\n"
    )
    result = cli("spectrum", path, "--format", "none")
    assert result.exit_code == 2
    assert "direction: downward" in result.output
