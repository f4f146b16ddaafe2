"""The document model of a calculation sheet or package: its furniture, built in one place.

Markdown, HTML and PDF lay out the same :class:`Document`: the title block and running
header/footer (project, job, calculation number, revision, tool and version, the input's
SHA-256), the sign-off block, the revision table, the page-1 summary (governing design
actions, every warning, the scope of each command), the assumptions and limitations of each
command, the numbered references and the steps' citations ("[1] Eq. (4a)"). Templates
compute nothing: they lay this model out.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field
from typing import Any

from actions_cli import __version__
from actions_cli.citations import PAPER, Ref
from actions_cli.commands import Scope
from actions_cli.report.references import References
from actions_cli.report.scope import scope_of
from actions_cli.sheet import CaseSheet, Result, value_text

TOOL = f"actions-cli {__version__}"

CONFIDENCE = re.compile(r"\((High|Medium|Low)\)")
CONFIDENCE_LEGEND = (
    "A tag (High) or (Medium) after a source grades how firmly the built-in value was confirmed against "
    "the cited edition: High — confirmed as printed; Medium — confirmed from secondary published sources "
    "only, or less certain: check it against the edition that applies. Values that could not be confirmed "
    "are not built in: the input must state them."
)
VALUE_LEGEND = (
    "Values marked given were stated in the input file; default values are the tool's stated defaults; "
    "every other value is computed in the numbered step that names its source."
)


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@dataclass(frozen=True)
class SignOff:
    role: str
    name: str
    date: str


@dataclass(frozen=True)
class SummaryRow:
    """One design action on page 1: what it is, its value, where it acts, what gives it."""

    file: str
    case: str
    label: str
    value: str
    basis: str  # the cited step that gives the value
    at: str = ""  # the point of application ("x = 2.5 m from the first support"), if it has one


@dataclass(frozen=True)
class CaseRow:
    """One case in a package's summary table."""

    file: str
    case: str
    action: str
    value: str
    governing: str
    warnings: int


@dataclass(frozen=True)
class UnmetExpectation:
    """One ``expect:`` value a case does not meet (the package's appendix B)."""

    file: str
    case: str
    key: str
    expected: str
    got: str


@dataclass
class Part:
    """One input file's calculation: its cases and what its header says."""

    file: str
    stem: str
    command: str
    calc_number: str
    sha256: str  # the input SHA-256: of every file the cases read (runner.LoadedFile.input_sha256)
    source: str  # the input file's text (the package's appendix A)
    cases: list[CaseSheet]
    figures: dict[int, list[Any]]
    expectations: tuple[int, int] = (0, 0)  # (met, checked), for the package's appendix B
    unmet: list[UnmetExpectation] = field(default_factory=list)  # the package's appendix B
    source_sha256: str = ""  # the case file's own SHA-256 (= sha256 when it reads no other file)
    reads: list[tuple[str, str, int]] = field(default_factory=list)  # other files read: (name, SHA-256, bytes)

    @property
    def sha12(self) -> str:
        return self.sha256[:12]

    @property
    def scope(self) -> Scope:
        return scope_of(self.command, [c.scope for c in self.cases])

    def warnings(self) -> list[tuple[str, str]]:
        return [(c.name, w) for c in self.cases for w in c.warnings]


@dataclass(frozen=True)
class Section:
    """One case on the document, numbered through the whole document (1, 2, …)."""

    number: int
    part: Part
    index: int  # the case's index in its file
    case: CaseSheet

    @property
    def figures(self) -> list[Any]:
        return self.part.figures.get(self.index, [])


@dataclass
class Document:
    """A sheet (one input file) or a package (many): everything its layouts show."""

    project: dict[str, Any]
    parts: list[Part]
    references: References
    summary: list[SummaryRow] = field(default_factory=list)
    package: bool = False

    @property
    def sections(self) -> list[Section]:
        cases = [(p, i, c) for p in self.parts for i, c in enumerate(p.cases)]
        return [Section(n, p, i, c) for n, (p, i, c) in enumerate(cases, start=1)]

    # -- title block ----------------------------------------------------------------
    @property
    def title(self) -> str:
        return self.project.get("title") or "Calculation sheet"

    def field(self, name: str) -> str:
        return self.project.get(name) or ""

    @property
    def calc_number(self) -> str:
        return self.field("calc_number") or self.parts[0].calc_number

    @property
    def sign_off(self) -> list[SignOff]:
        p = self.field
        return [
            SignOff("Designed", p("engineer"), p("date")),
            SignOff("Checked", p("checker"), p("checked_date")),
            SignOff("Approved", p("approver"), p("approved_date")),
        ]

    @property
    def revisions(self) -> list[dict[str, str]]:
        return self.project.get("revisions") or []

    @property
    def tool(self) -> str:
        return TOOL

    # -- page 1 ----------------------------------------------------------------------
    @property
    def scopes(self) -> list[Scope]:
        return list(dict.fromkeys(p.scope for p in self.parts))

    def warnings(self) -> list[tuple[str, str, str]]:
        return [(p.file, case, w) for p in self.parts for case, w in p.warnings()]

    @property
    def confidence_tags(self) -> bool:
        """Whether any source on the document carries a confidence tag (the legend is shown)."""
        return any(CONFIDENCE.search(i.source) for p in self.parts for c in p.cases for i in c.inputs)

    @property
    def value_legend(self) -> str:
        return VALUE_LEGEND

    @property
    def confidence_legend(self) -> str:
        return CONFIDENCE_LEGEND

    def cite(self, text: str) -> str:
        return self.references.cite(text)

    def case_rows(self) -> list[CaseRow]:
        """Every case of every file with its governing design action (the package summary)."""
        rows = []
        for sec in self.sections:
            scope, results = sec.part.scope, sec.case.results
            action = next((results[k] for k in scope.design_actions if k in results), None)
            governing = results.get(scope.governing_key) if scope.governing_key else None
            rows.append(
                CaseRow(
                    sec.part.file,
                    sec.case.name,
                    action.label if action else "",
                    value_text(action.value) if action else "",
                    value_text(governing.value) if governing else "",
                    len(sec.case.warnings),
                )
            )
        return rows

    @property
    def expectations(self) -> tuple[int, int]:
        met = sum(p.expectations[0] for p in self.parts)
        return met, sum(p.expectations[1] for p in self.parts)

    @property
    def unmet(self) -> list[UnmetExpectation]:
        """Every expectation not met, file by file."""
        return [u for p in self.parts for u in p.unmet]

    @property
    def not_met_statement(self) -> str:
        """ "N of M expectations not met" when any is not met (the cover and the summary), else ""."""
        met, total = self.expectations
        return f"{total - met} of {total} expectations not met (appendix B)" if met < total else ""


def citations(sheet: CaseSheet) -> list[str]:
    """The references of a case that cite documents (for the references list): its steps',
    its inputs' sources and its tables'. Notes and warnings are prose: they cite no document
    that a step does not (the tests check it on every example)."""
    return [s.reference for s in sheet.steps] + [i.source for i in sheet.inputs] + [t.reference for t in sheet.tables]


def _step_of(sheet: CaseSheet, result: Result) -> Any:
    """The last step before the result was reported whose result is its value (the step that
    computed it, not a later one that reuses it)."""
    steps = sheet.steps if result.steps_before is None else sheet.steps[: result.steps_before]
    for step in reversed(steps):
        if step.result == result.value:
            return step
    return None


def _basis(sheet: CaseSheet, result: Result, refs: References, ci: int) -> str:
    """The step that gives a result ("Step 1.12, [1] Eq. (4a)"); for a list (support reactions,
    storey forces) the step of the list, or else the steps of its elements."""
    step = _step_of(sheet, result)
    if step is not None:
        return f"Step {ci}.{step.number}, {refs.cite(step.reference)}"
    if isinstance(result.value, list) and result.value:
        before = sheet.steps if result.steps_before is None else sheet.steps[: result.steps_before]
        steps: list[Any] = []
        for v in result.value:  # each element's own step, the last not already taken
            steps.append(next((s for s in reversed(before) if s.result == v and s not in steps), None))
        if all(steps):
            numbers = ", ".join(f"{ci}.{s.number}" for s in steps)
            return f"Steps {numbers}, {refs.cite(steps[0].reference)}"
    return ""


_AT_KEY = re.compile(r"\{([^{}]+)\}")


def point_of_application(sheet: CaseSheet, result: Result) -> str:
    """Where a design action acts: its declared ``at`` text with each ``{key}`` the case's
    result of that key (blank when the case has no such result)."""
    keys = _AT_KEY.findall(result.at)
    if any(k not in sheet.results for k in keys):
        return ""
    return _AT_KEY.sub(lambda m: value_text(sheet.results[m.group(1)].value, trim=True), result.at)


def summary_rows(part: Part, refs: References, first: int = 1) -> list[SummaryRow]:
    """The design actions of every case of a part (its first case numbered ``first`` on the
    document): every result its command declares a design action, in the order the case
    reports them, with where it acts and the step that gives it."""
    rows = []
    for ci, sheet in enumerate(part.cases, start=first):
        for result in sheet.results.values():
            if result.design_action:
                value = value_text(result.value)
                at = point_of_application(sheet, result)
                rows.append(SummaryRow(part.file, sheet.name, result.label, value, _basis(sheet, result, refs, ci), at))
    return rows


def calc_number(project: dict[str, Any], stem: str) -> str:
    return project.get("calc_number") or stem


def part(loaded: Any, sheets: list[CaseSheet], figures: dict[int, list[Any]]) -> Part:
    """One input file's part of a document (``loaded``: a runner.LoadedFile)."""
    project = project_fields(loaded.data.project)
    return Part(
        file=str(loaded.path),
        stem=loaded.path.stem,
        command=loaded.command,
        calc_number=calc_number(project, loaded.path.stem),
        sha256=loaded.input_sha256,
        source=loaded.source.decode("utf-8", errors="replace"),
        cases=sheets,
        figures=figures,
        source_sha256=sha256(loaded.source),
        reads=loaded.inputs()[1:],
    )


def project_fields(project: Any) -> dict[str, Any]:
    """The ``project:`` block as text fields (and the revision rows as mappings of text)."""
    data = project.model_dump()
    revisions = [{k: (str(v) if v is not None else "") for k, v in r.items()} for r in data.pop("revisions")]
    out: dict[str, Any] = {k: (str(v) if v is not None else None) for k, v in data.items()}
    out["revisions"] = revisions
    return out


def build(project: dict[str, Any], parts: list[Part], package: bool = False) -> Document:
    """The document of one sheet (one part) or of a package (many parts)."""
    # the paper: every scope statement cites it (a scope is the command's general text: it numbers
    # the documents the steps cite and writes any other in full, so it adds none to the list)
    refs = References.of([Ref(PAPER), *(t for p in parts for c in p.cases for t in citations(c))])
    doc = Document(project, parts, refs, package=package)
    first = 1
    for p in parts:
        doc.summary += summary_rows(p, refs, first)
        first += len(p.cases)
    return doc
