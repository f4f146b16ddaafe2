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
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

R = TypeVar("R")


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


# --- worker processes a signal can stop ---------------------------------------------------
def worker_context():
    """Fork where it is safe and cheap (Linux: the workers inherit the loaded modules); spawn
    elsewhere (macOS and Windows), where the items are pickled to fresh interpreters."""
    import multiprocessing  # here: a serial run never loads it

    if sys.platform.startswith("linux"):
        return multiprocessing.get_context("fork")
    return multiprocessing.get_context("spawn")


def stop_workers(pool) -> None:
    """Stop the workers now (a dead worker, an error or an interrupt): nothing more is computed."""
    processes = list((pool._processes or {}).values())  # the executor has no public kill
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.kill()
    for process in processes:
        process.join()


def worker_signals() -> None:
    """In a worker process: Ctrl-C (which a terminal sends to the whole process group) is left
    to the main process, and SIGTERM ends the worker (the main process cleans up). The worker
    was started with Ctrl-C held back (:func:`workers_starting`): it is let through once ignored."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


@contextmanager
def workers_starting() -> Iterator[None]:
    """Ctrl-C held back (blocked: delivered when the block ends, not lost) while worker processes
    are started, which happens in a pool's ``submit``: a worker inherits the block, so a Ctrl-C
    to the process group cannot reach it before :func:`worker_signals` has set it ignored (it
    printed the start of a traceback, "Process ForkProcess-2:", when it came in between)."""
    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not threading.main_thread():
        yield
        return
    held = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)


def isolated(func: Callable[..., R], *args: Any) -> R:
    """``func(*args)`` computed in a worker process of its own, for work that cannot be
    interrupted where it runs (the Typst compiler, native code that does not return to Python
    for many seconds): Ctrl-C or SIGTERM in this process stops it at once (the worker is
    killed). ``func``, its arguments and its result (or exception) must be picklable. In a
    worker process already (a batch job, killed with its batch) or outside the main thread it
    is simply called."""
    from concurrent.futures import ProcessPoolExecutor
    from concurrent.futures.process import BrokenProcessPool

    from actions_cli.errors import CalculationError

    import multiprocessing

    if multiprocessing.parent_process() is not None or threading.current_thread() is not threading.main_thread():
        return func(*args)
    pool = ProcessPoolExecutor(1, mp_context=worker_context(), initializer=worker_signals)
    try:
        with workers_starting():
            future = pool.submit(func, *args)
        result = future.result()
    except BrokenProcessPool:
        raise CalculationError("a worker process died (killed, out of memory, or crashed)") from None
    finally:
        stop_workers(pool)
    return result
