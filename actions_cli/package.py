"""`actions package`: one bound calculation document for a submission, from many case files.

The package has a cover (title block, revision table, sign-off: from a ``package.yaml``
among the paths, else the first file's ``project:``), contents, a summary of every case in
every file, every calculation sheet in order (its pages numbered through the whole
document), the references, appendix A (every input file verbatim with its SHA-256) and
appendix B (the verification statement from running the cases' ``expect:`` blocks).

Every file is read, validated and computed before anything is written; bad input in any of
them writes nothing (exit code 2). The package file is written all or none
(:mod:`actions_cli.report.writer`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from actions_cli import check, discovery, runner, yamlio
from actions_cli.errors import InputError, Problem

PACKAGE_FILE = discovery.PACKAGE_FILE
FORMATS = {".pdf": "pdf", ".html": "html"}


@dataclass
class Package:
    """A package ready to write: its document, its bytes or text, and the checks it ran."""

    document: Any
    content: str | bytes
    outcomes: list[check.Outcome]

    @property
    def met(self) -> int:
        return sum(o.ok for o in self.outcomes)


def _format(out: Path) -> str:
    fmt = FORMATS.get(out.suffix.lower())
    if fmt is None:
        raise InputError([Problem(str(out), None, "", "the package must be a .pdf or an .html file (-o FILE.pdf)")])
    return fmt


def _files(paths: list[Path]) -> tuple[list[Path], Path | None]:
    """The case files under ``paths`` and the package.yaml, if one is given or found."""
    found, missing = discovery.discover(paths, with_package=True)
    if missing:
        raise InputError(missing)
    covers = [p for p in found if p.name == PACKAGE_FILE]
    if len(covers) > 1:
        raise InputError([Problem(str(c), None, "", f"more than one {PACKAGE_FILE} found: give one") for c in covers])
    cases = [p for p in found if p.name != PACKAGE_FILE]
    if not cases:
        raise InputError([Problem(", ".join(map(str, paths)), None, "", "no case files (*.yaml, *.yml) found")])
    return cases, (covers[0] if covers else None)


def _project(cover: Path | None, first: runner.LoadedFile, out: Path) -> dict[str, Any]:
    """The cover's fields: the package.yaml, else the first file's project: (its calc
    number is that file's, so the package's defaults to the package file's name)."""
    from actions_cli.cases.base import validate_package
    from actions_cli.report.document import project_fields

    if cover is not None:
        raw, lines = yamlio.load(cover, top="project")
        project = project_fields(validate_package(raw, lines, str(cover)))
    else:
        project = project_fields(first.data.project)
        project["calc_number"] = None
    project["calc_number"] = project.get("calc_number") or out.stem
    return project


def computed(item: tuple[str, str, bytes, dict]) -> tuple[list, dict, list[check.Outcome]]:
    """One file's sheets, drawn figures and expectation outcomes (the work of one batch job;
    ``item`` is (path, command, source bytes, records read) of a file validated already)."""
    path, command, source, records = item
    lf = runner.load_file(Path(path), command, source, records)
    sheets = runner.compute(lf)
    drawn = runner.figures(lf, sheets)
    checked = check.outcomes(lf, sheets)
    return runner.for_another_process(sheets), drawn, checked


def build(paths: list[Path], out: Path, jobs: int = 1) -> Package:
    """Read, validate and compute every file (on ``jobs`` worker processes) and lay the
    package out (raises InputError, CalculationError)."""
    from actions_cli import batch
    from actions_cli.report import document

    fmt = _format(out)
    cases, cover = _files(paths)
    loaded = runner.load_files(cases, None)
    project = _project(cover, loaded[0], out)
    parts, outcomes = [], []
    items = [(str(lf.path), lf.command, lf.source, lf.records) for lf in loaded]
    with batch.ordered(computed, items, jobs) as results:
        for lf, (sheets, drawn, checked) in zip(loaded, results, strict=True):
            outcomes += checked
            part = document.part(lf, sheets, drawn)
            part.expectations = (sum(o.ok for o in checked), len(checked))
            part.unmet = [
                document.UnmetExpectation(o.file, o.case, o.key, o.expected, o.got) for o in checked if not o.ok
            ]
            parts.append(part)
    doc = document.build(project, parts, package=True)
    if fmt == "pdf":
        from actions_cli.report import pdf

        return Package(doc, pdf.pdf(doc), outcomes)
    from actions_cli.report import render

    return Package(doc, render.html_page(doc), outcomes)


def run(paths: list[Path], out: Path, jobs: int = 1) -> tuple[Package, Path]:
    """Build the package and write it to ``out``, all or nothing; the output folder is
    checked before anything is computed."""
    from actions_cli.report import writer

    _format(out)
    with writer.transaction(out.parent, [out.stem]) as tx:
        package = build(paths, out, jobs)
        tx.add(out.name, package.content)
        (written,) = tx.commit()
    return package, written
