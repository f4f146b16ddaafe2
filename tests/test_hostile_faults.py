"""Hostile inputs and faults on the newer surfaces: text characters and lengths, file names
on the terminal, figures' text, folder searches, the small writers (`new`, `schema -o`,
`package -o`), worker processes and interrupts of the Typst compile.

Each test is the regression test of one root cause: bad input exits 2 with a located
message and writes nothing; a fault is reported, never an internal error or a hang.
"""

from __future__ import annotations

import json
import os
import signal
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import EXAMPLES, SECTION4

from actions_cli.cases.base import MAX_TEXT
from actions_cli.errors import printable


def _written(out: Path) -> list[Path]:
    return sorted(out.rglob("*")) if out.exists() else []


def _refused(result, path: Path, line: int, key: str, fragments: list[str]) -> None:
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output and "internal error" not in result.stderr
    assert f"{path}:{line}: {key}: " in result.stderr, result.stderr
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


# -- text fields: characters a report cannot carry or that change what it shows ------------
@pytest.mark.parametrize(
    ("escape", "fragment"),
    [
        (r"\u202E", "bidirectional control U+202E"),  # RIGHT-TO-LEFT OVERRIDE
        (r"\u2066", "bidirectional control U+2066"),  # LEFT-TO-RIGHT ISOLATE
        (r"\uD800", "lone surrogate U+D800"),
        (r"\uFFFF", "noncharacter U+FFFF"),
        (r"\uFDD0", "noncharacter U+FDD0"),
        (r"\U0010FFFE", "noncharacter U+10FFFE"),
    ],
)
@pytest.mark.parametrize(
    ("template", "line", "key"),
    [
        ('project: {{title: "A {c} B"}}', 2, "project.title"),
        ('project: {{revisions: [{{rev: A, description: "x{c}"}}]}}', 2, "project.revisions[0].description"),
    ],
)
def test_text_refuses_bidi_surrogates_and_noncharacters(
    tmp_path, cli, case_file, escape, fragment, template, line, key
):
    text = SECTION4.replace("project: {title: Section 4}", template.format(c=escape))
    path = case_file(text)
    result = cli("impact", path, "-o", tmp_path / "out")
    _refused(result, path, line, key, [fragment])
    assert not _written(tmp_path / "out")


def test_case_name_with_a_surrogate_is_refused_with_its_line(tmp_path, cli, case_file):
    path = case_file(SECTION4.replace("name: Section 4 example", 'name: "A\\uD800"'))
    _refused(cli("impact", path, "-o", tmp_path / "out"), path, 4, "cases[0].name", ["lone surrogate U+D800"])


def test_text_fields_are_bounded(tmp_path, cli, case_file):
    title = "x" * (MAX_TEXT + 1)
    path = case_file(SECTION4.replace("{title: Section 4}", f"{{title: {title}}}"))
    result = cli("impact", path, "-o", tmp_path / "out")
    _refused(result, path, 2, "project.title", [f"at most {MAX_TEXT}"])
    assert title not in result.stderr  # the message does not echo it
    ok = case_file(SECTION4.replace("{title: Section 4}", f"{{title: {'x' * MAX_TEXT}}}"), "ok.yaml")
    assert cli("impact", ok, "--format", "none").exit_code == 0


# -- file names on the terminal -------------------------------------------------------------
def test_printable_escapes_controls_and_bidi():
    assert printable("a\rb\x1b[2Kc\n\u202ed\ud800") == "a\\rb\\x1b[2Kc\\n\\u202ed\\ud800"
    assert printable("ordinary — name ü.yaml") == "ordinary — name ü.yaml"


def test_control_characters_in_file_names_are_escaped_on_the_terminal(tmp_path, cli, case_file):
    name = "a\rb\x1b[2K\u202ec.yaml"
    path = case_file(SECTION4, name)
    result = cli("check", tmp_path)
    assert result.exit_code == 1, result.output  # no expect: block
    for stream in (result.stdout, result.stderr):
        assert "\x1b" not in stream and "\r" not in stream and "\u202e" not in stream
    assert "a\\rb\\x1b[2K\\u202ec.yaml" in result.stdout
    bad = case_file("command: impact\ncases: 3\n", "b\x1bad.yaml")
    result = cli("impact", bad, "-o", tmp_path / "out")
    assert result.exit_code == 2 and "b\\x1bad.yaml:2: cases:" in result.stderr
    assert "\x1b" not in result.stderr
    assert path.exists()


# -- text in figures -------------------------------------------------------------------------
PIER = """\
command: pier-collision
cases:
  - name: c
    vehicle: {mass: 30 t, speed: 90 km/h, stiffness: 300 kN/m}
    pier: {mass: 20 t, stiffness: 100 MN/m}
    code_loads: [{name: 'NAME', force: 3000 kN, reference: R}]
"""


def test_dollars_in_user_text_are_drawn_as_written(tmp_path, cli, case_file):
    from actions_cli.report.figures.style import literal

    assert literal("Option $2M vs $3M") == r"Option \$2M vs \$3M"
    for name in (r"Brief $\sqrt{$ load", "Option $2M vs $3M"):
        path = case_file(PIER.replace("NAME", name))
        result = cli("pier-collision", path, "-o", tmp_path / "out", "--format", "md")
        assert result.exit_code == 0, result.output
        chart = (tmp_path / "out" / "case_figures" / "01-c-design-chart.svg").read_text()
        assert f"{name}: 3000 kN" in chart.replace("&#36;", "$")  # the text itself, not math


def test_a_missing_glyph_is_not_a_numerical_warning(tmp_path, cli, case_file):
    path = case_file(PIER.replace("NAME", "桥 load"))
    result = cli("pier-collision", path, "-o", tmp_path / "out", "--format", "md")
    assert result.exit_code == 0, result.output
    assert "numerical warning" not in result.stderr
    assert "the character '桥' (U+6865) is not in the figure font (DejaVu Sans)" in result.stderr


# -- members: a point of interest next to another (or to an end) -----------------------------
@pytest.mark.parametrize("gap", [1e-4, 1e-6, 1e-9, 1e-12])
def test_a_point_next_to_the_tip_is_computed_not_a_linalg_error(gap):
    """A cantilever's first mode does not depend on where it is struck: ω₁ = 1.8751²·√(EI/μL⁴)
    (the closed form), and M(a) → μL/4 as a → L (φ(L)² = 4 ∫φ² / L for the cantilever)."""
    import numpy as np

    from actions_cli.mechanics import modes

    EI, mu, L = 1e7, 100.0, 1.5
    exact = 1.8751040687**2 * np.sqrt(EI / (mu * L**4))
    got = modes.fundamental_mode("cantilever", EI, mu, L, L - gap)
    assert got.omega == pytest.approx(exact, rel=1e-7)
    assert got.mass == pytest.approx(mu * L / 4, rel=1e-3)
    with_masses = modes.fundamental_mode("cantilever", EI, mu, L, L / 2, [(L / 2 + gap, 1.0), (L - gap, 2.0)])
    at_nodes = modes.fundamental_mode("cantilever", EI, mu, L, L / 2, [(L / 2, 1.0), (L, 2.0)])
    assert with_masses.omega == pytest.approx(at_nodes.omega, rel=2e-5)  # the masses moved by at most 0.1 mm
    assert with_masses.mass == pytest.approx(at_nodes.mass, rel=1e-4)


def test_a_point_inside_an_element_is_interpolated_continuously():
    """Moving the impact point across the merging distance changes M smoothly (no jump where
    it stops being a node of its own)."""
    from actions_cli.mechanics import modes

    L = 1.5
    tol = modes.SHORTEST_ELEMENT * L / modes.ELEMENTS
    masses = [modes.fundamental_mode("cantilever", 1e7, 100.0, L, L - g).mass for g in (1.01 * tol, 0.99 * tol)]
    assert masses[0] == pytest.approx(masses[1], rel=1e-4)


# -- folder searches ---------------------------------------------------------------------------
def test_searches_refuse_links_to_files_outside_the_folder(tmp_path, cli, case_file):
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    (outside / "secret.yaml").write_text("command: impact\nsecret: 4242\n")
    tree = tmp_path / "tree"
    (tree / "sub").mkdir(parents=True)
    (tree / "ok.yaml").write_text(SECTION4)
    (tree / "sub" / "link.yaml").symlink_to(outside / "secret.yaml")
    (tree / "sub" / "inside.yaml").symlink_to(tree / "ok.yaml")  # a link within the folder is read
    expected = f"{tree / 'sub' / 'link.yaml'}: is a symbolic link to a file outside {tree}; not read"
    for args in (
        ("check", tree),
        ("impact", tree, "-o", tmp_path / "out"),
        ("package", tree, "-o", tmp_path / "p.html"),
    ):
        result = cli(*args)
        assert result.exit_code == 2, (args, result.output)
        assert expected in result.stderr
        assert "4242" not in result.output + result.stderr
    assert not (tmp_path / "out").exists() and not (tmp_path / "p.html").exists()
    assert cli("impact", tree / "sub" / "inside.yaml", "--format", "none").exit_code == 0


def test_a_very_deep_tree_is_searched_without_recursion(tmp_path):
    from actions_cli import discovery

    top = tmp_path / "deep"
    top.mkdir()
    depth = 1500  # deeper than Python's recursion limit (and than PATH_MAX allows to name at once)
    fds = [os.open(top, os.O_RDONLY)]
    try:
        for _ in range(depth):
            os.mkdir("a", dir_fd=fds[-1])
            fds.append(os.open("a", os.O_RDONLY, dir_fd=fds[-1]))
        file = os.open("x.yaml", os.O_WRONLY | os.O_CREAT, 0o644, dir_fd=fds[-1])
        os.write(file, SECTION4.encode())
        os.close(file)
        found, problems = discovery.discover([top])
        assert problems == [] and len(found) == 1 and found[0].name == "x.yaml"
    finally:  # removed bottom up here: pytest's own clean-up of tmp_path recurses
        if len(fds) == depth + 1:
            os.unlink("x.yaml", dir_fd=fds[-1])
        for parent in reversed(fds[:-1]):
            os.close(fds.pop())
            os.rmdir("a", dir_fd=parent)
        os.close(fds.pop())


def test_an_unreadable_folder_is_reported_by_name(tmp_path, cli, monkeypatch):
    tree = tmp_path / "tree"
    (tree / "locked").mkdir(parents=True)
    (tree / "ok.yaml").write_text(SECTION4)
    real = os.scandir

    def scandir(path="."):
        if Path(path).name == "locked":
            raise PermissionError(13, "Permission denied", str(path))
        return real(path)

    def exists(path):
        if Path(path).parent.name == "locked":
            raise PermissionError(13, "Permission denied", str(path))  # what Path.exists raises there
        return os.path.lexists(path)

    monkeypatch.setattr(os, "scandir", scandir)
    monkeypatch.setattr(Path, "exists", exists)
    result = cli("check", tree, "--allow-empty")
    assert result.exit_code == 2, result.output
    assert f"{tree / 'locked'}: cannot read the folder (permission denied); its files are not searched" in result.stderr
    assert "Traceback" not in result.output and "internal error" not in result.stderr


# -- the small writers: stdout, `new FILE`, `schema -o`, `package -o` --------------------------
@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full")
@pytest.mark.parametrize("args", [("new", "impact"), ("schema", "impact")])
def test_stdout_full_or_closed_is_cannot_write(args):
    with open("/dev/full", "w") as full:
        cmd = [sys.executable, "-m", "actions_cli", *args]
        result = subprocess.run(cmd, stdout=full, stderr=subprocess.PIPE, text=True, timeout=300)
    assert result.returncode == 1 and result.stderr == "error: cannot write to stdout: disk full\n", result.stderr
    closed = subprocess.run(
        [sys.executable, "-c", "import sys; sys.stdout.close(); sys.stdout = None; from actions_cli.cli import main; "
         f"sys.argv = ['actions', *{list(args)!r}]; main()"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert closed.returncode == 1 and closed.stderr == "error: cannot write to stdout: it is closed\n", closed.stderr


def test_new_file_is_written_whole_or_not_at_all(tmp_path, cli, monkeypatch):
    from actions_cli.report import writer

    target = tmp_path / "case.yaml"
    real = writer._write

    def full(fd, text):
        real(fd, text[:10])
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(writer, "_write", full)
    result = cli("new", "impact", target)
    assert result.exit_code == 1 and f"cannot write {target}: disk full" in result.stderr
    assert list(tmp_path.iterdir()) == []  # no truncated file, no temporary
    monkeypatch.setattr(writer, "_write", real)
    assert cli("new", "impact", target).exit_code == 0  # the next attempt is not refused
    assert target.read_text().startswith("# A starter case file")
    again = cli("new", "impact", target)
    assert again.exit_code == 2 and "already exists: not overwritten" in again.stderr


@pytest.mark.parametrize("args", [("schema", "impact", "-o"), ("new", "impact"), ("package", str(EXAMPLES), "-o")])
def test_a_fifo_or_a_folder_as_the_target_is_refused_before_computing(tmp_path, cli, args, monkeypatch):
    from actions_cli import runner, schema, starter

    def never(*a, **k):
        raise AssertionError("computed before the target was checked")

    for module, name in ((schema, "case_file_schema"), (starter, "starter"), (runner, "load_files")):
        monkeypatch.setattr(module, name, never)
    suffix = ".pdf" if args[0] == "package" else ".json"
    fifo = tmp_path / f"fifo{suffix}"
    os.mkfifo(fifo)
    folder = tmp_path / f"folder{suffix}"
    folder.mkdir()
    for target, kind in ((fifo, "a FIFO"), (folder, "a folder")):
        result = cli(*args, target)
        assert result.exit_code == 2, result.output
        assert f"cannot write {target}: it is {kind}, not a regular file (not replaced)" in result.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and folder.is_dir() and not any(folder.iterdir())
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([folder.name, fifo.name])


def test_a_report_name_taken_by_a_fifo_is_refused(tmp_path, cli, case_file):
    out = tmp_path / "out"
    out.mkdir()
    os.mkfifo(out / "case.md")
    result = cli("impact", case_file(SECTION4), "-o", out)
    assert result.exit_code == 2 and "it is a FIFO, not a regular file" in result.stderr
    assert [p.name for p in out.iterdir()] == ["case.md"]


# -- worker processes and signals --------------------------------------------------------------
def _die_on_two(x: int) -> int:
    if x == 2:
        os.kill(os.getpid(), signal.SIGKILL)  # the out-of-memory killer, say
    return x


def test_a_dead_worker_fails_the_batch_naming_its_item():
    from actions_cli import batch

    with pytest.raises(batch.WorkerDied, match=r"a worker process died while computing 2"):
        with batch.ordered(_die_on_two, [1, 2, 3, 4], 2) as results:
            list(results)


def _killed_on_b(item):
    from actions_cli import runner

    if Path(item[0]).name == "b.yaml":
        os.kill(os.getpid(), signal.SIGKILL)
    return runner.FileResult([], {})


def test_a_dead_worker_stops_the_run_and_writes_nothing(tmp_path, cli, case_file, monkeypatch):
    from actions_cli import runner

    files = [case_file(SECTION4, f"{n}.yaml") for n in "abc"]
    monkeypatch.setattr(runner, "process", _killed_on_b)  # the forked workers inherit it
    result = cli("impact", *files, "-o", tmp_path / "out", "--jobs", "2")
    assert result.exit_code == 1, result.output
    assert f"a worker process died while computing {files[1]}" in result.stderr
    assert "nothing was written" in result.stderr
    assert not (tmp_path / "out").exists()


COMPILE_WAITS = """
from actions_cli.report import pdf
def compile_(source, inputs):
    mark_then_wait()  # in the compiler's process: the main process waits for it
pdf._compile = compile_
"""


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
@pytest.mark.parametrize(("patch", "extra"), [(COMPILE_WAITS, ("--format", "pdf"))])  # workers: test_batch.py
def test_signals_stop_the_typst_compile_at_once(tmp_path, case_file, sig, code, patch, extra):
    from conftest import start_at_mark

    files = [case_file(SECTION4, f"{n}.yaml") for n in "ab"]
    out = tmp_path / "out"
    proc = start_at_mark(patch, "impact", *files, "-o", out, *extra)
    try:
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=60)  # the waiting process is killed, not waited for
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, stderr
    assert stdout == "" and stderr == ""
    assert not out.exists() or not any(out.rglob("*"))


# -- custom code loads ---------------------------------------------------------------------------
def _pier_loads(loads: str) -> str:
    return PIER.replace("    code_loads: [{name: 'NAME', force: 3000 kN, reference: R}]", f"    code_loads: {loads}")


def test_blank_code_load_names_and_references_are_refused(tmp_path, cli, case_file):
    path = case_file(_pier_loads("[{name: ' ', force: 1 kN, reference: R}, {name: X, force: 1 kN, reference: ''}]"))
    result = cli("pier-collision", path, "-o", tmp_path / "out")
    _refused(result, path, 6, "cases[0].code_loads[0].name", ["cannot be empty"])
    assert f"{path}:6: cases[0].code_loads[1].reference: cannot be empty" in result.stderr


def test_code_load_keys_are_unique(tmp_path, cli, case_file):
    from actions_cli.cases.pier_collision import slug

    assert slug("桥墩") != slug("日本") and slug("桥墩").startswith("code-load-")
    assert slug("AASHTO 3.6.5 (2020)") == "aashto-3.6.5-2020"  # names with letters keep their readable key
    path = case_file(_pier_loads("[{name: 桥墩, force: 1 kN, reference: R}, {name: 日本, force: 2 kN, reference: R}]"))
    result = cli("pier-collision", path, "--format", "none", "--json")
    assert result.exit_code == 0, result.output
    keys = {k for k in json.loads(result.stdout)["cases"][0]["results"] if k.startswith("code_load:")}
    assert keys == {f"code_load:{slug('桥墩')}", f"code_load:{slug('日本')}"}
    loads = "[{name: Load A, force: 1 kN, reference: R}, {name: load-a, force: 1 kN, reference: R}]"
    clash = case_file(_pier_loads(loads))
    result = cli("pier-collision", clash, "-o", tmp_path / "out")
    _refused(result, clash, 6, "cases[0].code_loads", ["'Load A' and 'load-a' have the same result key 'load-a'"])


# -- smaller messages ------------------------------------------------------------------------------
def test_package_yaml_messages_name_project(tmp_path, cli):
    folder = tmp_path / "pk"
    folder.mkdir()
    (folder / "a.yaml").write_text(SECTION4)
    for text, message in (("[1]\n", "the top level must be a mapping with 'project:'"),
                          ("", "the file is empty: expected a mapping with 'project:'")):  # fmt: skip
        (folder / "package.yaml").write_text(text)
        result = cli("package", folder, "-o", tmp_path / "p.html")
        assert result.exit_code == 2 and message in result.stderr, result.stderr
        assert "cases:" not in result.stderr


def test_record_outside_the_folder_is_named_once(tmp_path, cli):
    (tmp_path / "secret.txt").write_text("0\n1\n0\n")
    folder = tmp_path / "case"
    folder.mkdir()
    path = folder / "s.yaml"
    path.write_text(
        "command: spectrum\ncases:\n  - name: c\n"
        "    record: {file: ../secret.txt, format: columns, time_step: 0.01 s, units: m/s^2}\n"
    )
    result = cli("spectrum", path, "-o", tmp_path / "out")
    assert result.exit_code == 2
    assert result.stderr.count("../secret.txt") == 1, result.stderr
