"""The calculation commands: each turns a validated case into a calculation sheet.

A command declares everything about itself once, in a :class:`Command` named ``COMMAND`` in
its package's ``command.py``: its case model, ``solve`` (case → typed result, SI, no sheet),
``record`` (the result laid out on a sheet: it computes no reported value), its declared
results (:class:`actions_cli.results.ResultSpec`, each with its unit: see
:data:`RESULT_KEYS_DOC`; keys ``<prefix>:<id>`` or ``<prefix>@<item>`` for per-item results),
the results shown in the terminal table, its scope (assumptions and limitations), the
documents it may cite, its starter case and its figures. The runner, ``actions check``,
``actions schema``, ``actions new``, the sheet's scope section and the Python API use only
this object.

The list of commands is :data:`actions_cli.registry.ENTRIES` (one line each); a declaration
is imported only when its command is used, so that ``actions --help`` stays fast.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from actions_cli import registry
from actions_cli.citations import Document

if TYPE_CHECKING:
    from actions_cli.expect import ResultUnits
    from actions_cli.results import PerItemSpec, ResultSpec
    from actions_cli.sheet import CaseSheet

RESULT_KEYS_DOC = """RESULT_KEYS maps each result key to the unit the sheet reports it in: a pint
unit ("kN", "mm", "g0"; "" for a dimensionless result), TEXT for a text result, or a
one-element tuple ("kN",) for a list of quantities. It is the one declaration of a result's
dimension: `expect:` values are checked against it when a file is loaded, and a test checks
every example's results against it."""

MODULES: dict[str, str] = {e.name: e.module for e in registry.ENTRIES}
"""command name → the module that declares it (``COMMAND``), from :data:`actions_cli.registry.ENTRIES`."""


@dataclass(frozen=True)
class Scope:
    """One command's statement of scope, assumptions and limitations (the sheet's page 1 and
    its assumptions and limitations section)."""

    command: str
    title: str
    scope: str  # one line, page 1
    assumptions: tuple[str, ...]
    limitations: tuple[str, ...]
    design_actions: tuple[str, ...]  # the package summary's governing action: the first of these a case gives
    governing_key: str | None  # the text result naming the governing model, if any


@dataclass
class Command:
    """What a calculation command is: everything the runner, the CLI and the API rely on.

    ``build(case)`` is the case's sheet: by default a :class:`~actions_cli.sheet.CaseSheet`
    on which ``record`` lays out ``solve(case)``, then ``figures`` adds the figures (None:
    ``record`` adds them), and the typed result is kept as the sheet's ``solution``. A
    command whose sheet is assembled otherwise gives its own ``build``.
    """

    name: str
    case_model: type
    solve: Callable[[Any], Any]  # validated case → typed frozen result (SI)
    record: Callable[..., Any]  # record(sheet, case, result): the result on the sheet
    results: Mapping[str, ResultSpec]  # the declared results, in sheet order
    summary_keys: tuple[str, ...]  # shown in the terminal table
    scope: Scope
    references: tuple[Document, ...]  # the documents its sheets may cite (actions_cli.citations)
    figures: Callable[..., None] | None = None  # figures(sheet, case, result), when record does not add them
    per_item: tuple[PerItemSpec, ...] = ()  # families of per-item results ("code_load:<id>", "name@<T>s")
    # called with a file's sheets once all its cases are computed (figures that compare cases)
    finish: Callable[[list[CaseSheet]], None] | None = None
    build: Callable[[Any], CaseSheet] = field(default=None)  # type: ignore[assignment]
    # variants of ``scope`` by a sheet's scope key (``"multi-mode"``: a member analysed with its modes)
    variants: Mapping[str, Scope] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.build is None:
            self.build = self._build

    def _build(self, case: Any) -> CaseSheet:
        from actions_cli.sheet import CaseSheet

        sheet = CaseSheet(name=case.name, command=self.name)
        result = self.solve(case)
        self.record(sheet, case, result)
        if self.figures is not None:
            self.figures(sheet, case, result)
        sheet.solution = result
        return sheet

    @property
    def starter(self) -> Mapping[str, Any]:
        """The fields of the case `actions new` writes (the case model's ``STARTER``; empty:
        the required fields are filled with examples)."""
        return getattr(self.case_model, "STARTER", {}) or {}

    @property
    def result_keys(self) -> dict[str, Any]:
        """Result key → the unit it is reported in (:data:`RESULT_KEYS_DOC`)."""
        return {spec.key: spec.unit for spec in self.results.values()}

    @property
    def result_key_prefixes(self) -> dict[str, Any]:
        """ "<prefix>" → unit for the keys "<prefix>:<id>"; "<prefix>@" → unit for "<prefix>@<anything>"."""
        return {spec.declared_prefix: spec.unit for spec in self.per_item}


def load(command: str) -> Command:
    """The declaration of ``command`` (one of :data:`MODULES`)."""
    return importlib.import_module(MODULES[command]).COMMAND


def result_units(command: Command) -> ResultUnits:
    """The declared results of a command (its result keys and per-item prefixes)."""
    from actions_cli.expect import ResultUnits

    return ResultUnits(command.result_keys, command.result_key_prefixes)


def is_result_key(command: Command, key: str) -> bool:
    """Whether ``key`` names a result of the command (including per-code-load keys)."""
    try:
        result_units(command).unit(key)
    except KeyError:
        return False
    return True
