"""`actions check`: re-run case files and compare their results with their `expect:` blocks."""

from __future__ import annotations

import os
from contextlib import nullcontext
from dataclasses import dataclass, field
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


SKIPPED_FOLDERS = frozenset({"node_modules", "venv", "__pycache__", "site-packages"})
"""Folders never searched for case files (besides hidden ones and virtual environments)."""


def _skipped(folder: Path) -> bool:
    """A hidden folder, a virtual environment (has pyvenv.cfg) or a package folder."""
    # os.path.exists: a folder that cannot be looked into is not skipped but reported by the search
    return folder.name.startswith(".") or folder.name in SKIPPED_FOLDERS or os.path.exists(folder / "pyvenv.cfg")


PACKAGE_FILE = "package.yaml"
"""The cover of a calculation package (`actions package`): not a case file."""


def _is_case_file(name: str, with_package: bool) -> bool:
    yaml_file = Path(name).suffix in (".yaml", ".yml") and not name.startswith(".")
    return yaml_file and (with_package or name != PACKAGE_FILE)


def _case_files(folder: Path, with_package: bool = False) -> tuple[list[Path], list[Problem]]:
    """*.yaml and *.yml files under ``folder``, not entering skipped folders (see _skipped);
    a package.yaml only ``with_package``. Iterative (a tree of any depth), symbolic links to
    folders not followed; a folder that cannot be read and a symbolic link to a file outside
    ``folder`` are problems naming them (the file is not read: a search must not bind or echo
    a file from elsewhere)."""
    found: list[Path] = []
    problems: list[Problem] = []
    root = folder.resolve()
    stack = [folder]
    while stack:
        current = stack.pop()
        try:
            with os.scandir(current) as it:
                entries = sorted(it, key=lambda e: e.name)
        except OSError as exc:
            why = (exc.strerror or str(exc)).lower()
            message = f"cannot read the folder ({why}); its files are not searched"
            problems.append(Problem(str(current), None, "", message))
            continue
        folders = []
        for entry in entries:
            path = Path(current) / entry.name
            try:
                is_dir = entry.is_dir(follow_symlinks=False)
            except OSError:
                is_dir = False
            if is_dir:
                if not _skipped(path):
                    folders.append(path)
            elif _is_case_file(entry.name, with_package):
                if entry.is_symlink() and not _inside(path, root):
                    problems.append(
                        Problem(
                            str(path),
                            None,
                            "",
                            f"is a symbolic link to a file outside {folder}; not read (name the file itself to use it)",
                        )
                    )
                else:
                    found.append(path)
        stack.extend(reversed(folders))  # depth first, in name order, as os.walk gives them
    return found, problems


def _inside(link: Path, root: Path) -> bool:
    """Whether a symbolic link leads to a file under ``root`` (the folder searched, resolved)."""
    try:
        target = link.resolve(strict=True)
    except (OSError, RuntimeError):  # a dangling or looping link: the loader reports it
        return True
    return target.is_relative_to(root)


def discover(paths: list[Path], with_package: bool = False) -> tuple[list[Path], list[Problem]]:
    """Case files under the given paths, sorted, each once; and the problems of the search:
    paths that do not exist, folders that cannot be read, links to files outside a folder.

    A folder named explicitly is searched even if it would be skipped inside another one; a
    file named explicitly is read whatever its name (the loader refuses what is not a file).
    A package.yaml inside a folder is not a case file: it is returned only ``with_package``.
    """
    found: list[Path] = []
    problems = []
    for p in paths:
        if p.is_dir():
            files, trouble = _case_files(p, with_package)
            found.extend(files)
            problems.extend(trouble)
        elif p.exists() or p.is_symlink():
            found.append(p)
        else:
            problems.append(Problem(str(p), None, "", "no such file or folder"))
    unique = list(dict.fromkeys(found))
    if not unique and not problems:
        raise InputError([Problem(", ".join(map(str, paths)), None, "", "no case files (*.yaml, *.yml) found")])
    return unique, problems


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
