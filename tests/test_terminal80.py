"""The terminal: the results table at 80 columns cuts nothing; wide terminals get
the full table; warnings as text on stderr; `actions check` one line per file."""

from __future__ import annotations

import io
import re
import shutil

import pytest
from conftest import EXAMPLE_FILES, EXAMPLES, SECTION4, computed
from rich.console import Console

from actions_cli.report import terminal
from actions_cli.sheet import value_text


def _render(path, width: int) -> str:
    loaded, sheets = computed(path)
    buffer = io.StringIO()
    console = Console(file=buffer, width=width, highlight=False, color_system=None)
    terminal.results_table(loaded, sheets, console)
    return buffer.getvalue()


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.name)
def test_results_at_80_columns_cut_no_header_and_no_value(path):
    text = _render(path, 80)
    _, sheets = computed(path)
    assert "…" not in text  # rich's mark of a cut header or cell
    assert all(len(line) <= 80 for line in text.splitlines()), text
    words = set(re.findall(r"\S+", text.replace("│", " ").replace("┃", " ")))
    for sheet in sheets:
        for key, result in sheet.results.items():
            if key not in computed(path)[0].definition.summary_keys:
                continue
            for word in result.label.split():
                assert word in words, f"{word!r} of {result.label!r} cut at 80 columns"
            value = value_text(result.value)
            if not isinstance(result.value, str):
                assert value in text, f"{value!r} wrapped or cut at 80 columns"


@pytest.mark.parametrize(
    "path",
    [EXAMPLES / "seismic" / "unified-earthquake-and-impact.yaml", EXAMPLES / "pier-collision" / "car-park-column.yaml"],
    ids=lambda p: p.name,
)
def test_wide_terminals_get_the_full_table(path):
    text = _render(path, 250)
    header = next(line for line in text.splitlines() if "case" in line)
    _, sheets = computed(path)
    assert "┃" in header  # a header row: the table, not the compact blocks
    assert sum(1 for line in text.splitlines() if line.startswith("│ ") and line.split("│")[1].strip()) >= len(sheets)


def test_unified_cases_show_impact_reaction_and_governing_action():
    text = _render(EXAMPLES / "seismic" / "unified-earthquake-and-impact.yaml", 250)
    assert "Impact reaction force F" in text and "Governing action" in text
    assert "154.4 kN" in text and "earthquake" in text
    assert "0.1000" in text  # EDC I: the coefficient 0.1 that gives V (Cl 5.3)


def test_edc_one_and_two_rows_share_a_neutral_header():
    _, sheets = computed(EXAMPLES / "seismic" / "melbourne-office.yaml")
    sheets = sheets + computed(EXAMPLES / "seismic" / "unified-earthquake-and-impact.yaml")[1][:1]  # EDC II, I
    assert terminal._header([s.results["design_coefficient"].label for s in sheets]) == "Design coefficient"


def test_warnings_on_stderr_under_the_table_each_once(tmp_path, cli, case_file):
    path = case_file(SECTION4.replace("damping: 0.5 %", "damping: 0.5"), "warned.yaml")  # a per-cent slip
    result = cli("impact", path, "-o", tmp_path / "r", "--format", "none")
    assert result.exit_code == 0
    lines = [line for line in result.stderr.splitlines() if line.startswith("warning:")]
    assert len(lines) == 1 and "Section 4 example" in lines[0] and "damping" in lines[0]
    quiet = cli("impact", path, "-o", tmp_path / "q", "--format", "none", "--quiet")
    assert quiet.exit_code == 0 and quiet.stderr == ""
    as_json = cli("impact", path, "-o", tmp_path / "j", "--format", "none", "--json")
    assert "warning:" not in as_json.stderr  # in --json they are in the JSON


def test_check_prints_one_line_per_file(cli, examples_check):
    result = examples_check
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert len(lines) == len(EXAMPLE_FILES) + 1  # one per file and the summary
    assert all(re.match(r"✓ .*\.yaml: (\d+)/\1 expectations met$", line) for line in lines[:-1]), lines
    verbose = cli("check", EXAMPLES, "--verbose")
    assert verbose.exit_code == 0 and "expected" in verbose.stdout and len(verbose.stdout.splitlines()) > 100


def test_check_shows_the_table_of_a_failing_file_only(tmp_path, cli):
    good = shutil.copy(EXAMPLES / "impact" / "section4-hard-projectile.yaml", tmp_path / "good.yaml")
    bad = tmp_path / "bad.yaml"
    text = (EXAMPLES / "impact" / "section4-hard-projectile.yaml").read_text(encoding="utf-8")
    bad.write_text(text.replace("reaction_force: 4.08 kN ± 1%", "reaction_force: 5 kN ± 1%"), encoding="utf-8")
    result = cli("check", good, bad)
    assert result.exit_code == 1
    assert re.search(r"^✓ .*good\.yaml: 6/6 expectations met$", result.stdout, re.MULTILINE)
    assert re.search(r"^✗ .*bad\.yaml: 5/6 expectations met$", result.stdout, re.MULTILINE)
    assert "FAIL" in result.stdout and result.stdout.count("pass") == 5  # the failing file's table only
    quiet = cli("check", good, bad, "--quiet")
    assert quiet.exit_code == 1 and "good.yaml" not in quiet.stdout and "bad.yaml" in quiet.stdout
