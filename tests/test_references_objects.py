"""References are objects: a :class:`actions_cli.citations.Ref` names a registered document and
a locator, is checked when its module is imported, and writes today's text in full (JSON, the
terminal) and "[n] locator" on a sheet. A command's REFS are the documents its sheets may cite:
every Ref its modules can put on a sheet cites one of them."""

from __future__ import annotations

import ast
import dataclasses
import functools
import importlib
import pickle
from pathlib import Path

import pytest
from test_layers import _graph

from actions_cli import citations, commands, registry
from actions_cli.citations import (
    AS1170_0,
    AS1170_4,
    CLOUGH_PENZIEN,
    DOCUMENTS,
    NIGAM_JENNINGS,
    PAPER,
    Cite,
    Document,
    Ref,
    Refs,
    given_reference,
    registered,
)
from actions_cli.formula import Formula, Piecewise

# --------------------------------------------------------------------------- the value type


def test_a_ref_writes_its_document_name_and_locator():
    assert Ref(AS1170_4, "Table 6.4 (plateau)") == "AS 1170.4–2007 Table 6.4 (plateau)"
    assert Ref(PAPER, "Eq. (4a)") == "Unified model, Eq. (4a)"  # the paper's separator
    assert Ref(AS1170_4, "Table 3.1", name="AS 1170.4") == "AS 1170.4 Table 3.1"
    assert Ref(PAPER, "Section 5, Figure 9", name="") == "Section 5, Figure 9"  # a section of the paper alone
    assert Ref(NIGAM_JENNINGS) == "Nigam & Jennings (1969), Bull. Seism. Soc. Am. 59(2), 909–922"
    both = Refs(Ref(AS1170_4, "Table 6.4 (plateau)"), Ref(PAPER, "Sec. 2"))
    assert both == "AS 1170.4–2007 Table 6.4 (plateau); Unified model, Sec. 2"
    assert both.documents == (AS1170_4, PAPER)


def test_on_a_sheet_a_ref_is_numbered_and_a_ref_in_prose_reads_as_written():
    number = {PAPER: 1, AS1170_4: 2}.get
    assert Refs(Ref(AS1170_4, "Table 6.4"), Ref(PAPER, "Sec. 2")).on_sheet(number) == "[2] Table 6.4; [1] Sec. 2"
    assert Ref(NIGAM_JENNINGS).on_sheet({NIGAM_JENNINGS: 3}.get) == "[3]"
    prose = Cite("the ", Ref(AS1170_4, "Cl 6.4").in_prose(), " spectrum")
    assert prose.on_sheet(number) == "the AS 1170.4–2007 Cl 6.4 spectrum" and prose.documents == (AS1170_4,)
    assert Ref(AS1170_4, "Cl 6.4").on_sheet(lambda d: None) == "AS 1170.4–2007 Cl 6.4"  # not listed: in full


def test_joining_text_keeps_the_citations():
    joined = "given (" + Ref(AS1170_0, "Appendix F", name="AS/NZS 1170.0") + ")"
    assert isinstance(joined, Cite) and joined.documents == (AS1170_0,)
    assert joined.on_sheet({AS1170_0: 2}.get) == "given ([2] Appendix F)"
    assert Ref(AS1170_4, "Cl 3.1.2").plus(" (modal form)") == Ref(AS1170_4, "Cl 3.1.2 (modal form)")
    assert isinstance(Ref(AS1170_4, "Cl 3.1.2") + "; x", Cite)


def test_refs_survive_pickling_with_their_documents():  # the package runs files in worker processes
    cite = Cite("a (", Ref(CLOUGH_PENZIEN, "Dynamics of Structures, 2nd ed., 1993", name="Clough & Penzien"), ")")
    back = pickle.loads(pickle.dumps(cite))
    assert back == cite and back.segments == cite.segments and back.documents[0] is CLOUGH_PENZIEN


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: Ref(Document("iso6897", "ISO 6897", ("ISO 6897",)), "Cl 3"), "not a registered document"),
        (lambda: Ref("AS 1170.4", "Table 6.4"), "not a registered document"),  # type: ignore[arg-type]
        (lambda: Ref(AS1170_4, " Table 6.4"), "without surrounding blanks"),
        (lambda: Ref(AS1170_4, "Table 6.4\nCl 6.2"), "one line"),
        (lambda: Ref(AS1170_4, "Table 6.4; Unified model, Sec. 2"), "names a document"),
        (lambda: Ref(AS1170_4, "AS 1170.4 Table 6.4"), "repeats the document's name"),
        (lambda: Ref(AS1170_4, "Table 6.4", name="AS 1170.4:2024"), "not a name of as1170.4"),
        (lambda: Ref(AS1170_4, "Table 6.4", name=""), "not a name of as1170.4"),  # only the paper's sections
        (lambda: Ref(AS1170_4, "Table 6.4", sep="; "), "separator"),
        (lambda: Cite("see AS 1170.4 Table 6.4"), "names a document"),
        (lambda: Cite("a", 3), "not text or a Ref"),  # type: ignore[arg-type]
    ],
)
def test_a_malformed_reference_fails_when_it_is_built(build, message):
    with pytest.raises((TypeError, ValueError), match=message):
        build()


def test_a_ref_is_immutable():
    ref = Ref(AS1170_4, "Table 6.4")
    with pytest.raises(AttributeError):
        ref.locator = "Table 6.5"  # type: ignore[misc]


def test_a_users_reference_cites_the_document_it_opens_with():
    ref = given_reference("AS/NZS 1170.1 Cl 3.8 (vehicles up to 2500 kg)")
    assert isinstance(ref, Ref) and ref.document.key == "as1170.1" and ref.locator == "Cl 3.8 (vehicles up to 2500 kg)"
    assert ref == "AS/NZS 1170.1 Cl 3.8 (vehicles up to 2500 kg)"
    assert given_reference("EN 1991-1-7:2006+A1:2014, Cl 4.4").sep == ", "
    for text in ("Owner's brief, load 3", "AS 1170.4:2024 Table 3.2", "AS 1170.4 Table 3.2 and JCSS"):
        assert given_reference(text) == text and not isinstance(given_reference(text), Ref)


def test_every_document_is_registered_once():
    from actions_cli.provisions import seismic
    from actions_cli.report.references import order

    every = registered()
    assert set(seismic.documents()) <= set(every)  # each code's own, registered by its module
    assert len({d.key for d in every}) == len(every)
    names = [n for d in every for n in d.names]
    assert len(set(names)) == len(names)
    assert order()[0] is PAPER  # first in every references list
    assert order()[: len(DOCUMENTS)] == DOCUMENTS and set(order()) == set(every)


def test_register_refuses_a_key_or_name_already_taken():
    from actions_cli.citations import register

    with pytest.raises(ValueError, match="another document's"):
        register(citations.Document("as1170.4", "A copy.", ("A copy",)))
    with pytest.raises(ValueError, match="already name another document"):
        register(citations.Document("copy", "A copy.", ("AS 1170.4",)))
    assert register(AS1170_4) is AS1170_4  # the same document again: nothing changes


# --------------------------------------------------------------------------- a command's REFS


def _citations(value, depth: int = 0):
    """The Refs a module-level value can put on a sheet: itself, a formula's, or inside a
    container or a dataclass record (a code load, a vehicle preset)."""
    if isinstance(value, (Ref, Cite)):
        yield value
    elif isinstance(value, Formula):
        yield from _citations(value.ref, depth)
    elif isinstance(value, Piecewise):
        yield from _citations(value.ref, depth)
        for b in value.branches:
            yield from _citations(b.formula, depth)
    elif depth < 3 and isinstance(value, (tuple, list, set, frozenset)):
        for v in value:
            yield from _citations(v, depth + 1)
    elif depth < 3 and isinstance(value, dict):
        for v in value.values():
            yield from _citations(v, depth + 1)
    elif depth < 3 and dataclasses.is_dataclass(value) and not isinstance(value, type):
        for f in dataclasses.fields(value):
            yield from _citations(getattr(value, f.name), depth + 1)


def _reachable(package: str) -> set[str]:
    """The modules a command's package imports, directly or through others, down to the
    formulas (mechanics, provisions), not the layers above it (report, app)."""
    graph = _graph()
    seen, todo = set(), [m for m in graph if m == package or m.startswith(package + ".")]
    while todo:
        m = todo.pop()
        if m in seen or m.startswith(("actions_cli.report", "actions_cli.cli", "actions_cli.api")):
            continue
        seen.add(m)
        todo += graph.get(m, ())
    return seen


_MEMBER = {"roark", "as4100", "as3600", "clough-penzien", "chopra", "przemieniecki", "biggs"}
UNREACHED: dict[str, tuple[set[str], str]] = {
    "seismic": (
        _MEMBER - {"biggs"},
        "it imports the impact command's package (projectile_inputs, the unified view), which loads the "
        "member-target modules; the unified view's target is the structure itself (an effective mass and the "
        "period T1), never a member",
    ),
    "spectrum": (
        _MEMBER,
        "it imports projectile_inputs from the impact command's package, which loads the member-target "
        "modules; a spectrum's collision pulse has no target member",
    ),
}
"""Documents that a command's modules name but its sheets cannot cite, with the reason."""
ONLY_GIVEN: dict[str, set[str]] = {"pier-collision": {"as1170.1"}}
"""Documents a command declares that only a user's own reference cites (a custom code load's
``reference:``, read by :func:`actions_cli.citations.given_reference`)."""


@functools.cache
def _named_in_source(module_name: str) -> dict[Document, str]:
    """The documents a module's source cites: every ``Ref(DOCUMENT, …)`` it builds (parsed once a
    test process; not to be changed)."""
    module = importlib.import_module(module_name)
    tree = ast.parse(Path(module.__file__).read_text(encoding="utf-8"))
    found: dict[Document, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "Ref" and node.args:
            arg = node.args[0]
            doc = getattr(module, arg.id, getattr(citations, arg.id, None)) if isinstance(arg, ast.Name) else None
            assert isinstance(doc, Document), f"{module_name}:{node.lineno}: Ref of {ast.unparse(arg)}"
            found.setdefault(doc, f"{module_name}:{node.lineno}")
    for attr, value in vars(module).items():  # and what it holds (a formula's Ref built elsewhere)
        for ref in _citations(value):
            for d in ref.documents:
                found.setdefault(d, f"{module_name}.{attr}")
    return found


@pytest.mark.parametrize("entry", registry.ENTRIES, ids=[e.name for e in registry.ENTRIES])
def test_every_ref_a_command_reaches_cites_a_document_of_its_refs(entry):
    command = commands.load(entry.name)
    package = entry.module.rpartition(".")[0]
    cited: dict[Document, str] = {}
    for module_name in sorted(_reachable(package) - {"actions_cli.citations"}):
        for d, where in _named_in_source(module_name).items():
            cited.setdefault(d, where)
    unreached = UNREACHED.get(entry.name, (set(), ""))[0]
    undeclared = {d.key: where for d, where in cited.items() if d not in command.references and d.key not in unreached}
    assert not undeclared, f"{entry.name}: cites documents not in its REFS: {undeclared}"
    assert unreached <= {d.key for d in cited}, "an exemption no longer needed"
    # and the other way: every declared document is cited where the command reaches (or by the user)
    missing = {d.key for d in command.references} - {d.key for d in cited} - ONLY_GIVEN.get(entry.name, set())
    assert not missing, f"{entry.name}: REFS declares documents none of its modules cites: {sorted(missing)}"


@pytest.mark.parametrize("entry", registry.ENTRIES, ids=[e.name for e in registry.ENTRIES])
def test_every_scope_statement_cites_the_paper(entry):
    """The references list always holds the paper, because every scope statement cites it."""
    command = commands.load(entry.name)
    for scope in (command.scope, *command.variants.values()):
        texts = (scope.scope, *scope.assumptions, *scope.limitations)
        assert PAPER in {d for t in texts if isinstance(t, (Ref, Cite)) for d in t.documents}, scope.title
