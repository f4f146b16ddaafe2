"""Batch runs: `--jobs N` gives byte for byte what a serial run gives, all or
nothing still holds with workers, folders are accepted, the progress bar and the closing
summary line."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
from pathlib import Path

import pytest
from conftest import EXAMPLES, SECTION4, start_at_mark

from actions_cli import batch

BATCH = [
    "impact/section4-hard-projectile.yaml",
    "impact/section5-soft-projectile-capped.yaml",
    "impact/nonlinear-target.yaml",
    "pier-collision/car-park-column.yaml",
    "pier-collision/heavy-lorry-stiff-pier.yaml",
]
FAILING = SECTION4.replace(
    "target: {mass: 100 kg, period: 0.28 s, damping: 0.5 %}",
    "target: {mass: 100 kg, capacity: [[0 mm, 0 kN], [10 mm, 1 kN]]}",
)


def _copy(names: list[str], folder: Path) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    return [Path(shutil.copy(EXAMPLES / n, folder / Path(n).name)) for n in names]


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _timeless(text: str) -> str:
    """stderr without the closing line's time."""
    return re.sub(r", [\d.]+ s$", ", <time>", text, flags=re.MULTILINE)


def test_ordered_keeps_the_order_of_the_items():
    for items, jobs, expected in (([-3, 1, -2, 5, -4], 2, [3, 1, 2, 5, 4]), ([-3], 4, [3]), ([], 2, [])):
        with batch.ordered(abs, items, jobs) as results:  # one item or none: no pool
            assert list(results) == expected


@pytest.mark.slow
@pytest.mark.parametrize("command", ["impact", "pier-collision"])
def test_jobs_give_the_serial_output_byte_for_byte(tmp_path, cli, command, monkeypatch):
    from actions_cli.report.figures import cache

    files = _copy([n for n in BATCH if n.startswith(command + "/")], tmp_path / "in")
    runs = {}
    for jobs in ("1", "2"):
        out = tmp_path / f"out{jobs}"
        monkeypatch.setenv(cache.SWITCH, "off")  # every figure drawn, in this process and in the workers
        table = cli(command, *files, "-o", out, "--jobs", jobs)
        monkeypatch.setenv(cache.SWITCH, "on")  # the figures as kept (drawn by the first of these runs)
        as_json = cli(command, *files, "-o", tmp_path / f"json{jobs}", "--jobs", jobs, "--json")
        assert table.exit_code == 0 and as_json.exit_code == 0, table.output
        runs[jobs] = (
            _tree(out),
            table.stdout,
            _timeless(table.stderr.replace(str(out), "OUT")),
            as_json.stdout,
            _tree(tmp_path / f"json{jobs}"),
        )
    serial, parallel = runs["1"], runs["2"]
    assert serial[0] and serial[0] == parallel[0]  # every report, figure and CSV file
    assert serial[1:] == parallel[1:]  # the tables, stderr, the JSON, the files with --json
    assert len(json.loads(serial[3])) == len(files)
    assert f"{len(files)} files, {len(files)} cases" in serial[2]


def test_check_with_jobs_prints_what_a_serial_check_prints(cli, examples_check):
    serial = examples_check
    parallel = cli("check", EXAMPLES, "--jobs", "2")
    assert serial.exit_code == parallel.exit_code == 0
    assert serial.stdout == parallel.stdout and serial.stderr == parallel.stderr


def test_a_failing_file_among_workers_writes_nothing(tmp_path, cli):
    files = _copy(BATCH[:2], tmp_path / "in")
    bad = tmp_path / "in" / "bad.yaml"
    bad.write_text(FAILING, encoding="utf-8")
    outcomes = {}
    for jobs in ("1", "2"):
        out = tmp_path / f"out{jobs}"
        result = cli("impact", files[0], bad, files[1], "-o", out, "--jobs", jobs)
        assert result.exit_code == 1 and "exceeds the capacity" in result.stderr
        assert not out.exists() or not any(out.rglob("*"))  # all or nothing
        outcomes[jobs] = result.stderr
    assert outcomes["1"] == outcomes["2"]


def test_earlier_reports_are_kept_when_a_batch_fails(tmp_path, cli):
    files = _copy(BATCH[:3], tmp_path / "in")
    out = tmp_path / "out"
    assert cli("impact", *files, "-o", out, "--jobs", "2").exit_code == 0
    before = _tree(out)
    files[1].write_text(FAILING, encoding="utf-8")
    assert cli("impact", *files, "-o", out, "--jobs", "2").exit_code == 1
    assert _tree(out) == before


def test_a_folder_runs_the_files_for_the_command(tmp_path, cli):
    _copy([*BATCH, "seismic/melbourne-office.yaml"], tmp_path / "cases")
    result = cli("impact", tmp_path / "cases", "-o", tmp_path / "r", "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    ran = sorted(Path(doc["file"]).name for doc in json.loads(result.stdout))
    assert ran == ["nonlinear-target.yaml", "section4-hard-projectile.yaml", "section5-soft-projectile-capped.yaml"]
    empty = tmp_path / "empty"
    empty.mkdir()
    refused = cli("impact", empty, "-o", tmp_path / "r2")
    assert refused.exit_code == 2 and "without case files for 'actions impact'" in refused.stderr


def test_progress_bar_over_files_on_a_terminal_only(tmp_path, cli, monkeypatch):
    files = _copy(BATCH[:2], tmp_path / "in")
    plain = cli("impact", *files, "-o", tmp_path / "a", "--json", "--format", "none")
    assert "file 1 of 2" not in plain.stderr
    monkeypatch.setenv("TTY_COMPATIBLE", "1")  # rich: treat stderr as a terminal
    shown = cli("impact", *files, "-o", tmp_path / "b", "--json", "--format", "none")
    assert shown.exit_code == 0
    assert "computing: file" in shown.stderr and "of 2" in shown.stderr and "2/2" in shown.stderr
    assert len(json.loads(shown.stdout)) == 2  # stdout is still JSON only
    quiet = cli("impact", *files, "-o", tmp_path / "c", "--quiet")
    assert quiet.exit_code == 0 and quiet.stderr == "" and quiet.stdout == ""


def test_summary_line_counts_files_cases_and_warnings(tmp_path, cli, case_file):
    warned = case_file(SECTION4.replace("damping: 0.5 %", "damping: 0.5"), "warned.yaml")  # a per-cent slip
    plain = case_file(SECTION4, "plain.yaml")
    result = cli("impact", warned, plain, "-o", tmp_path / "r", "--format", "none")
    assert result.exit_code == 0
    assert re.search(r"^2 files, 2 cases, 1 warnings, [\d.]+ s$", result.stderr, re.MULTILINE), result.stderr


@pytest.mark.parametrize(
    ("sig", "group", "code"),
    [(signal.SIGTERM, False, 143), (signal.SIGINT, True, 130)],
    ids=["SIGTERM to the main process", "Ctrl-C to the process group"],
)
def test_a_signal_while_workers_compute_stops_cleanly(tmp_path, sig, group, code):
    """The workers are held computing (each says so on a pipe, :func:`conftest.start_at_mark`)
    when the signal comes: deterministic whatever the machine's load."""
    files = _copy(["impact/section4-hard-projectile.yaml", "impact/section5-two-dof.yaml"], tmp_path / "in")
    out = tmp_path / "out"
    patch = "from actions_cli import runner\ndef process(item):\n    mark_then_wait()\nrunner.process = process\n"
    proc = start_at_mark(patch, "impact", *files, "-o", out, "--jobs", "2")
    try:
        if group:  # a terminal's Ctrl-C reaches every process of the group: the workers ignore it
            os.killpg(proc.pid, sig)
        else:
            proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=60)  # the waiting workers are killed, not waited for
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, stderr
    assert stdout == "" and stderr == ""  # no traceback from the main process or a worker
    assert not out.exists() or not any(out.rglob("*"))


def test_check_with_jobs_reports_bad_and_failing_files_as_serially(tmp_path, cli):
    folder = tmp_path / "cases"
    _copy(BATCH[:3], folder)
    (folder / "a-invalid.yaml").write_text("command: impact\ncases: {}\n", encoding="utf-8")
    failing = (EXAMPLES / BATCH[0]).read_text(encoding="utf-8").replace("4.08 kN ± 1%", "5 kN ± 1%")
    (folder / "b-failing.yaml").write_text(failing, encoding="utf-8")
    (folder / "c-broken.yaml").write_text(FAILING, encoding="utf-8")  # the calculation fails
    runs = [cli("check", folder, "--jobs", jobs) for jobs in ("1", "2")]
    assert runs[0].exit_code == runs[1].exit_code == 2  # an invalid file: exit 2 at the end
    assert runs[0].stdout == runs[1].stdout and runs[0].stderr == runs[1].stderr
    assert "✗" in runs[0].stdout and "calculation failed" in runs[0].stderr


def test_a_rewritten_figures_folder_loses_only_the_tools_stale_figures(tmp_path, cli, case_file):
    two = SECTION4 + (
        "  - name: Second case\n    projectile: {mass: 5 kg, velocity: 10 m/s, restitution: 0}\n"
        "    target: {mass: 100 kg, period: 0.28 s}\n"
    )
    path = case_file(two, "s4.yaml")
    out = tmp_path / "r"
    assert cli("impact", path, "-o", out).exit_code == 0
    figures = out / "s4_figures"
    first = sorted(p.name for p in figures.iterdir())
    assert any(n.startswith("02-second-case-") for n in first)
    (figures / "notes.txt").write_text("mine", encoding="utf-8")  # not the tool's: kept
    (figures / "my-plot.svg").write_text("<svg/>", encoding="utf-8")  # not the tool's pattern: kept
    path.write_text(SECTION4, encoding="utf-8")  # the second case is gone
    assert cli("impact", path, "-o", out, "--format", "html").exit_code == 0  # no SVGs written: none removed
    assert sorted(p.name for p in figures.iterdir()) == sorted([*first, "my-plot.svg", "notes.txt"])
    assert cli("impact", path, "-o", out).exit_code == 0
    left = sorted(p.name for p in figures.iterdir())
    assert left == sorted([n for n in first if n.startswith("01-")] + ["my-plot.svg", "notes.txt"])
    other = out / "other_figures"  # another report's folder, not rewritten by this run: untouched
    other.mkdir()
    (other / "01-x-action-diagram.svg").write_text("<svg/>", encoding="utf-8")
    assert cli("impact", path, "-o", out).exit_code == 0
    assert (other / "01-x-action-diagram.svg").exists()
