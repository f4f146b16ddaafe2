"""`actions check`: re-run case files and compare their results with their `expect:` blocks."""

from __future__ import annotations

from contextlib import nullcontext
from dataclasses import dataclass, field
from pathlib import Path

from actions_cli import expect, runner
from actions_cli.discovery import discover
from actions_cli.errors import CalculationError, InputError, Problem


@dataclass(frozen=True)
class Outcome:
    """One expectation checked."""

    file: str
    case: str
    key: str
    expected: str
    got: str
    ok: bool


def _text(e: expect.Expected | list[expect.Expected]) -> str:
    return "; ".join(x.text for x in e) if isinstance(e, list) else e.text


def check_file(loaded: runner.LoadedFile) -> list[Outcome]:
    """Compute a file's cases and compare each expectation."""
    return outcomes(loaded, runner.compute(loaded))


def outcomes(loaded: runner.LoadedFile, sheets: list) -> list[Outcome]:
    """Each expectation of a file compared with its computed sheets."""
    out = []
    for i, sheet in enumerate(sheets):
        for key, exp in loaded.expectations[i].items():
            result = sheet.results.get(key)
            ok, got = expect.compare(exp, result.value if result else None)
            out.append(Outcome(str(loaded.path), sheet.name, key, _text(exp), got, ok))
    return out


@dataclass
class FileCheck:
    """The check of one file (the work of one batch job, pickled back from a worker)."""

    file: str
    outcomes: list[Outcome] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)
    failure: str | None = None
    without_expect: bool = False
    cases_without_expect: list[str] = field(default_factory=list)

    @property
    def failed(self) -> bool:
        """Invalid, a calculation failed, or an expectation not met (an empty file aside)."""
        return bool(self.problems) or self.failure is not None or any(not o.ok for o in self.outcomes)


def check_one(path: Path) -> FileCheck:
    """Load, compute and compare one case file; its problems or failure are kept, not raised."""
    result = FileCheck(str(path))
    try:
        loaded = runner.load_file(path, None)
        result.outcomes = check_file(loaded)
        if not any(loaded.expectations.values()):
            result.without_expect = True
        else:
            result.cases_without_expect = [f"{path}: {c.name}" for c in loaded.data.cases if not c.expect]
    except InputError as exc:
        result.problems = list(exc.problems)
    except CalculationError as exc:
        result.failure = str(exc)
    return result


@dataclass
class Report:
    outcomes: list[Outcome]
    problems: list[Problem]
    failures: list[str]
    files: int
    cases_without_expect: list[str]
    files_without_expect: list[str] = field(default_factory=list)
    allow_empty: bool = False
    checks: list[FileCheck] = field(default_factory=list)

    @property
    def failed(self) -> bool:
        """An expectation not met, a calculation failed, or a file without expectations."""
        empty = bool(self.files_without_expect) and not self.allow_empty
        return bool(self.failures) or empty or any(not o.ok for o in self.outcomes)


def run(paths: list[Path], allow_empty: bool = False, jobs: int = 1, progress=None) -> Report:
    """Check every case file found under ``paths`` (on ``jobs`` worker processes; the report
    is the same whatever their number).

    A bad file is reported and the others are still checked. A file whose cases have no
    ``expect:`` block at all fails the check (deleting a block must not pass CI) unless
    ``allow_empty``. ``progress(file_names, cases)``, as for the runner (cases counted as
    files here: a file is read in its worker).
    """
    from actions_cli import batch

    files, missing = discover(paths)
    report = Report([], list(missing), [], len(files), [], allow_empty=allow_empty)
    bar = progress([str(f) for f in files], len(files)) if progress else nullcontext(lambda n: None)
    with batch.ordered(check_one, files, jobs) as checks, bar as advance:
        for result in checks:
            report.checks.append(result)
            report.outcomes.extend(result.outcomes)
            report.problems.extend(result.problems)
            if result.failure is not None:
                report.failures.append(result.failure)
            if result.without_expect:
                report.files_without_expect.append(result.file)
            report.cases_without_expect.extend(result.cases_without_expect)
            advance(1)
    return report
