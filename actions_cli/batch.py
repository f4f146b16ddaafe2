"""Many input files at once: the same work on each, in worker processes, results in order.

:func:`ordered` gives ``work(item)`` for every item, the results in the order of
the items, whatever order the workers finish in, so that a run with ``--jobs N`` prints and
writes exactly what a serial run does. The work function and its items must be picklable
(a module-level function; paths, bytes, plain data); so must its results. With one job, or
one item, it runs in this process, without a pool.

Workers ignore Ctrl-C: the main process handles interrupts (it kills the workers and
cleans up, :mod:`actions_cli.interrupts`), so a worker never prints a traceback. A worker
that dies (the out-of-memory killer, SIGKILL, a crash in native code) fails the run at once
with :class:`WorkerDied`, naming the file it was computing, instead of waiting for a result
that never comes. The calculation commands, ``actions check``, ``actions package`` (and any
later batch command) use this module.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any, TypeVar

from actions_cli import interrupts
from actions_cli.errors import CalculationError

T = TypeVar("T")
R = TypeVar("R")


def cpu_count() -> int:
    """The CPUs this process may run on (the default of ``--jobs``)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


class WorkerDied(CalculationError):
    """A worker process ended without giving its result back (exit code 1)."""


_STARTED, _DONE = 1, 2
_state: Any = None  # in a worker: the shared state of every item (0, _STARTED, _DONE)


def _worker_init(state) -> None:
    global _state  # noqa: PLW0603 - the one per-process handle of the shared array
    _state = state
    interrupts.worker_signals()


def _call(work: Callable[[T], R], index: int, item: T) -> R:
    _state[index] = _STARTED
    result = work(item)
    _state[index] = _DONE
    return result


def _name(item: Any) -> str:
    """The file an item is about: the item, or its first element (a path)."""
    return str(item[0] if isinstance(item, tuple) else item)


@contextmanager
def ordered(work: Callable[[T], R], items: Sequence[T], jobs: int) -> Iterator[Iterator[R]]:
    """A context giving ``work(item)`` for each item, in the order of ``items``, computed on up
    to ``jobs`` worker processes. The workers start on entering (before a progress bar's
    thread, so that no thread is running when they are forked) and are stopped on leaving,
    whether the results were all read or not (an error, an interrupt). A worker that dies
    raises :class:`WorkerDied` naming the files that were being computed (an item is a path,
    or a tuple whose first element is one)."""
    jobs = min(jobs, len(items))
    if jobs <= 1:
        yield map(work, items)
        return
    from concurrent.futures import ProcessPoolExecutor  # here: a serial run never loads them
    from concurrent.futures.process import BrokenProcessPool

    context = interrupts.worker_context()
    state = context.Array("b", len(items), lock=False)
    pool = ProcessPoolExecutor(jobs, mp_context=context, initializer=_worker_init, initargs=(state,))
    try:
        with interrupts.workers_starting():  # the workers are forked by the first submit
            futures = [pool.submit(_call, work, i, item) for i, item in enumerate(items)]

        def results() -> Iterator[R]:
            for future in futures:
                try:
                    yield future.result()
                except BrokenProcessPool:
                    lost = [_name(item) for i, item in enumerate(items) if state[i] == _STARTED]
                    files = " or ".join(lost) or "a file"
                    raise WorkerDied(
                        f"a worker process died while computing {files} (killed, out of memory, or crashed); "
                        "nothing was written"
                    ) from None

        yield results()
        pool.shutdown(wait=True)  # every result read (or the block left normally): the workers end by themselves
    finally:
        interrupts.stop_workers(pool)  # after an error or an interrupt: at once
