"""Error types shared by the whole package (no I/O, no heavy imports)."""

from __future__ import annotations

import re
from dataclasses import dataclass


QUIET_WARNINGS = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)
"""Warnings that say nothing about a case (library notices): never put on a sheet."""


class ProvisionLookupError(ValueError):
    """A value asked of a code table does not exist there (unknown location, class, probability).

    The message names the table or clause, so the command layer can attach the key path.
    """


class CalculationError(RuntimeError):
    """A calculation could not be completed for valid input (exit code 1)."""


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input file: where it is and what is wrong."""

    file: str
    line: int | None
    path: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line else self.file
        return f"{where}: {self.path}: {self.message}" if self.path else f"{where}: {self.message}"


class InputError(Exception):
    """Bad input (usage, YAML, validation): one or more problems, exit code 2."""

    def __init__(self, problems: list[Problem]):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


MAX_ECHO = 80
"""Most characters of the user's input a message repeats (longer values are cut)."""


def shown(value: object) -> str:
    """``value`` as a message shows it: text quoted, at most MAX_ECHO characters of it; YAML's
    true, false and null as YAML writes them."""
    if isinstance(value, bool) or value is None:
        return {True: "true", False: "false", None: "null"}[value]
    if isinstance(value, str):
        if len(value) <= MAX_ECHO:
            return repr(value)
        return repr(value[: MAX_ECHO - 20] + "…") + f" ({len(value)} characters)"
    try:
        text = repr(value)
    except ValueError:  # an int beyond Python's int-to-string limit
        return "a number too long to show"
    return text if len(text) <= MAX_ECHO else text[: MAX_ECHO - 20] + f"… ({len(text)} characters)"


_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069\ud800-\udfff]")


def printable(text: str) -> str:
    """``text`` as the terminal (and a CI log) is to show it: every control character (line
    breaks, ESC, ...), bidirectional control and lone surrogate written as an escape such as
    ``\\x1b`` or ``\\u202e``, so that a file name can neither move the cursor, erase or forge
    a line, nor reverse the text after it."""
    return _UNPRINTABLE.sub(lambda m: ascii(m.group())[1:-1], text)
