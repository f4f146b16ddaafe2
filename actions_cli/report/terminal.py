"""Terminal output with rich: results tables (stdout), progress and the check table."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn
from rich.table import Table

from actions_cli.sheet import value_text


@contextmanager
def progress(total: int, hidden: bool, label: str = "computing") -> Iterator[Callable[[str], None]]:
    """A progress bar over ``total`` cases on stderr, shown only when stderr is a terminal and
    there is more than one case (never with --quiet); yields ``advance(case_name)``."""
    console = Console(stderr=True)
    if hidden or total < 2 or not console.is_terminal:
        yield lambda name: None
        return
    columns = (TextColumn("{task.description}", markup=False), BarColumn(), MofNCompleteColumn())
    bar = Progress(*columns, console=console, transient=True)
    with bar:
        task = bar.add_task(label, total=total)
        yield lambda name: bar.update(task, advance=1, description=f"{label}: {name[:40]}")


def results_table(loaded, sheets) -> None:
    """The key results of each case of one file."""
    table = Table(title=f"{loaded.path} — actions {loaded.command}", title_justify="left")
    table.add_column("case")
    keys = list(loaded.definition.summary_keys)
    labels = {}
    for s in sheets:
        for k in keys:
            if k in s.results:
                labels.setdefault(k, s.results[k].label)
    keys = [k for k in keys if k in labels]
    for k in keys:
        table.add_column(labels[k], justify="right")
    table.add_column("warnings", justify="right")
    for s in sheets:
        row = [s.name] + [value_text(s.results[k].value) if k in s.results else "—" for k in keys]
        table.add_row(*row, str(len(s.warnings)) if s.warnings else "")
    Console(highlight=False).print(table)


def check_table(report, quiet: bool) -> None:
    """The pass/fail table of `actions check` and its summary line."""
    out = Console(highlight=False)
    err = Console(stderr=True, highlight=False, soft_wrap=True)
    if not quiet and report.outcomes:
        table = Table(title="actions check", title_justify="left")
        for col in ("file", "case", "result", "expected", "got", ""):
            table.add_column(col)
        for o in report.outcomes:
            verdict = "[green]pass[/]" if o.ok else "[bold red]FAIL[/]"
            table.add_row(Path(o.file).name, o.case, o.key, o.expected, o.got, verdict)
        out.print(table)
    for f in report.failures:
        err.print(f"calculation failed: {f}", markup=False)
    for f in report.files_without_expect:
        if not report.allow_empty:
            err.print(f"{f}: no expect: block (use --allow-empty to accept files without expectations)", markup=False)
    for c in report.cases_without_expect:
        if not quiet:
            err.print(f"note: no expect: block in {c}", markup=False)
    if quiet and not report.failed and not report.problems:
        return
    passed = sum(o.ok for o in report.outcomes)
    failed = len(report.outcomes) - passed + len(report.failures)
    out.print(
        f"checked {report.files} files: {passed} expectations met, {failed} not met"
        + (f", {len(report.problems)} input problems" if report.problems else ""),
        markup=False,
    )
