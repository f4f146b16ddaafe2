"""The terminal consoles (rich) every message, table and progress bar is printed with.

Text printed through them is made :func:`actions_cli.errors.printable` first: a file name,
or any other text from the input, cannot move the cursor or forge a line of the terminal or
of a CI log.
"""

from __future__ import annotations

from typing import Any

from rich.console import Console

from actions_cli.errors import printable


class SafeConsole(Console):
    """A rich Console whose ``print`` escapes control characters in the text it is given."""

    def print(self, *objects: Any, **kwargs: Any) -> None:
        super().print(*(printable(o) if isinstance(o, str) else o for o in objects), **kwargs)


def console(stderr: bool = False, **kwargs: Any) -> SafeConsole:
    """A console on stdout (or ``stderr``)."""
    return SafeConsole(stderr=stderr, **kwargs)
