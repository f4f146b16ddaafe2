"""The calculation commands: each turns a validated case into a calculation sheet.

A command module provides ``COMMAND`` (its name), ``RESULT_KEYS`` (the stable result keys of
DESIGN.md, each with its unit: see :data:`RESULT_KEYS_DOC`), optionally ``RESULT_KEY_PREFIXES``
(keys ``<prefix>:<id>``, same form), ``SUMMARY_KEYS`` (the results shown in the terminal
table), ``CASE_MODEL`` (the pydantic case model) and ``build(case) -> CaseSheet``. Modules
are imported on demand so that ``actions --help`` stays fast.
"""

from __future__ import annotations

import importlib
from types import ModuleType
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from actions_cli.expect import ResultUnits

TEXT = None
"""The declared unit of a text result (an earthquake design category, a governing model)."""

RESULT_KEYS_DOC = """RESULT_KEYS maps each result key to the unit the sheet reports it in: a pint
unit ("kN", "mm", "g0"; "" for a dimensionless result), TEXT for a text result, or a
one-element tuple ("kN",) for a list of quantities. It is the one declaration of a result's
dimension: `expect:` values are checked against it when a file is loaded, and a test checks
every example's results against it."""

MODULES = {
    "impact": "actions_cli.commands.impact",
    "seismic": "actions_cli.commands.seismic",
    "pier-collision": "actions_cli.commands.pier_collision",
}


def load(command: str) -> ModuleType:
    """The module implementing ``command`` (one of MODULES)."""
    return importlib.import_module(MODULES[command])


def result_units(module: ModuleType) -> ResultUnits:
    """The declared results of a command module (RESULT_KEYS and RESULT_KEY_PREFIXES)."""
    from actions_cli.expect import ResultUnits

    return ResultUnits(module.RESULT_KEYS, getattr(module, "RESULT_KEY_PREFIXES", {}))


def is_result_key(module: ModuleType, key: str) -> bool:
    """Whether ``key`` names a result of the command (including per-code-load keys)."""
    try:
        result_units(module).unit(key)
    except KeyError:
        return False
    return True
