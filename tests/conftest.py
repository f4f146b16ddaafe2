"""Shared fixtures: the CLI runner, case-file writing, the examples folder."""

from __future__ import annotations

import atexit
import functools
import os
import shutil
import tempfile
import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from actions_cli.cli import BLAS_THREADS, app  # imports no numpy


def _session_cache() -> None:
    """One fresh user cache (``XDG_CACHE_HOME``) for the whole run, shared by its processes
    (pytest-xdist's workers inherit it, as do the CLI processes the tests start): what a test
    run computes does not depend on what an earlier run, or the user, left in the cache, and
    nothing is written into the user's. Made by the first process, removed when it ends."""
    if os.environ.get("ACTIONS_CLI_TEST_CACHE"):
        return  # a worker: its controller made it
    folder = tempfile.mkdtemp(prefix="actions-cli-test-cache-")
    os.environ["ACTIONS_CLI_TEST_CACHE"] = os.environ["XDG_CACHE_HOME"] = folder
    atexit.register(shutil.rmtree, folder, ignore_errors=True)


_session_cache()

for _name in BLAS_THREADS:  # as the console entry point does, before numpy is first imported (in
    os.environ.setdefault(_name, "1")  # these processes and in the processes the tests start)

from actions_cli import sheet as _sheet  # noqa: E402  (imports numpy)

# every step a command records with the value its solve() computed is checked against a fresh
# evaluation of the step's formula on the arguments the step shows
_sheet.CHECK_STEPS = True

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"


def pytest_collection_modifyitems(items):
    """The test files holding a test marked ``slow`` run first, the longest first (by the largest
    ``slow(seconds=…)`` in the file, 5 s by default; in collection order otherwise), so that
    pytest-xdist (``--dist loadscope`` hands out a file at a time) starts the longest files while
    the others fill in around them, and no worker is left with a long file at the end."""
    seconds: dict[str, float] = {}
    for item in items:
        mark = item.get_closest_marker("slow")
        if mark is not None:
            name = item.module.__name__
            seconds[name] = max(seconds.get(name, 0.0), mark.kwargs.get("seconds", 5.0))
    items.sort(key=lambda item: -seconds.get(item.module.__name__, 0.0))  # stable: the order within kept


# --------------------------------------------------------------------------- case builders
# One set of helpers for every test file: a case file's text, written, run by the CLI or built in
# process, or its validation problems. The fixtures below wrap them.


def invoke(*args):
    """`actions ARGS...` in-process (exceptions are not caught): click's Result (stdout,
    stderr, exit_code)."""
    return CliRunner().invoke(app, [str(a) for a in args], catch_exceptions=False)


def one_case(command: str, body: str, name: str = "c", head: str = "") -> str:
    """The text of a one-case file for ``command``: ``body`` holds the case's fields (YAML at
    case level, dedented here), ``head`` the file-level lines after ``command:`` (project:, ...)."""
    lines = "\n".join("    " + line for line in textwrap.dedent(body).strip().splitlines())
    return f"command: {command}\n{head}cases:\n  - name: {name}\n{lines}\n"


def write_case(folder: Path, text: str, name: str = "case.yaml") -> Path:
    """YAML text (dedented) written to ``folder/name``; its path."""
    path = folder / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def json_of(command: str, path: Path, *args: str) -> dict:
    """The first case's JSON of `actions COMMAND PATH --json --format none` (which must succeed)."""
    import json

    result = invoke(command, path, "--json", "--format", "none", *args)
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)["cases"][0]


def loaded_text(text: str, command: str | None = None, name: str = "case.yaml"):
    """A case file's text (dedented) read and validated in process, as from a file ``name``."""
    from actions_cli import runner

    return runner.load_file(Path(name), command, source=textwrap.dedent(text).encode("utf-8"))


def sheets_of(case: str | Path, command: str | None = None) -> list:
    """The computed sheets of a case file (a path) or of a case file's text, built in process."""
    from actions_cli import runner

    loaded = runner.load_file(case, command) if isinstance(case, Path) else loaded_text(case, command)
    return runner.compute(loaded)


def problems_of(text: str, command: str | None = None) -> list[str]:
    """The validation problems of a case file's text (it must be refused), one string each."""
    from actions_cli.errors import InputError

    with pytest.raises(InputError) as caught:
        loaded_text(text, command)
    return [str(p) for p in caught.value.problems]


@pytest.fixture
def cli():
    """Invoke `actions ...` in-process (:func:`invoke`)."""
    return invoke


@pytest.fixture
def drawn_afresh(monkeypatch):
    """Every figure drawn, none read from the figure cache: for the tests that two drawings of
    the same figure give the same bytes (the cache would give the first drawing's bytes back)."""
    from actions_cli.report.figures import cache as figure_cache

    monkeypatch.setenv(figure_cache.SWITCH, "off")


@pytest.fixture
def case_file(tmp_path):
    """Write YAML text (dedented) to a file in tmp_path and return its path (:func:`write_case`)."""
    return functools.partial(write_case, tmp_path)


@pytest.fixture
def case_json(case_file):
    """Run ``actions COMMAND`` on YAML text (``--json --format none``); return the first case's JSON."""

    def run(command: str, text: str) -> dict:
        return json_of(command, case_file(text, "case.yaml"))

    return run


@pytest.fixture
def seismic_json(case_json):
    """:func:`case_json` for `actions seismic`."""
    return functools.partial(case_json, "seismic")


EXAMPLE_FILES = sorted(p for p in EXAMPLES.rglob("*.yaml") if p.name != "package.yaml")  # package.yaml: a cover
"""Every example case file (the package's cover, examples/package.yaml, is not one)."""

_COMPUTED: dict[Path, tuple] = {}


def computed(path: Path) -> tuple:
    """(the loaded file, its computed sheets) of a case file, computed once in this test process and
    shared by every test that reads them (they must not change them)."""
    path = Path(path).resolve()
    if path not in _COMPUTED:
        from actions_cli import runner

        loaded = runner.load_file(path, None)
        _COMPUTED[path] = (loaded, runner.compute(loaded))
    return _COMPUTED[path]


_RENDERED: dict[tuple, dict] = {}


def rendered(path: Path, formats: tuple[str, ...] = ("md", "html")) -> dict:
    """The report files of a case file (relative path → text; figures too), rendered once in this
    test process from :func:`computed`, as the CLI renders them before writing."""
    key = (Path(path).resolve(), formats)
    if key not in _RENDERED:
        from actions_cli import runner

        loaded, sheets = computed(path)
        _RENDERED[key] = runner.render(loaded, sheets, formats)
    return _RENDERED[key]


@pytest.fixture(scope="session")
def examples_check():
    """`actions check examples --jobs 1`, run once in this test process: click's Result."""
    return CliRunner().invoke(app, ["check", str(EXAMPLES), "--jobs", "1"], catch_exceptions=False)


SECTION4 = """\
command: impact
project: {title: Section 4}
cases:
  - name: Section 4 example
    projectile: {mass: 10 kg, velocity: 10 m/s, restitution: 1.0}
    target: {mass: 100 kg, period: 0.28 s, damping: 0.5 %}
"""


def pdf_page_texts(data: bytes) -> list[str]:
    """Every page's text, by PDFium (pypdfium2; pypdf took 17 s for the 300 pages, PDFium under 1 s):
    lines end in "\n", and a word hyphenated at a line break is joined."""
    import pypdfium2

    doc = pypdfium2.PdfDocument(data)
    try:
        texts = [doc[i].get_textpage().get_text_bounded() for i in range(len(doc))]
    finally:
        doc.close()
    return [t.replace("\r\n", "\n").replace("\x02", "") for t in texts]


def assert_rejected(result, path: Path, out: Path, fragments: list[str]) -> None:
    """Bad input: exit 2, a message naming the file and every fragment, no traceback, no files."""
    assert result.exit_code == 2, result.output
    err = result.stderr
    assert "Traceback" not in result.output and "Traceback" not in err
    assert str(path) in err, err
    for fragment in fragments:
        assert fragment in err, f"{fragment!r} not in {err!r}"
    assert not out.exists() or not any(out.rglob("*")), "no report files on bad input"


MARK_SCRIPT = """\
import os, signal, sys, time
MARK = int(sys.argv[1])
# Ctrl-C as at a terminal: a shell starts a background job (`pytest … &`, a CI script's) with
# SIGINT ignored, and Python keeps an inherited "ignore", so the run would never see the test's.
signal.signal(signal.SIGINT, signal.default_int_handler)


def mark_then_wait():
    \"\"\"Tell the test the run got here (on its pipe; a second worker may find it closed),
    then wait to be signalled.\"\"\"
    try:
        os.write(MARK, b"here\\n")
    except OSError:
        pass
    time.sleep(600)


{patch}
from actions_cli.cli import main
sys.argv = ["actions", *sys.argv[2:]]
main()
"""


def start_at_mark(patch: str, *args):
    """Start `actions ARGS...` in a real process with ``patch`` (Python source run first, which
    may call ``mark_then_wait()`` where the test is to signal the run) and return the
    subprocess.Popen once it has reached that point: no sleeping, no polling, whatever the machine's load."""
    import os
    import select
    import subprocess
    import sys

    read, write = os.pipe()
    script = MARK_SCRIPT.format(patch=patch)
    cmd = [sys.executable, "-c", script, str(write), *map(str, args)]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, pass_fds=(write,), start_new_session=True
    )
    os.close(write)
    try:
        ready, _, _ = select.select([read], [], [], 300)
        got = os.read(read, 5) if ready else b""
    finally:
        os.close(read)
    if got != b"here\n":
        proc.kill()
        _, err = proc.communicate()
        raise AssertionError(f"the run did not reach the mark (exit {proc.returncode}): {err[-2000:]}")
    return proc
