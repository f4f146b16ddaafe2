"""Ctrl-C (SIGINT) and SIGTERM stop a run cleanly: temporaries removed, no traceback.

SIGTERM is raised as :class:`Terminated`, a :class:`KeyboardInterrupt`, so the same clean-up
runs for both (exit codes 130 and 143). Python may deliver a signal inside a weak-reference
callback or a ``__del__`` (matplotlib runs many), where the exception cannot propagate: Python
would print "Exception ignored … KeyboardInterrupt" and carry on. :func:`handled` keeps such
an interrupt instead, and :func:`checkpoint` (after each case and figure, and before the
reports are renamed into place) raises it. Once a run is over, :func:`ignore` makes late
signals do nothing, so interpreter shutdown prints nothing either.
"""

from __future__ import annotations

import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C so that the same clean-up runs."""


_pending: list[type[BaseException]] = []  # interrupts swallowed where they could not propagate
CONSOLE = threading.Event()  # set by the console entry point: a finished run then ignores signals


def _on_sigterm(signum, frame) -> None:
    raise Terminated


def checkpoint() -> None:
    """Raise an interrupt that arrived where it could not propagate, if any."""
    if _pending:
        kind = _pending[0]
        _pending.clear()
        raise kind


@contextmanager
def handled() -> Iterator[None]:
    """SIGTERM raises :class:`Terminated`; interrupts Python could only report as "ignored"
    are kept for :func:`checkpoint`. On exit the previous handlers come back, or, in the
    console process (:data:`CONSOLE`), signals are ignored from then on."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous_hook = sys.unraisablehook

    def keep(unraisable) -> None:
        if unraisable.exc_type is not None and issubclass(unraisable.exc_type, KeyboardInterrupt):
            _pending.append(unraisable.exc_type)
        else:
            previous_hook(unraisable)

    _pending.clear()
    previous_term = signal.signal(signal.SIGTERM, _on_sigterm)
    sys.unraisablehook = keep
    try:
        yield
    finally:
        if CONSOLE.is_set():
            ignore()
        sys.unraisablehook = previous_hook
        if not CONSOLE.is_set():
            signal.signal(signal.SIGTERM, previous_term)
        _pending.clear()


def ignore() -> None:
    """From now on SIGINT and SIGTERM do nothing (the run is over: nothing left to stop)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
