"""From case files to sheets and report files: load, validate, compute, render, write.

Nothing is written until every file has been read, validated and computed: bad input in
any file means no report at all (exit code 2), and each report file is written to a
temporary name first and then renamed, so a reader never sees half a file.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

from actions_cli import commands, slugs, yamlio
from actions_cli.cases.base import CaseFile, file_command, validate_file
from actions_cli.errors import CalculationError, InputError, Problem, shown
from actions_cli.sheet import CaseSheet


@dataclass
class LoadedFile:
    """A validated case file with what is needed to report on it."""

    path: Path
    command: str
    module: ModuleType
    data: CaseFile
    lines: dict[tuple, int]
    expectations: dict[int, dict[str, Any]]


def load_file(path: Path, command: str | None) -> LoadedFile:
    """Read and validate one case file; ``command`` None means take it from the file."""
    raw, lines = yamlio.load(path)
    file = str(path)
    name = file_command(raw, lines, file, command)
    module = commands.load(name)
    data, expectations = validate_file(raw, lines, file, module.CASE_MODEL, commands.result_units(module))
    return LoadedFile(path, name, module, data, lines, expectations)


def load_files(paths: list[Path], command: str | None) -> list[LoadedFile]:
    """Load every file, reporting the problems of all of them together."""
    loaded, problems = [], []
    for path in paths:
        try:
            loaded.append(load_file(path, command))
        except InputError as exc:
            problems.extend(exc.problems)
    if problems:
        raise InputError(problems)
    return loaded


def compute(loaded: LoadedFile) -> list[CaseSheet]:
    """Every case of a file as a sheet (raises CalculationError with the case named)."""
    sheets = []
    for case in loaded.data.cases:
        try:
            sheet = loaded.module.build(case)
            sheet.warnings[:0] = [w for w in case.input_warnings if w not in sheet.warnings]
            sheets.append(sheet)
        except CalculationError as exc:
            raise CalculationError(f"{loaded.path}: case {shown(case.name)}: {exc}") from None
        except (ValueError, ZeroDivisionError, FloatingPointError) as exc:
            raise CalculationError(f"{loaded.path}: case {shown(case.name)}: {exc}") from None
    return sheets


def to_json(loaded: LoadedFile, sheets: list[CaseSheet]) -> dict[str, Any]:
    """DESIGN.md's JSON form of one file's results."""
    return {"command": loaded.command, "file": str(loaded.path), "cases": [s.to_json() for s in sheets]}


def slug(text: str) -> str:
    """File-name fragment of a case name (figures)."""
    return slugs.slug(text, max_length=48)


def render(loaded: LoadedFile, sheets: list[CaseSheet], formats: tuple[str, ...]) -> dict[str, str]:
    """All report files of one input file: relative path → text."""
    from actions_cli.report import render as rr

    stem = loaded.path.stem
    fig_dir = f"{stem}_figures"
    project = loaded.data.project.model_dump()
    project = {k: (str(v) if v is not None else None) for k, v in project.items()}
    report = rr.FileReport(str(loaded.path), stem, loaded.command, project, sheets)
    files: dict[str, str] = {}
    for i, sheet in enumerate(sheets):
        figs = []
        for fig in sheet.figures:
            rel = f"{fig_dir}/{i + 1:02d}-{slug(sheet.name)}-{fig.name}.{fig.kind}"
            figs.append(rr.FigureFile(rel, fig.caption, fig.render(), fig.kind))
        report.figures[i] = figs
    for figs in report.figures.values():  # data files go next to every report; SVGs next to Markdown
        for f in figs:
            if f.kind != "svg" or "md" in formats:
                files[f.relpath] = f.svg
    if "md" in formats:
        files[f"{stem}.md"] = rr.markdown(report)
    if "html" in formats:
        files[f"{stem}.html"] = rr.html_page(report)
    return files


def write_atomic(out_dir: Path, files: dict[str, str]) -> list[Path]:
    """Write files under ``out_dir``, each through a temporary file and a rename."""
    written = []
    for rel, text in files.items():
        target = out_dir / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
                fh.write(text)
            os.replace(tmp, target)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
        written.append(target)
    return written


def check_stems(paths: list[Path]) -> None:
    """Two input files with the same name would write the same report: refuse."""
    seen: dict[str, Path] = {}
    problems = []
    for p in paths:
        if p.stem in seen and seen[p.stem].resolve() != p.resolve():
            problems.append(
                Problem(
                    str(p),
                    None,
                    "",
                    f"its report would overwrite that of {seen[p.stem]} "
                    "(same file name): rename one or run them separately",
                )
            )
        seen.setdefault(p.stem, p)
    if problems:
        raise InputError(problems)


def dumps(objects: list[dict[str, Any]]) -> str:
    payload: Any = objects[0] if len(objects) == 1 else objects
    return json.dumps(payload, indent=2, ensure_ascii=False, allow_nan=False)
