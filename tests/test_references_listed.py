"""Every document a sheet cites is in its numbered references list, on every example.

A sheet's references (its steps', the inputs' sources, tables') cite documents with Ref objects
(actions_cli.citations), from which the list is built; its prose (notes, warnings, the model
line) may name a published document too: a standard ("AS 4100:2020"), a book ("Roark's
Formulas …, 8th ed.") or a paper with its year. This walks every example and fails on any
document-like citation (a standard's number, an edition, a year) that is not a registered
document's name, on a reference naming a registered document in plain text instead of a Ref,
and on prose naming a document that the sheet's list does not hold. (The scan is the test's:
the sheet reads no text to find its references.)
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from conftest import EXAMPLE_FILES as FILES
from conftest import EXAMPLES, computed

from actions_cli import runner
from actions_cli.report import document
from actions_cli.citations import Cite, Ref, uncited_name
from actions_cli.report.references import order

STANDARD_OR_EDITION = re.compile(
    r"\b(?:AS/NZS|AS|NZS|TS|EN|ISO|ASCE|AASHTO)\s?\d"  # a standard's number
    r"|\b\d+(?:st|nd|rd|th)\s+ed(?:\.|ition)"  # an edition
)
YEAR = re.compile(r"[(,]\s*(?:18|19|20)\d\d(?=[),;]| and| form| edition)")
"""A year as a citation gives it: "(…, 1968)", "(2007 form)"."""

_NAMES = sorted(((n, d) for d in order() for n in d.names), key=lambda x: len(x[0]), reverse=True)
_NAMED = [(re.compile(rf"(?<![\w.]){re.escape(n)}(?![\w:.–-])"), d) for n, d in _NAMES]  # not "AS 1170.4:2024"


def _named(text: str) -> set:
    """The registered documents a prose text names (the test's own scan)."""
    return {d for pattern, d in _NAMED if pattern.search(text)}


def _sheet_document(path: Path) -> document.Document:
    loaded, sheets = computed(path)
    part = document.part(loaded, sheets, {})
    return document.build(runner.part_project(loaded), [part])


def _unlisted(text: str, years: bool = True) -> list[str]:
    """The document-like citations in ``text`` that no registered document's name covers: a
    standard's number or an edition anywhere, and a year in a part of the text (a reference part,
    a sentence) that names no registered document (where one is named, the year is its edition's).
    ``years=False`` for prose (notes, warnings), where "Table 2.1 (2007 form)" is an edition remark."""
    found = []
    for part in re.split(r"; |\. ", text):
        rest = part
        for name, _doc in _NAMES:
            rest = rest.replace(name, " ")
        found += STANDARD_OR_EDITION.findall(rest)
        if years and rest == part:
            found += YEAR.findall(part)
    return found


def _texts(sheet) -> list[tuple[str, str, bool]]:
    """(where, text, whether it is a citation) of every text of a case that may name a document."""
    out = [(f"step {s.number} {s.title!r}", s.reference, True) for s in sheet.steps]
    out += [(f"input {i.description!r}", i.source, True) for i in sheet.inputs]
    out += [(f"table {t.title!r}", t.reference, True) for t in sheet.tables]
    prose = [("note", n) for n in sheet.notes] + [("warning", w) for w in sheet.warnings] + [("model", sheet.model)]
    return out + [(where, text, False) for where, text in prose]


@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_every_cited_document_is_listed(path):
    doc = _sheet_document(path)
    listed = set(doc.references.documents)
    problems = []
    for sheet in (c for p in doc.parts for c in p.cases):
        for where, text, citation in _texts(sheet):
            for found in _unlisted(text, years=citation):
                problems.append(f"{sheet.name}: {where}: {found!r} in {text!r} is no listed document")
            if citation and (name := uncited_name(text)) is not None:
                problems.append(f"{sheet.name}: {where}: {text!r} names {name!r} in plain text, not as a Ref")
            cited = set(text.documents) if isinstance(text, (Ref, Cite)) else _named(text)
            for d in cited - listed:
                problems.append(f"{sheet.name}: {where}: {d.key} cited but not in the references list")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_every_numbered_citation_is_written_with_its_number(path):
    """A step's Ref is written "[n] locator" on the sheet, n its document's number in the list."""
    doc = _sheet_document(path)
    for sheet in (c for p in doc.parts for c in p.cases):
        for step in sheet.steps:
            if not isinstance(step.reference, (Ref, Cite)):
                continue
            written = doc.cite(step.reference)
            for ref in (s for s in step.reference.segments if isinstance(s, Ref) and s.numbered):
                n = doc.references.number(ref.document)
                assert f"[{n}] {ref.locator}".rstrip() in written, (sheet.name, step.reference, written)


def test_the_member_examples_list_roark_and_the_material_standards():
    """The examples whose steps cite Roark's Table 8.1, AS 4100 and AS 3600 list them with their editions."""
    steel = _sheet_document(EXAMPLES / "impact" / "toolbox-on-310ub-canopy-beam.yaml").references
    keys = [d.key for d in steel.documents]
    assert "roark" in keys and "as4100" in keys
    citations = dict(steel.entries())
    assert (
        "Roark's Formulas for Stress and Strain, 8th edition. McGraw-Hill, 2012"
        in citations[steel.number(steel.documents[keys.index("roark")])]
    )
    assert citations[steel.number(steel.documents[keys.index("as4100")])].startswith("AS 4100:2020, Steel structures")
    concrete = _sheet_document(EXAMPLES / "pier-collision" / "lorry-on-1.5m-cantilever-pier.yaml").references
    assert "as3600" in [d.key for d in concrete.documents]


def test_the_detector_catches_an_unlisted_document():
    assert _unlisted("Roark's Formulas for Stress and Strain, 8th ed., Table 8.1, case 1a") == []
    assert _unlisted("Timoshenko, Vibration Problems in Engineering, 4th ed.") == ["4th ed."]
    assert _unlisted("ISO 6897, Cl 3") == ["ISO 6"]
    assert _unlisted("Newton's second law on the effective mass") == []
    assert _unlisted("Rayleigh–Ritz (Przemieniecki, Theory of Matrix Structural Analysis, 1968)") == []
    assert _unlisted("Rayleigh–Ritz (Timoshenko & Young, 1955)") == [", 1955"]
    assert _unlisted("AS 1170.4 Table 3.2 (2007 form); the load (2000 kN)") == []
