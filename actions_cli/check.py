"""`actions check`: re-run case files and compare their results with their `expect:` blocks."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from actions_cli import expect, runner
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


def discover(paths: list[Path]) -> list[Path]:
    """Case files under the given paths (*.yaml, *.yml), sorted, each once."""
    found: list[Path] = []
    problems = []
    for p in paths:
        if p.is_dir():
            found.extend(sorted(q for q in p.rglob("*") if q.suffix in (".yaml", ".yml") and q.is_file()))
        elif p.is_file():
            found.append(p)
        else:
            problems.append(Problem(str(p), None, "", "no such file or folder"))
    if problems:
        raise InputError(problems)
    unique = list(dict.fromkeys(found))
    if not unique:
        raise InputError([Problem(", ".join(map(str, paths)), None, "", "no case files (*.yaml, *.yml) found")])
    return unique


def _text(e: expect.Expected | list[expect.Expected]) -> str:
    return "; ".join(x.text for x in e) if isinstance(e, list) else e.text


def check_file(loaded: runner.LoadedFile) -> list[Outcome]:
    """Compute a file's cases and compare each expectation."""
    sheets = runner.compute(loaded)
    out = []
    for i, sheet in enumerate(sheets):
        for key, exp in loaded.expectations[i].items():
            result = sheet.results.get(key)
            ok, got = expect.compare(exp, result.value if result else None)
            out.append(Outcome(str(loaded.path), sheet.name, key, _text(exp), got, ok))
    return out


@dataclass
class Report:
    outcomes: list[Outcome]
    problems: list[Problem]
    failures: list[str]
    files: int
    cases_without_expect: list[str]


def run(paths: list[Path]) -> Report:
    """Check every case file found under ``paths`` (bad files are reported, not fatal)."""
    files = discover(paths)
    report = Report([], [], [], len(files), [])
    for path in files:
        try:
            loaded = runner.load_file(path, None)
            report.outcomes.extend(check_file(loaded))
            report.cases_without_expect.extend(f"{path}: {c.name}" for c in loaded.data.cases if not c.expect)
        except InputError as exc:
            report.problems.extend(exc.problems)
        except CalculationError as exc:
            report.failures.append(str(exc))
    return report
