"""Every example case file re-checked against its `expect:` block (`actions check examples`)."""

from __future__ import annotations

from pathlib import Path

from conftest import EXAMPLE_FILES

import actions_cli
from actions_cli.report import render


def test_all_examples_meet_their_expectations(examples_check):
    result = examples_check
    assert result.exit_code == 0, result.stdout + result.stderr
    assert " 0 not met" in result.stdout


def test_every_example_has_expectations():
    from actions_cli import yamlio

    files = EXAMPLE_FILES
    assert files
    for path in files:
        data, _ = yamlio.load(path)
        assert data.get("command"), path
        assert all(case.get("expect") for case in data["cases"]), path


def test_templates_ship_inside_an_installed_package():
    """In a non-editable install the templates come from inside the package."""
    package = Path(actions_cli.__file__).resolve().parent
    if "site-packages" in str(package):
        assert render.templates_dir() == package / "templates"
    assert (render.templates_dir() / "_case.html.j2").is_file()
