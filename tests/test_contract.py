"""The JSON/YAML contract users' scripts rely on (README: "Case files", "JSON output"): result keys and value forms.

The key lists below are copied from the contract; a change here is a contract change and
must be made deliberately.
"""

from __future__ import annotations

import json

import pytest
from conftest import EXAMPLES

from actions_cli import commands
from actions_cli.units import registry

CONTRACT_KEYS = {
    "impact": [
        "impact_velocity",
        "target_velocity",
        "target_period",
        "projectile_period",
        "hard_acceleration",
        "hard_displacement",
        "hard_force",
        "peak_force_cap",
        "simplified_force",
        "acceleration",
        "displacement",
        "reaction_force",
        "governing_model",
        "nonlinear_displacement",
        "nonlinear_force",
        "energy_displacement",
        "th_reaction_force",
        "th_displacement",
        "th_contact_force",
        "th_time_of_peak_reaction",
        "th_reaction_force_min",
        "th_acceleration",
    ],
    "seismic": [
        "probability_factor",
        "hazard_factor",
        "kpz",
        "period",
        "spectral_shape_factor",
        "spectral_acceleration",
        "spectral_velocity",
        "spectral_displacement",
        "max_acceleration",
        "max_velocity",
        "max_displacement",
        "corner_period_1",
        "corner_period_2",
        "c1",
        "c2",
        "c3",
        "earthquake_design_category",
        "design_coefficient",
        "base_shear",
        "level_forces",
        "peak_ground_acceleration",  # codes other than as1170.4 (code: ts1170.5, en1998-1)
    ],
    "pier-collision": [
        "impact_speed",
        "vehicle_period",
        "pier_period",
        "pier_mass",
        "pier_stiffness",
        "target_velocity",
        "generalised_force",
        "en_annex_c_force",
        "en_annex_c_duration",
        "th_reaction_force",
        "th_contact_force",
        "design_force",
        "governing_model",
    ],
}
PREFIXES = {"pier-collision": ["code_load", "utilisation"]}


@pytest.mark.parametrize("command", sorted(CONTRACT_KEYS))
def test_every_contract_key_is_a_result_key(command):
    module = commands.load(command)
    missing = [k for k in CONTRACT_KEYS[command] if k not in module.result_keys]
    assert not missing, missing
    for prefix in PREFIXES.get(command, []):
        assert commands.is_result_key(module, f"{prefix}:some-id")


@pytest.mark.parametrize(
    "command, folder", [("impact", "impact"), ("seismic", "seismic"), ("pier-collision", "pier-collision")]
)
def test_json_values_have_the_contract_form(cli, command, folder):
    """Every value is {value: float, unit: pint-parsable}, a string, or a list of quantities."""
    files = sorted((EXAMPLES / folder).glob("*.yaml"))
    result = cli(command, *files, "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    docs = json.loads(result.stdout)
    docs = docs if isinstance(docs, list) else [docs]
    module = commands.load(command)
    seen: set[str] = set()
    for doc in docs:
        assert set(doc) == {"command", "file", "cases"} and doc["command"] == command
        for case in doc["cases"]:
            assert {"name", "results", "steps", "warnings"} <= set(case)
            for key, value in case["results"].items():
                assert commands.is_result_key(module, key), key
                seen.add(key)
                for q in value if isinstance(value, list) else [value]:
                    if isinstance(q, str):
                        continue
                    assert set(q) == {"value", "unit"} and isinstance(q["value"], float), (key, q)
                    registry().Unit(q["unit"])
            for n, step in enumerate(case["steps"], start=1):
                assert step["number"] == n and step["reference"] and step["title"]
    # the examples exercise most of the contract
    assert len(seen & set(CONTRACT_KEYS[command])) >= len(CONTRACT_KEYS[command]) - 2, sorted(
        set(CONTRACT_KEYS[command]) - seen
    )
