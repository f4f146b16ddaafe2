"""Output safety: all-or-nothing writes, the umask, no symlinks followed, unusable output
folders, SIGTERM/SIGINT/SIGKILL, stale temporaries, warnings kept off stderr, Markdown and
HTML escaping of user strings and file names."""

from __future__ import annotations

import errno
import json
import os
import re
import signal
import stat
import subprocess
import sys
import types
import urllib.parse
import warnings
import weakref
from html.parser import HTMLParser
from pathlib import Path

import pytest
from conftest import SECTION4, start_at_mark
from markdown_it import MarkdownIt

from actions_cli import commands
from actions_cli.report import figures, writer

INJECTION = "[click](javascript:alert(3)) ![t](http://evil.example/track.png)"
TEMP_MARK = ".actions-"


# -- helpers -----------------------------------------------------------------------------
def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` (hidden ones too) → its bytes."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def temporaries(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if TEMP_MARK in p.name and p.name.endswith(".tmp")]


def section4(title: str, name: str = "Section 4 example") -> str:
    return SECTION4.replace("{title: Section 4}", f"{{title: {title}}}").replace("Section 4 example", name)


def assert_clean_failure(result, code: int, fragments: list[str]) -> None:
    assert result.exit_code == code, result.output
    assert "Traceback" not in result.output
    for fragment in fragments:
        assert fragment in result.stderr, f"{fragment!r} not in {result.stderr!r}"


@pytest.fixture
def two_runs(tmp_path, cli, case_file):
    """A first run of a.yaml and b.yaml into out/, then both inputs changed (so a second run
    would change every report): returns (out, files, snapshot of the first run)."""
    a = case_file(section4("A v1"), "a.yaml")
    b = case_file(section4("B v1"), "b.yaml")
    out = tmp_path / "out"
    assert cli("impact", a, b, "-o", out).exit_code == 0
    before = snapshot(out)
    a.write_text(section4("A v2"))
    b.write_text(section4("B v2"))
    return out, (a, b), before


# -- all or nothing ----------------------------------------------------------------------
def test_last_target_a_folder_leaves_every_earlier_report_byte_identical(two_runs, cli, monkeypatch):
    out, files, before = two_runs
    (out / "b.html").unlink()
    (out / "b.html").mkdir()
    del before["b.html"]
    result = cli("impact", *files, "-o", out)  # refused before anything is computed
    assert_clean_failure(result, 2, [f"cannot write {out / 'b.html'}: it is a folder, not a regular file"])
    assert snapshot(out) == before
    (out / "b.html").rmdir()
    commit = writer.Transaction.commit

    def folder_meanwhile(tx):  # a folder put in the way while the run computed
        (out / "b.html").mkdir()
        return commit(tx)

    monkeypatch.setattr(writer.Transaction, "commit", folder_meanwhile)
    result = cli("impact", *files, "-o", out)
    assert_clean_failure(result, 1, [f"cannot write {out / 'b.html'}: a folder of that name is in the way"])
    assert snapshot(out) == before
    assert not temporaries(out)


def test_rename_failing_late_puts_back_what_was_already_renamed(two_runs, cli, monkeypatch):
    out, files, before = two_runs
    real_replace = os.replace

    def replace(src, dst, *args, **kwargs):
        if Path(dst).name == "b.html" and TEMP_MARK in Path(src).name:
            raise OSError(errno.EIO, "Input/output error")
        return real_replace(src, dst, *args, **kwargs)

    monkeypatch.setattr(os, "replace", replace)
    result = cli("impact", *files, "-o", out)
    monkeypatch.undo()
    assert_clean_failure(result, 1, [f"cannot write {out / 'b.html'}: input/output error"])
    assert snapshot(out) == before  # a.md, a.html, the SVGs and b.md were renamed, then put back
    assert not temporaries(out)


def test_disk_full_while_writing_changes_nothing(two_runs, cli, monkeypatch):
    out, files, before = two_runs
    real_write = writer._write

    def write(fd, text):
        if text.startswith("<!DOCTYPE html>") and "B v2" in text:
            os.close(fd)
            raise OSError(errno.ENOSPC, "No space left on device")
        real_write(fd, text)

    monkeypatch.setattr(writer, "_write", write)
    result = cli("impact", *files, "-o", out)
    assert_clean_failure(result, 1, [f"cannot write {out / 'b.html'}: disk full"])
    assert snapshot(out) == before
    assert not temporaries(out)


def test_failed_calculation_leaves_no_new_folder(tmp_path, cli, case_file, monkeypatch):
    module = commands.load("impact")
    monkeypatch.setattr(module, "build", _refuse)
    out = tmp_path / "new" / "out"
    result = cli("impact", case_file(SECTION4), "-o", out)
    assert_clean_failure(result, 1, ["calculation failed"])
    assert not (tmp_path / "new").exists()


def _refuse(case):
    from actions_cli.errors import CalculationError

    raise CalculationError("refused for the test")


# -- the output folder -------------------------------------------------------------------
@pytest.mark.parametrize("kind", ["existing file", "under a file", "/dev/null"])
def test_unusable_output_folder_exits_2(tmp_path, cli, case_file, kind):
    a_file = tmp_path / "a-file"
    a_file.write_text("keep me")
    out = {"existing file": a_file, "under a file": a_file / "reports", "/dev/null": Path(os.devnull)}[kind]
    result = cli("impact", case_file(SECTION4), "-o", out)
    assert_clean_failure(result, 2, [f"cannot write to {out}"])
    assert a_file.read_text() == "keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a-file", "case.yaml"]


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root writes into read-only folders")
def test_read_only_folder_exits_2(tmp_path, cli, case_file):
    out = tmp_path / "ro"
    out.mkdir()
    out.chmod(0o555)
    try:
        result = cli("impact", case_file(SECTION4), "-o", out)
    finally:
        out.chmod(0o755)
    assert_clean_failure(result, 2, [f"cannot write to {out}: permission denied"])
    assert not any(out.iterdir())


def test_read_only_file_system_exits_2(tmp_path, cli, case_file, monkeypatch):
    def mkstemp(*args, **kwargs):
        raise OSError(errno.EROFS, "Read-only file system")

    monkeypatch.setattr(writer.tempfile, "mkstemp", mkstemp)
    out = tmp_path / "mnt"
    out.mkdir()
    result = cli("impact", case_file(SECTION4), "-o", out)
    assert_clean_failure(result, 2, [f"cannot write to {out}: read-only file system"])
    assert not any(out.iterdir())


def test_output_folder_is_checked_before_computing(tmp_path, cli, case_file, monkeypatch):
    module = commands.load("impact")
    monkeypatch.setattr(module, "build", _refuse)
    result = cli("impact", case_file(SECTION4), "-o", os.devnull)
    assert_clean_failure(result, 2, ["cannot write to"])  # not the calculation failure


# -- permissions -------------------------------------------------------------------------
@pytest.mark.skipif(os.name != "posix", reason="POSIX permissions")
def test_reports_honour_the_umask(tmp_path, cli, case_file):
    path = case_file(SECTION4, "s4.yaml")
    out = tmp_path / "r"
    old = os.umask(0o027)
    try:
        assert cli("impact", path, "-o", out).exit_code == 0
        files = [p for p in out.rglob("*") if p.is_file()]
        assert {p.suffix for p in files} == {".md", ".html", ".svg"}
        assert {stat.S_IMODE(p.stat().st_mode) for p in files} == {0o640}
        assert stat.S_IMODE((out / "s4_figures").stat().st_mode) == 0o750
        os.umask(0o022)
        assert cli("impact", path, "-o", out).exit_code == 0  # a rerun writes 0644, not 0600
        assert {stat.S_IMODE(p.stat().st_mode) for p in files} == {0o644}
    finally:
        os.umask(old)


# -- symlinks ----------------------------------------------------------------------------
def test_figures_folder_symlinked_elsewhere_is_refused(tmp_path, cli, case_file):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    out = tmp_path / "r"
    out.mkdir()
    (out / "s4_figures").symlink_to(elsewhere, target_is_directory=True)
    result = cli("impact", case_file(SECTION4, "s4.yaml"), "-o", out)
    assert_clean_failure(result, 2, ["symbolic link", str(out / "s4_figures")])
    assert not any(elsewhere.iterdir())
    assert [p.name for p in out.iterdir()] == ["s4_figures"]


def test_report_symlinked_elsewhere_is_refused(tmp_path, cli, case_file):
    victim = tmp_path / "victim.txt"
    victim.write_text("do not overwrite")
    out = tmp_path / "r"
    out.mkdir()
    (out / "s4.md").symlink_to(victim)
    result = cli("impact", case_file(SECTION4, "s4.yaml"), "-o", out)
    assert_clean_failure(result, 2, ["symbolic link", str(out / "s4.md")])
    assert victim.read_text() == "do not overwrite"
    assert [p.name for p in out.iterdir()] == ["s4.md"]


def test_figure_file_symlinked_elsewhere_is_refused(tmp_path, cli, case_file):
    path = case_file(SECTION4, "s4.yaml")
    out = tmp_path / "r"
    assert cli("impact", path, "-o", out).exit_code == 0
    svg = next((out / "s4_figures").glob("*.svg"))
    victim = tmp_path / "victim.svg"
    victim.write_text("do not overwrite")
    svg.unlink()
    svg.symlink_to(victim)
    before = snapshot(out)
    path.write_text(section4("changed"))
    result = cli("impact", path, "-o", out)
    assert_clean_failure(result, 2, ["symbolic link", str(svg)])
    assert victim.read_text() == "do not overwrite"
    assert snapshot(out) == before and svg.is_symlink()
    assert not temporaries(out)


# -- stale temporaries -------------------------------------------------------------------
def _dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def test_stale_temporaries_of_dead_runs_are_removed(tmp_path, cli, case_file):
    out = tmp_path / "r"
    (out / "s4_figures").mkdir(parents=True)
    dead, alive = _dead_pid(), os.getppid()
    stale = [out / f".s4.md.actions-{dead}-abcd1234.tmp", out / "s4_figures" / f".x.svg.actions-{dead}-zz_99xyz.tmp"]
    kept = [
        out / f".s4.html.actions-{alive}-abcd1234.tmp",  # a run still going (a parallel run)
        out / ".s4.md.abcd1234.tmp",  # not this tool's pattern
        out / "notes.tmp",
    ]
    for p in stale + kept:
        p.write_text("x")
    assert cli("impact", case_file(SECTION4, "s4.yaml"), "-o", out).exit_code == 0
    assert not any(p.exists() for p in stale)
    assert all(p.exists() for p in kept)


# -- signals (real processes) ------------------------------------------------------------
SWEEP_CASE = """\
  - name: sweep {i}
    projectile: {{mass: 10 kg, velocity: 10 m/s, restitution: 1.0, stiffness: 25 kN/m}}
    target: {{mass: 100 kg, period: 0.28 s, damping: 0.5 %}}
    sweep:
      target_period: {{from: 0.02 s, to: 1.0 s, count: 40, spacing: log}}
      projectile_period: [0.05 s, 0.1257 s, 0.3 s]
"""
AFTER_FIRST_TEMPORARY = """
from actions_cli.report import writer
add = writer.Transaction.add
def add_then_wait(tx, rel, text):
    add(tx, rel, text)
    mark_then_wait()
writer.Transaction.add = add_then_wait
"""


@pytest.fixture
def slow_run(tmp_path, cli, case_file):
    """A report of fast.yaml already in out/, then a run of (changed) fast.yaml and b.yaml
    started as a real process and held just after it wrote its first temporary (it says so on
    a pipe, :func:`conftest.start_at_mark`). Yields (process, out, snapshot before)."""
    fast = case_file(section4("fast v1"), "fast.yaml")
    other = case_file(section4("other"), "b.yaml")
    out = tmp_path / "out"
    assert cli("impact", fast, "-o", out).exit_code == 0
    before = snapshot(out)
    fast.write_text(section4("fast v2"))
    proc = start_at_mark(AFTER_FIRST_TEMPORARY, "impact", fast, other, "-o", out)
    try:
        assert temporaries(out), "the run wrote no temporaries"
        yield proc, out, before
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.communicate()


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_signal_mid_run_cleans_up(slow_run, sig, code):
    proc, out, before = slow_run
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == code, stderr
    assert stdout == "" and stderr == ""  # no traceback, no "Exception ignored"
    assert snapshot(out) == before
    assert not temporaries(out)


def test_sigkill_leaves_temporaries_that_the_next_run_removes(slow_run, cli):
    proc, out, before = slow_run
    proc.kill()
    proc.communicate(timeout=60)
    left = temporaries(out)
    assert left and snapshot(out) != before  # what SIGKILL leaves behind
    assert cli("impact", out.parent / "fast.yaml", "-o", out).exit_code == 0
    assert not temporaries(out)


def test_interrupt_after_the_run_prints_nothing(tmp_path, case_file):
    """SIGINT arriving as the interpreter shuts down (here from an atexit hook, which runs
    after the command has returned) must print nothing and keep the exit code."""
    path = case_file(SECTION4, "s4.yaml")
    script = (
        "import atexit, os, signal, sys\n"
        "from actions_cli.cli import main\n"
        "atexit.register(lambda: os.kill(os.getpid(), signal.SIGINT))\n"
        f"sys.argv = ['actions', 'impact', {str(path)!r}, '-o', {str(tmp_path / 'r')!r}, '-q']\n"
        "main()\n"
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    assert (tmp_path / "r" / "s4.md").exists()


def test_interrupt_swallowed_by_a_callback_still_stops_the_run(tmp_path, cli, case_file, monkeypatch):
    """Python cannot propagate KeyboardInterrupt out of a weakref callback (it would print
    "Exception ignored" and carry on): the run stops at the next checkpoint instead."""
    module = commands.load("impact")
    build = module.build

    def interrupted(case):
        sheet = build(case)

        def callback(ref):
            raise KeyboardInterrupt

        target = type("Target", (), {})()
        ref = weakref.ref(target, callback)  # noqa: F841 - kept alive until the target dies
        del target
        return sheet

    monkeypatch.setattr(module, "build", interrupted)
    result = cli("impact", case_file(SECTION4), "-o", tmp_path / "r")
    assert result.exit_code == 130
    assert result.stderr == ""
    assert not (tmp_path / "r").exists()


# -- warnings and non-finite values ------------------------------------------------------
def test_numpy_warnings_become_sheet_warnings_not_stderr(tmp_path, case_file):
    path = case_file(SECTION4, "s4.yaml")
    script = (
        "import sys, numpy as np\n"
        "from actions_cli import commands\n"
        "from actions_cli.cli import main\n"
        "m = commands.load('impact'); build = m.build\n"
        "def noisy(case):\n"
        "    np.float64(1e308) * np.float64(10)\n"  # RuntimeWarning: overflow
        "    sheet = build(case)\n"
        "    fig = sheet.figures[0]\n"
        "    def draw(render=fig.render):\n"
        "        np.log(np.zeros(1))\n"  # RuntimeWarning: divide by zero, while drawing
        "        return render()\n"
        "    sheet.figures[0] = type(fig)(fig.name, fig.caption, draw, fig.kind)\n"
        "    return sheet\n"
        "m.build = noisy\n"
        f"sys.argv = ['actions', 'impact', {str(path)!r}, '-o', {str(tmp_path / 'r')!r}, '--json']\n"
        "main()\n"
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "Warning" not in proc.stderr and "overflow" not in proc.stderr
    found = json.loads(proc.stdout)["cases"][0]["warnings"]
    assert any("case 'Section 4 example'" in w and "overflow" in w for w in found), found
    assert any("figure 'action-diagram'" in w and "divide by zero" in w for w in found), found
    md = (tmp_path / "r" / "s4.md").read_text()
    assert "overflow encountered" in md and "divide by zero" in md


def test_non_finite_result_fails_the_case(tmp_path, cli, case_file, monkeypatch):
    module = commands.load("impact")
    build = module.build

    def infinite(case):
        sheet = build(case)
        sheet.result("reaction_force", "Design reaction force", float("inf"), "N")
        return sheet

    monkeypatch.setattr(module, "build", infinite)
    result = cli("impact", case_file(SECTION4), "-o", tmp_path / "r", "--json")
    assert_clean_failure(result, 1, ["case 'Section 4 example'", "result 'reaction_force' is inf kN"])
    assert result.stdout == "" and not (tmp_path / "r").exists()


def test_extreme_inputs_never_crash(tmp_path, cli, case_file):
    """`1e308 kg` (infinite velocity) and a period so long that the figure's axis overflows
    although every result is finite: a clear message, no traceback, no report."""
    for text in (
        SECTION4.replace("mass: 10 kg", "mass: 1e308 kg"),
        SECTION4.replace("period: 0.28 s", "period: 5e305 s"),
    ):
        result = cli("impact", case_file(text), "-o", tmp_path / "r")
        assert result.exit_code in (1, 2), result.output  # 2 if the input is refused as out of range
        assert "Traceback" not in result.output and "internal error" not in result.stderr
        assert not (tmp_path / "r").exists()


def test_axis_guard_names_the_axis():
    with pytest.raises(figures.FigureRangeError, match="horizontal axis would run from 0 to inf"):
        figures.impact_action_diagram(
            figures.ActionDiagramData(V=2.0, T=1e306, Tm=None, M=100.0, design=(1e306, 1.0), hard=(1e306, 1.0))
        )
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a finite figure draws without a warning
        diagram = figures.ActionDiagramData(V=2.0, T=1.0, Tm=None, M=100.0, design=(0.3, 13.0), hard=(0.3, 13.0))
        assert figures.impact_action_diagram(diagram)


# -- progress ----------------------------------------------------------------------------
def _three_cases() -> str:
    return SECTION4 + "".join(
        f"  - name: case {i}\n    projectile: {{mass: 5 kg, velocity: 10 m/s, restitution: 0}}\n"
        "    target: {mass: 100 kg, period: 0.28 s}\n"
        for i in range(2)
    )


def test_progress_per_case_on_a_terminal_only(tmp_path, cli, case_file, monkeypatch):
    path = case_file(_three_cases())
    plain = cli("impact", path, "-o", tmp_path / "a", "--json")
    assert "computing" not in plain.stderr  # stderr is not a terminal
    monkeypatch.setenv("TTY_COMPATIBLE", "1")  # rich: treat stderr as a terminal
    shown = cli("impact", path, "-o", tmp_path / "b", "--json")
    assert shown.exit_code == 0
    assert "computing" in shown.stderr and "3/3" in shown.stderr
    assert len(json.loads(shown.stdout)["cases"]) == 3  # stdout is still JSON only
    quiet = cli("impact", path, "-o", tmp_path / "c", "--quiet")
    assert quiet.exit_code == 0 and quiet.stderr == "" and quiet.stdout == ""


# -- escaping ----------------------------------------------------------------------------
class _Tags(HTMLParser):
    """Every start tag with its attributes."""

    def __init__(self, text: str):
        super().__init__()
        self.tags: list[tuple[str, dict[str, str | None]]] = []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))


def _no_live_markup(html_text: str) -> None:
    for tag, attrs in _Tags(html_text).tags:
        assert not any(k.startswith("on") for k in attrs), (tag, attrs)
        for key in ("href", "src"):
            value = (attrs.get(key) or "").lower()
            assert "javascript:" not in value and "evil.example" not in value, (tag, attrs)


def _markdown_tokens(md: str):
    tokens = MarkdownIt("commonmark").enable("table").parse(md)
    return [child for t in tokens for child in (t.children or [])]


def _md_links(md: str) -> list[str]:
    return [c.attrs.get("href") or c.attrs.get("src") for c in _markdown_tokens(md) if c.type in ("link_open", "image")]


def test_markdown_injection_in_user_strings_is_inert(tmp_path, cli, case_file):
    text = SECTION4.replace("{title: Section 4}", f"{{title: '{INJECTION}', engineer: '*x* `y` | $z$ <b>'}}")
    text = text.replace("name: Section 4 example", f"name: '{INJECTION}'")
    out = tmp_path / "r"
    assert cli("impact", case_file(text, "s4.yaml"), "-o", out).exit_code == 0
    md = (out / "s4.md").read_text()
    assert not re.search(r"(?<!\\)\]\((javascript|http)", md) and "![t](" not in md
    assert r"\[click\](javascript:alert(3)) !\[t\](http\://evil.example/track.png)" in md
    assert r"\*x\* \`y\` \| \$z\$ &lt;b&gt;" in md
    links = _md_links(md)
    assert links and all(link.startswith("s4_figures/") for link in links)  # only the figure
    rendered = MarkdownIt("commonmark").enable("table").render(md)
    _no_live_markup(rendered)
    assert "<em>x</em>" not in rendered and "<b>" not in rendered
    html = (out / "s4.html").read_text()
    _no_live_markup(html)
    assert "<b>" not in html and "&lt;b&gt;" in html


@pytest.mark.parametrize("stem", ["<img src=x onerror=alert(9)>", "my case file", "a`b (1)"])
def test_file_names_in_markdown_links_and_code(tmp_path, cli, case_file, stem):
    path = case_file(SECTION4, f"{stem}.yaml")
    out = tmp_path / "r"
    assert cli("impact", path, "-o", out).exit_code == 0
    md = (out / f"{stem}.md").read_text()
    links = _md_links(md)
    assert len(links) == 2  # the action diagram and the time history
    for src in links:
        assert src == urllib.parse.quote(src, safe="/%")  # percent-encoded: nothing to interpret
        assert (out / urllib.parse.unquote(src)).is_file()  # and it is the figure
    codes = [c.content for c in _markdown_tokens(md) if c.type == "code_inline"]
    assert str(path) in codes  # the file name shown whole, backticks and all
    rendered = MarkdownIt("commonmark").render(md)
    _no_live_markup(rendered)
    assert "<img src=x" not in rendered
    _no_live_markup((out / f"{stem}.html").read_text())


def test_data_file_link_in_html_is_percent_encoded(tmp_path, cli, case_file):
    text = "command: impact\ncases:\n" + SWEEP_CASE.format(i=1).replace("count: 40", "count: 4")
    out = tmp_path / "r"
    assert cli("impact", case_file(text, "my sweep.yaml"), "-o", out).exit_code == 0
    hrefs = [a["href"] for tag, a in _Tags((out / "my sweep.html").read_text()).tags if tag == "a"]
    assert hrefs and all(h.startswith("my%20sweep_figures/") and h.endswith(".csv") for h in hrefs)
    assert all((out / urllib.parse.unquote(h)).is_file() for h in hrefs)
    md_links = _md_links((out / "my sweep.md").read_text())
    assert md_links and all(link.startswith("my%20sweep_figures/") for link in md_links)


def test_custom_code_load_text_is_escaped(tmp_path, cli, case_file):
    text = f"""\
command: pier-collision
cases:
  - name: pier
    vehicle: {{mass: 30 t, speed: 90 km/h, stiffness: 300 kN/m}}
    pier: {{mass: 20 t, stiffness: 100 MN/m}}
    code_loads:
      - name: '{INJECTION}'
        force: 1000 kN
        height: 1.2 m
        reference: '<script>alert(1)</script> [x](javascript:y)'
"""
    out = tmp_path / "r"
    result = cli("pier-collision", case_file(text, "p.yaml"), "-o", out)
    assert result.exit_code == 0, result.output
    md = (out / "p.md").read_text()
    assert INJECTION not in md and "<script>" not in md
    assert all(link.startswith("p_figures/") for link in _md_links(md))
    _no_live_markup(MarkdownIt("commonmark").enable("table").render(md))
    html = (out / "p.html").read_text()
    assert "<script>" not in html
    _no_live_markup(html)


def test_md_text_leaves_ordinary_text_alone():
    from actions_cli.report.render import md_code, md_text

    assert md_text("4.080 kN") == "4.080 kN" and md_text("-3.2 kN") == "-3.2 kN"
    assert md_text("- item") == r"\- item" and md_text("1. item") == r"1\. item"
    assert md_text("see www.example.com") == r"see www\.example.com"
    assert md_code("a.yaml") == "`a.yaml`" and md_code("a`b") == "``a`b``" and md_code("`x") == "`` `x ``"


def test_a_figure_beyond_its_axis_range_is_a_calculation_failure(tmp_path, cli, case_file, monkeypatch):
    """A figure that cannot be drawn because of the inputs fails the run (exit 1) naming the
    figure's axis; any other exception would be an internal error."""
    from actions_cli.report.figures import impact as impact_figures
    from actions_cli.report.figures import style

    def too_large(data):
        axes = types.SimpleNamespace(set_xlim=lambda *a: None, set_ylim=lambda *a: None)
        style.set_limits(axes, x=(0.0, float("inf")))

    monkeypatch.setattr(impact_figures, "time_history_figure", too_large)
    out = tmp_path / "r"
    result = cli("impact", case_file(SECTION4), "-o", out)
    assert result.exit_code == 1, result.output
    assert "calculation failed" in result.stderr and "horizontal axis" in result.stderr
    assert "internal error" not in result.stderr and "Traceback" not in result.output
    assert not out.exists() or not list(out.rglob("*.md"))
