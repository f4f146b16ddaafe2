"""`actions new`: a commented starter case file that runs as it is, lists every
field, passes `actions check`, and is never written over an existing file."""

from __future__ import annotations

import re

import jsonschema
import pytest

from actions_cli import commands, schema, yamlio
from actions_cli.cases.base import CaseFile
from actions_cli.schema import models

COMMANDS = list(commands.MODULES)


@pytest.mark.parametrize("command", COMMANDS)
def test_new_file_runs_and_passes_check(tmp_path, cli, command):
    demo = tmp_path / "demo.yaml"
    made = cli("new", command, demo)
    assert made.exit_code == 0, made.output
    checked = cli("check", demo)
    assert checked.exit_code == 0, checked.output
    assert re.search(r"✓ .*demo\.yaml: (\d+)/\1 expectations met", checked.stdout), checked.stdout
    ran = cli(command, demo, "-o", tmp_path / "reports")
    assert ran.exit_code == 0 and (tmp_path / "reports" / "demo.html").is_file()


@pytest.mark.parametrize("command", COMMANDS)
def test_new_file_lists_every_field_and_validates_against_the_schema(cli, command):
    result = cli("new", command)  # no FILE: stdout
    assert result.exit_code == 0
    text = result.stdout
    model = CaseFile[commands.load(command).case_model]
    for cls in models(model):
        for name, field in cls.model_fields.items():
            key = field.alias or name
            assert re.search(rf"^[ #-]*{re.escape(key)}:", text, re.MULTILINE), f"{cls.__name__}.{key} not listed"
    assert "come from the" in text and "tool itself" in text  # the expect: block says where it is from
    data, _ = yamlio.load("new.yaml", text.encode())
    assert jsonschema.Draft202012Validator(schema.case_file_schema(command)).is_valid(data)


def test_comments_give_units_ranges_and_defaults(cli):
    text = cli("new", "impact").stdout
    assert re.search(r"mass: 10 kg\s+# Projectile mass m; mass, e\.g\. '10 kg'; > 0 kg; required", text)
    assert "# design_model: envelope" in text  # an optional field, commented out at its default
    assert "one of envelope, simplified, time-history" in text


def test_new_never_overwrites(tmp_path, cli):
    demo = tmp_path / "demo.yaml"
    demo.write_text("mine\n", encoding="utf-8")
    result = cli("new", "impact", demo)
    assert result.exit_code == 2 and "already exists" in result.stderr
    assert demo.read_text(encoding="utf-8") == "mine\n"
    assert cli("new", "no-such-command", tmp_path / "x.yaml").exit_code == 2
    assert not (tmp_path / "x.yaml").exists()


def test_a_case_model_without_a_starter_gets_its_required_fields_as_examples(tmp_path, cli, monkeypatch):
    from actions_cli.cases.impact import ImpactCase

    monkeypatch.setattr(ImpactCase, "STARTER", {})
    demo = tmp_path / "demo.yaml"
    assert cli("new", "impact", demo).exit_code == 0
    text = demo.read_text(encoding="utf-8")
    assert re.search(r"^      mass: 10 kg", text, re.MULTILINE) and re.search(
        r"^      period: 0.28 s", text, re.MULTILINE
    )
    assert cli("check", demo).exit_code == 0
