"""`actions schema`: the JSON Schema of each command's case files, from the
validation models; the committed schemas/ are what it generates; every example validates
and names its schema on its first line; the schema rejects structural mistakes."""

from __future__ import annotations

import copy
import datetime
import json
import subprocess
import sys

import jsonschema
import pytest
from conftest import EXAMPLE_FILES, EXAMPLES, ROOT

from actions_cli import commands, schema, yamlio

SCHEMAS = ROOT / "schemas"
HEADER = "# yaml-language-server: $schema="


def _plain(value):
    """YAML data as an editor's YAML language server sees it (a date is its text)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, (datetime.date, datetime.datetime)):
        return value.isoformat()
    return value


def _validator(command: str) -> jsonschema.Draft202012Validator:
    document = schema.case_file_schema(command)
    jsonschema.Draft202012Validator.check_schema(document)
    return jsonschema.Draft202012Validator(document)


def test_schema_command_prints_json(cli):
    result = cli("schema", "impact")
    assert result.exit_code == 0
    document = json.loads(result.stdout)
    assert document["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    proc = subprocess.run(
        f"{sys.executable} -m actions_cli schema impact | {sys.executable} -m json.tool",
        shell=True,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0 and json.loads(proc.stdout) == document


def test_schema_all_writes_one_file_per_command(tmp_path, cli):
    result = cli("schema", "--all", "-o", tmp_path / "s")
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in (tmp_path / "s").iterdir()) == sorted(schema.file_name(c) for c in commands.MODULES)
    assert cli("schema", "impact", "-o", tmp_path / "one.json").exit_code == 0
    assert json.loads((tmp_path / "one.json").read_text()) == schema.case_file_schema("impact")
    assert cli("schema").exit_code == 2  # neither a command nor --all
    assert cli("schema", "--all").exit_code == 2  # --all needs -o DIR
    assert cli("schema", "spectra-of-doom").exit_code == 2


@pytest.mark.parametrize("command", list(commands.MODULES))
def test_committed_schema_is_the_generated_one(command):
    committed = SCHEMAS / schema.file_name(command)
    assert committed.is_file(), f"run `actions schema --all -o schemas` to add {committed.name}"
    assert committed.read_text(encoding="utf-8") == schema.dumps(schema.case_file_schema(command)), (
        "schemas/ is out of date: run `actions schema --all -o schemas`"
    )


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.name)
def test_every_example_names_its_schema_and_validates(path):
    first = path.read_text(encoding="utf-8").splitlines()[0]
    data, _ = yamlio.load(path)
    assert first.startswith(HEADER), first
    target = (path.parent / first.removeprefix(HEADER)).resolve()
    assert target == (SCHEMAS / schema.file_name(data["command"])).resolve()
    errors = list(_validator(data["command"]).iter_errors(_plain(data)))
    assert not errors, [e.message for e in errors]


def test_quantities_carry_unit_range_and_examples():
    target = schema.case_file_schema("impact")["$defs"]["Target"]["properties"]
    # the target's mass is optional (or a member): a string or null
    assert {"type": "null"} in target["mass"]["anyOf"] and target["mass"]["examples"] == ["10 kg"]
    assert "Effective mass M" in target["mass"]["description"] and "> 0 kg" in target["mass"]["description"]
    assert target["damping"]["default"] == 0.05 and "5 %" in target["damping"]["description"]
    column = schema.case_file_schema("pier-collision")["$defs"]["Column"]["properties"]
    assert column["top_mass"]["default"] == "0 kg"  # a default as it is written
    assert column["support"]["enum"] == ["cantilever", "propped", "fixed-fixed", "pinned-pinned"]
    case = schema.case_file_schema("seismic")["$defs"]["SeismicCase"]["properties"]
    assert case["design_working_life"]["default"] == "50 years"
    assert "base_shear" in case["expect"]["propertyNames"]["anyOf"][0]["enum"]


def _section4() -> dict:
    data, _ = yamlio.load(EXAMPLES / "impact" / "section4-hard-projectile.yaml")
    return _plain(data)


def _mutations():
    """The structural half of the bad-input corpus: what the schema alone must refuse."""

    def unknown_key(d):
        d["cases"][0]["projectile"]["colour"] = "red"

    def misspelt_key(d):
        d["cases"][0]["target"]["peroid"] = d["cases"][0]["target"].pop("period")

    def unknown_top_key(d):
        d["case"] = d.pop("cases")

    def wrong_type_mapping(d):
        d["cases"][0]["target"] = "100 kg"

    def wrong_type_list(d):
        d["cases"] = {"name": "x"}

    def number_without_unit(d):
        d["cases"][0]["projectile"]["mass"] = 10

    def missing_required(d):
        del d["cases"][0]["projectile"]["mass"]

    def missing_name(d):
        del d["cases"][0]["name"]

    def no_cases(d):
        d["cases"] = []

    def bad_enum(d):
        d["cases"][0]["design_model"] = "average"

    def unknown_result_key(d):
        d["cases"][0]["expect"]["reaction_forces"] = "4 kN"

    def wrong_command(d):
        d["command"] = "seismic"

    return [
        unknown_key,
        misspelt_key,
        unknown_top_key,
        wrong_type_mapping,
        wrong_type_list,
        number_without_unit,
        missing_required,
        missing_name,
        no_cases,
        bad_enum,
        unknown_result_key,
        wrong_command,
    ]


@pytest.mark.parametrize("mutate", _mutations(), ids=lambda f: f.__name__)
def test_schema_rejects_structural_mistakes(mutate):
    validator = _validator("impact")
    good = _section4()
    assert validator.is_valid(good)
    bad = copy.deepcopy(good)
    mutate(bad)
    assert not validator.is_valid(bad)


def test_pier_code_loads_by_id_or_mapping():
    validator = _validator("pier-collision")
    data, _ = yamlio.load(EXAMPLES / "pier-collision" / "car-park-column.yaml")
    data = _plain(data)
    assert validator.is_valid(data)
    data["cases"][0]["code_loads"].append("no-such-code-load")
    assert not validator.is_valid(data)
