"""From case files to sheets and report files: load, validate, compute, render, write.

Nothing is written until every file has been read, validated and computed: bad input in
any file means no report at all (exit code 2). The report files of a run are written all
or none (:mod:`actions_cli.report.writer`).

Every case is computed, and every figure drawn, under one warnings filter
(:func:`guarded`): a warning from numpy or the engine becomes a warning on that case's
sheet, and a result that is not a finite number fails the case, so nothing reaches stderr
raw and no ``inf`` or ``nan`` is reported as a value.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import warnings
from collections.abc import Callable, Iterator
from contextlib import AbstractContextManager, contextmanager, nullcontext
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from actions_cli import commands, interrupts, slugs, units, yamlio
from actions_cli.cases.base import CaseFile, file_command, validate_file
from actions_cli.errors import QUIET_WARNINGS, CalculationError, InputError, Problem, shown
from actions_cli.sheet import CaseSheet, Quantity


@dataclass
class LoadedFile:
    """A validated case file with what is needed to report on it."""

    path: Path
    command: str
    definition: commands.Command
    data: CaseFile
    lines: dict[tuple, int]
    expectations: dict[int, dict[str, Any]]
    source: bytes = b""  # the file as read (a worker process validates the same bytes)
    records: dict = field(default_factory=dict)  # the record files read, parsed (handed on to a worker)

    def inputs(self) -> list[tuple[str, str, int]]:
        """Every file the cases read, as (name, SHA-256, bytes): the case file, then each
        record file (named relative to the case file's folder) in the order first read."""
        files = {str(self.path): (hashlib.sha256(self.source).hexdigest(), len(self.source))}
        folder = self.path.parent.resolve()
        for (path, *_), rec in self.records.items():
            files.setdefault(str(Path(path).relative_to(folder)), (rec.sha256, rec.size))
        return [(name, sha, size) for name, (sha, size) in files.items()]

    @property
    def input_sha256(self) -> str:
        """The input SHA-256 of the sheets: the case file's when it reads no other file, else
        that of its files' SHA-256 in hex, one a line, in the order of :meth:`inputs`
        (``sha256sum case.yaml record.txt | cut -c1-64 | sha256sum``)."""
        hashes = [sha for _, sha, _ in self.inputs()]
        if len(hashes) == 1:
            return hashes[0]
        return hashlib.sha256("".join(f"{h}\n" for h in hashes).encode()).hexdigest()


def load_file(path: Path, command: str | None, source: bytes | None = None, records: dict | None = None) -> LoadedFile:
    """Read and validate one case file; ``command`` None means take it from the file;
    ``source``, the file's bytes if already read; ``records``, the record files it reads,
    parsed already (a worker process: not read again)."""
    if source is None:
        source = yamlio.read_bytes(path)
    raw, lines = yamlio.load(path, source)
    file = str(path)
    name = file_command(raw, lines, file, command)
    definition = commands.load(name)
    records = {} if records is None else records
    units = commands.result_units(definition)
    data, expectations = validate_file(raw, lines, file, definition.case_model, units, records=records)
    return LoadedFile(path, name, definition, data, lines, expectations, source, records)


def _for_command(path: Path, command: str) -> bool:
    """Whether a case file found in a folder is for ``command``: it says so, or says no command
    (a file that cannot be read is taken, so that its problem is reported)."""
    try:
        raw, _ = yamlio.load(path)
    except InputError:
        return True
    return raw.get("command") in (None, command)


def case_files(paths: list[Path], command: str) -> list[Path]:
    """The files to run: each file named, and the case files for ``command`` found in each
    folder named (searched as `actions check` searches; files for other commands skipped)."""
    from actions_cli.discovery import discover

    files: list[Path] = []
    problems: list[Problem] = []
    for p in paths:
        if not p.is_dir():
            files.append(p)  # read as named: the loader reports what is wrong with it
            continue
        try:
            found, trouble = discover([p])
        except InputError:
            found, trouble = [], []
        problems += trouble  # unreadable sub-folders, links to files outside the folder
        mine = [f for f in found if _for_command(f, command)]
        if not mine and not trouble:
            problems.append(Problem(str(p), None, "", f"is a folder without case files for 'actions {command}'"))
        files += mine
    if problems:
        raise InputError(problems)
    return list(dict.fromkeys(files))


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


@contextmanager
def guarded(case_name: str, figure: str | None = None) -> Iterator[list[str]]:
    """Run a case's calculation (or one of its figures) with its warnings caught, not printed.

    Yields the list that receives one sheet-warning text per warning raised (library
    deprecation notices, which say nothing about the case, are dropped). Arithmetic that
    fails is reported as a :class:`CalculationError` naming the case (and the figure).
    """
    where = f"case '{case_name}'" + (f", figure '{figure}'" if figure else "")
    messages: list[str] = []
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            for category in QUIET_WARNINGS:
                warnings.simplefilter("ignore", category)
            yield messages
    except OverflowError:
        raise CalculationError(f"{where}: a value overflows (the inputs are beyond what can be computed)") from None
    except FloatingPointError as exc:  # numpy arithmetic that fails on extreme inputs
        raise CalculationError(f"{where}: {exc}") from None
    # Any other exception is a bug: the CLI reports it as an internal error (traceback with --debug).
    # Conditions a user can cause are raised as CalculationError where they are detected.
    interrupts.checkpoint()
    for w in caught:
        glyph = _MISSING_GLYPH.match(str(w.message))
        if glyph:  # matplotlib's font has no such character: not a numerical matter
            char = chr(int(glyph["code"]))
            messages.append(
                f"{where}: the character {char!r} (U+{ord(char):04X}) is not in the figure font "
                f"({glyph['font']}) and is drawn as an empty box"
            )
        else:
            messages.append(f"numerical warning in {where}: {w.message} (check the values that depend on it)")


_MISSING_GLYPH = re.compile(r"Glyph (?P<code>\d+) .*missing from font\(s\) (?P<font>.+?)\.?$")
"""matplotlib's warning that a figure font lacks a character of a text."""


def _not_finite(sheet: CaseSheet) -> str | None:
    """The first value on the sheet that is not a finite number, described, or None."""
    values = [(f"result '{r.key}'", r.value) for r in sheet.results.values()]
    values += [(f"step {s.number} ({s.title})", s.result) for s in sheet.steps]
    values += [(f"input '{i.description}'", i.value) for i in sheet.inputs]
    for what, value in values:
        for q in value if isinstance(value, list) else [value]:
            if isinstance(q, Quantity) and not math.isfinite(q.value):
                return f"{what} is {q.value} {q.unit}".rstrip()
    return None


def compute_case(definition: commands.Command, case: Any) -> CaseSheet:
    """One case's sheet, computed under :func:`guarded` (raises CalculationError)."""
    with guarded(case.name) as messages:
        try:
            sheet = definition.build(case)
        except CalculationError as exc:
            raise CalculationError(f"case {shown(case.name)}: {exc}") from None
    bad = _not_finite(sheet)
    if bad:
        hint = f"; {messages[0]}" if messages else ""
        raise CalculationError(
            f"case {shown(case.name)}: {bad}: the inputs are beyond what the calculation can represent{hint}"
        )
    sheet.warnings[:0] = [w for w in case.input_warnings if w not in sheet.warnings]
    for m in messages:
        sheet.warn(m)
    return sheet


def compute(loaded: LoadedFile) -> list[CaseSheet]:
    """Every case of a file as a sheet (raises CalculationError with the file and case named)."""
    sheets = []
    for case in loaded.data.cases:
        try:
            sheets.append(compute_case(loaded.definition, case))
        except CalculationError as exc:
            raise CalculationError(f"{loaded.path}: {exc}") from None
    if loaded.definition.finish is not None:
        loaded.definition.finish(sheets)
    return sheets


def to_json(loaded: LoadedFile, sheets: list[CaseSheet]) -> dict[str, Any]:
    """The JSON form of one file's results (README, "JSON output")."""
    return {"command": loaded.command, "file": str(loaded.path), "cases": [s.to_json() for s in sheets]}


def slug(text: str) -> str:
    """File-name fragment of a case name (figures)."""
    return slugs.slug(text, max_length=48)


def draw(sheet: CaseSheet, fig: Any) -> str:
    """The text of one figure or data file, drawn under :func:`guarded`; its warnings go on
    the sheet."""
    with guarded(sheet.name, fig.name) as messages:
        text = fig.render()
    for m in messages:
        sheet.warn(m)
    return text


def figures(loaded: LoadedFile, sheets: list[CaseSheet]) -> dict:
    """Every case's figures and data files drawn: case index → list of FigureFile."""
    from actions_cli.report.render import FigureFile

    fig_dir = f"{loaded.path.stem}_figures"
    drawn: dict[int, list] = {}
    for i, sheet in enumerate(sheets):
        figs = []
        for fig in sheet.figures:
            rel = f"{fig_dir}/{i + 1:02d}-{slug(sheet.name)}-{fig.name}.{fig.kind}"
            try:
                figs.append(FigureFile(rel, fig.caption, draw(sheet, fig), fig.kind))
            except CalculationError as exc:
                raise CalculationError(f"{loaded.path}: {exc}") from None
        drawn[i] = figs
    return drawn


def render(
    loaded: LoadedFile,
    sheets: list[CaseSheet],
    formats: tuple[str, ...],
) -> dict[str, str | bytes]:
    """All report files of one input file: relative path → text (bytes for a PDF)."""
    from actions_cli.report import document
    from actions_cli.report import render as rr

    stem = loaded.path.stem
    part = document.part(loaded, sheets, figures(loaded, sheets))
    doc = document.build(part_project(loaded), [part])
    files: dict[str, str | bytes] = {}
    for figs in part.figures.values():  # data files go next to every report; SVGs next to Markdown
        for f in figs:
            if f.kind != "svg" or "md" in formats:
                files[f.relpath] = f.svg
    if "md" in formats:
        files[f"{stem}.md"] = rr.markdown(doc)
    if "html" in formats:
        files[f"{stem}.html"] = rr.html_page(doc)
    if "pdf" in formats:
        from actions_cli.report import pdf

        files[f"{stem}.pdf"] = pdf.pdf(doc)
    return files


def part_project(loaded: LoadedFile) -> dict[str, Any]:
    """A file's ``project:`` block as the document's text fields."""
    from actions_cli.report import document

    return document.project_fields(loaded.data.project)


def for_another_process(sheets: list[CaseSheet]) -> list[CaseSheet]:
    """The sheets as a worker sends them back: without their figure renderers (drawn already)
    and their typed solution (it holds formulas); neither can be pickled, and the sheet's
    steps and results say everything the parent reports."""
    for sheet in sheets:
        sheet.figures = []
        sheet.solution = None
    return sheets


@dataclass
class FileResult:
    """What the work on one input file gives back (from a worker process, pickled): its
    sheets (without their figure renderers), its report files (relative path → text), or the
    calculation error and the stage it arose in ("compute" or "render")."""

    sheets: list[CaseSheet]
    files: dict[str, str | bytes]
    error: CalculationError | None = None
    stage: str = ""


def process(item: tuple[str, str, bytes, dict, tuple[str, ...]]) -> FileResult:
    """Compute one file and render its reports into memory (the work of one batch job).

    ``item`` is (path, command, source bytes, records read, formats); the file was validated
    already, so loading it again (with the records as parsed then, not read again) gives the
    same cases. Nothing is written here: the main process writes every file of the run at
    once, all or nothing.
    """
    path, command, source, records, formats = item
    try:
        loaded = _validated(path, command, source) or load_file(Path(path), command, source, records)
        try:
            sheets = compute(loaded)
        except CalculationError as exc:
            return FileResult([], {}, exc, "compute")
        files: dict[str, str | bytes] = {}
        if formats:
            try:
                files = render(loaded, sheets, formats)
            except CalculationError as exc:
                return FileResult([], {}, exc, "render")
        return FileResult(for_another_process(sheets), files)
    finally:
        units.remember()  # what pint said, for the next run (a worker process exits without atexit)


_LOADED: dict[str, LoadedFile] = {}
"""The files of the run being computed, validated by :func:`run`'s caller (path → file): the
serial run, and a worker forked from this process, take them from here instead of validating
the same bytes again (about 1.5 ms of a one-case impact file's 0.2 s); a worker started
afresh (spawn) finds none and validates its file itself."""


def _validated(path: str, command: str, source: bytes) -> LoadedFile | None:
    known = _LOADED.get(path)
    return known if known is not None and known.command == command and known.source == source else None


Progress = Callable[[list[str], int], AbstractContextManager[Callable[[int], None]]]


def run(
    loaded: list[LoadedFile], out: Path, formats: tuple[str, ...], progress: Progress, jobs: int = 1
) -> tuple[list[tuple[LoadedFile, list[CaseSheet]]], list[Path]]:
    """Compute every file's cases and render its reports (on ``jobs`` worker processes), then
    write all the reports into ``out`` at once.

    The output folder is checked before anything is computed; the reports are written all
    or none (:mod:`actions_cli.report.writer`), by this process only. As in a serial run, a
    calculation error of the first file (in the order given) that fails to compute is
    reported, else that of the first figure that fails to draw. ``progress(file_names, cases)``
    gives a context yielding ``advance(cases_done)``, called as each file is done. Returns the sheets of
    each file and the paths written.
    """
    from actions_cli import batch
    from actions_cli.report import writer

    items = [(str(lf.path), lf.command, lf.source, lf.records, formats) for lf in loaded]
    cases = sum(len(lf.data.cases) for lf in loaded)
    if formats and jobs > 1 and len(loaded) > 1:  # forked workers inherit them: imported once, not per worker
        import actions_cli.report.figures
        import actions_cli.report.render  # noqa: F401
    _LOADED.clear()
    _LOADED.update((str(lf.path), lf) for lf in loaded)
    try:
        with writer.transaction(out, [lf.path.stem for lf in loaded]) if formats else nullcontext() as tx:
            done: list[tuple[LoadedFile, FileResult]] = []
            with (
                batch.ordered(process, items, jobs) as outcomes,
                progress([str(lf.path) for lf in loaded], cases) as advance,
            ):
                for i, result in enumerate(outcomes):
                    if result.stage == "compute":
                        raise result.error
                    done.append((loaded[i], result))
                    advance(len(loaded[i].data.cases))
            failed = next((r.error for _, r in done if r.error is not None), None)
            if failed is not None:
                raise failed
            results = [(lf, r.sheets) for lf, r in done]
            if tx is None:
                return results, []
            for lf, r in done:
                for rel, text in r.files.items():
                    tx.add(rel, text)
                _remove_stale_figures(tx, lf.path.stem, r.files)
            interrupts.checkpoint()
            return results, tx.commit()
    finally:
        _LOADED.clear()


FIGURE_FILE = re.compile(r"^\d{2,}-[a-z0-9-]+\.(svg|csv)$")
"""The names :func:`render` gives figure and data files: ``NN-<case slug>-<figure>.svg|csv``."""


def _remove_stale_figures(tx: Any, stem: str, files: dict[str, str]) -> None:
    """A run that rewrites ``STEM_figures/`` removes the figures there it did not write (a case
    renamed or removed, a figure no longer drawn): files of the tool's own naming pattern only,
    and SVGs only when it writes the Markdown sheet that links them."""
    folder = f"{stem}_figures"
    written = {rel.split("/", 1)[1] for rel in files if rel.startswith(folder + "/")}
    if not written:
        return
    markdown = f"{stem}.md" in files

    def stale(name: str) -> bool:
        return bool(FIGURE_FILE.match(name)) and name not in written and (markdown or name.endswith(".csv"))

    tx.remove_stale(folder, stale)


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
