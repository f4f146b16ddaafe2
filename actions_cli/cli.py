"""The `actions` command line (Typer). Thin: parse options, call the runner, print, exit.

Heavy modules (pint, numpy, matplotlib, jinja2, pydantic) are imported inside the
commands, never at module level, so `actions --help` starts quickly.
"""

from __future__ import annotations

from pathlib import Path

import typer

from actions_cli import registry

EXIT_OK, EXIT_FAILED, EXIT_INPUT = 0, 1, 2

app = typer.Typer(
    name="actions",
    help="Seismic, impact and pier-collision actions and response spectra from the unified acceleration–velocity–"
    "displacement model, with calculation sheets (Markdown, HTML and PDF).",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)

FILES = typer.Argument(
    ...,
    help="YAML case files, or folders: the case files for this command found in them (as `actions check` searches).",
    show_default=False,
)
OUT = typer.Option(Path("reports"), "-o", "--out", help="Folder for the reports.")
REPORT_FORMATS = ("md", "html", "pdf")
"""The report formats, in the order written; `--format` takes a comma-separated list or "none"."""
DEFAULT_FORMATS = ("md", "html")
FORMAT = typer.Option(
    ",".join(DEFAULT_FORMATS),
    "--format",
    help=f"Report formats: a comma-separated list of {', '.join(REPORT_FORMATS)}; or none.",
)
JSON = typer.Option(False, "--json", help="Print machine-readable results on stdout (and nothing else).")
QUIET = typer.Option(False, "--quiet", "-q", help="Print nothing but errors.")
DEBUG = typer.Option(False, "--debug", help="Show Python tracebacks of internal errors.")
JOBS = typer.Option(
    None,
    "--jobs",
    "-j",
    min=1,
    help="Worker processes computing and rendering the files (default: the number of CPUs; 1: serial). "
    "The output is the same whatever the number.",
    show_default=False,
)


def _jobs(jobs: int | None) -> int:
    from actions_cli import batch

    return jobs if jobs is not None else batch.cpu_count()


def _stderr():
    from actions_cli.console import console

    return console(stderr=True, highlight=False, soft_wrap=True)


def _formats(text: str) -> tuple[str, ...]:
    parts = tuple(p.strip().lower() for p in text.split(",") if p.strip())
    if parts == ("none",):
        return ()
    bad = [p for p in parts if p not in REPORT_FORMATS]
    if bad or not parts:
        raise typer.BadParameter(
            f"expected a comma-separated list of {', '.join(REPORT_FORMATS)}, or none; got {text!r}",
            param_hint="--format",
        )
    return parts


def _fail_input(problems) -> None:
    err = _stderr()
    for p in problems:
        err.print(f"error: {p}", markup=False)
    raise typer.Exit(EXIT_INPUT)


def _guard(debug: bool, body) -> None:
    """Run ``body`` turning input, output and calculation errors into messages and exit codes;
    SIGTERM is handled like SIGINT (temporaries removed, no traceback)."""
    from actions_cli import interrupts
    from actions_cli.errors import CalculationError, InputError
    from actions_cli.report.writer import OutputError

    try:
        with interrupts.handled():
            body()
    except typer.Exit:
        raise
    except InputError as exc:
        _fail_input(exc.problems)
    except OutputError as exc:
        _stderr().print(f"error: {exc}", markup=False)
        raise typer.Exit(exc.exit_code) from None
    except CalculationError as exc:
        _stderr().print(f"calculation failed: {exc}", markup=False)
        raise typer.Exit(EXIT_FAILED) from None
    except interrupts.Terminated:
        raise typer.Exit(143) from None
    except KeyboardInterrupt:
        raise typer.Exit(130) from None
    except Exception as exc:  # an internal error: a bug to report, not bad input
        if debug:
            raise
        _stderr().print(
            f"internal error: {type(exc).__name__}: {exc} (run with --debug for the traceback)", markup=False
        )
        raise typer.Exit(EXIT_FAILED) from None


def _calculate(
    command: str, paths: list[Path], out: Path, fmt: str, as_json: bool, quiet: bool, debug: bool, jobs: int | None
) -> None:
    formats = _formats(fmt)

    def body() -> None:
        import time
        from functools import partial

        from actions_cli import runner
        from actions_cli.report import terminal, writer

        start = time.perf_counter()
        files = runner.case_files(paths, command)
        runner.check_stems(files)
        loaded = runner.load_files(files, command)
        progress = partial(terminal.progress, hidden=quiet)
        results, written = runner.run(loaded, out, formats, progress, _jobs(jobs))
        if as_json:
            writer.write_stdout(runner.dumps([runner.to_json(lf, s) for lf, s in results]) + "\n")
        elif not quiet:  # the tables, then the warnings under them (in --json they are in the JSON)
            for lf, sheets in results:
                terminal.results_table(lf, sheets)
            terminal.warnings(results)
        if not quiet and written:
            sheets_written = [p for p in written if p.suffix in (".md", ".html", ".pdf")]
            _stderr().print("wrote " + ", ".join(str(p) for p in sheets_written), markup=False)
        if not quiet and len(results) > 1:
            terminal.summary(results, time.perf_counter() - start)

    _guard(debug, body)


def _register(command: str, summary: str) -> None:
    def run(
        files: list[Path] = FILES,
        out: Path = OUT,
        format: str = FORMAT,
        json: bool = JSON,
        quiet: bool = QUIET,
        jobs: int | None = JOBS,
        debug: bool = DEBUG,
    ) -> None:
        _calculate(command, files, out, format, json, quiet, debug, jobs)

    run.__doc__ = summary
    app.command(name=command, help=summary)(run)


for _entry in registry.ENTRIES:  # the commands are imported only when run
    _register(_entry.name, _entry.help)


@app.command()
def check(
    paths: list[Path] | None = typer.Argument(
        None,
        help="Case files or folders (default: examples/). Hidden folders, virtual environments and "
        "node_modules are not searched unless named.",
    ),
    allow_empty: bool = typer.Option(
        False, "--allow-empty", help="Accept files without an expect: block (by default they fail the check)."
    ),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="Print nothing when every check passes."),
    verbose: bool = typer.Option(
        False, "--verbose", "-v", help="Print every file's table of results (by default only failing files')."
    ),
    jobs: int | None = JOBS,
    debug: bool = DEBUG,
) -> None:
    """Re-run case files and compare their results with their `expect:` blocks."""

    def body() -> None:
        from functools import partial

        from actions_cli import check as chk
        from actions_cli.report import terminal

        progress = partial(terminal.progress, hidden=quiet, unit="files")
        report = chk.run(list(paths) if paths else [Path("examples")], allow_empty, _jobs(jobs), progress)
        terminal.check_table(report, quiet, verbose)
        if report.problems:
            _fail_input(report.problems)
        if report.failed:
            raise typer.Exit(EXIT_FAILED)

    _guard(debug, body)


@app.command()
def package(
    paths: list[Path] = typer.Argument(
        ..., help="Case files or folders (any mix of commands), and optionally a package.yaml for the cover."
    ),
    out: Path = typer.Option(..., "-o", "--out", help="The package to write: FILE.pdf or FILE.html."),
    quiet: bool = QUIET,
    debug: bool = DEBUG,
    jobs: int | None = JOBS,
) -> None:
    """Bind many case files into one calculation package (cover, contents, summary, every sheet,
    the input files and the verification of their expect: blocks)."""

    def body() -> None:
        from actions_cli import package as pkg

        built, written = pkg.run(list(paths), out, _jobs(jobs))
        failed = len(built.outcomes) - built.met
        if not quiet:
            _stderr().print(f"wrote {written}: {built.met} of {len(built.outcomes)} expectations met", markup=False)
        if failed:
            _stderr().print(f"error: {failed} expectations not met (see appendix B of {written})", markup=False)
            raise typer.Exit(EXIT_FAILED)

    _guard(debug, body)


def _command_names() -> list[str]:
    return list(registry.NAMES)


def _known_command(name: str | None) -> str | None:
    if name is not None and name not in _command_names():
        raise typer.BadParameter(f"expected one of {', '.join(_command_names())}; got {name!r}", param_hint="COMMAND")
    return name


@app.command()
def schema(
    command: str | None = typer.Argument(
        None, help="The command whose case files the schema describes.", show_default=False
    ),
    out: Path | None = typer.Option(
        None, "-o", "--out", help="File to write (with --all: the folder); default: stdout.", show_default=False
    ),
    every: bool = typer.Option(False, "--all", help="Write the schema of every command into the folder -o DIR."),
    debug: bool = DEBUG,
) -> None:
    """Write the JSON Schema (2020-12) of a command's case files, for editors (README: "Editor support")."""
    _known_command(command)
    if every == (command is not None):
        raise typer.BadParameter("give a COMMAND, or --all with -o DIR", param_hint="COMMAND")
    if every and out is None:
        raise typer.BadParameter("--all writes one file per command: give the folder with -o DIR", param_hint="-o")

    def body() -> None:
        from actions_cli import schema as sc

        from actions_cli.report import writer

        names = _command_names() if every else [command]
        if out is None:
            writer.write_stdout(sc.dumps(sc.case_file_schema(names[0])))
            return
        written = sc.write(names, out, folder=every)
        _stderr().print("wrote " + ", ".join(map(str, written)), markup=False)

    _guard(debug, body)


@app.command()
def new(
    command: str = typer.Argument(..., help="The command the case file is for.", show_default=False),
    file: Path | None = typer.Argument(
        None, help="File to write (never overwritten); default: stdout.", show_default=False
    ),
    debug: bool = DEBUG,
) -> None:
    """Write a commented starter case file (every field, its unit and default) that runs as it is."""
    _known_command(command)

    def body() -> None:
        from actions_cli import starter
        from actions_cli.report import writer

        if file is not None:  # checked before the starter case is computed
            writer.refuse_special(file)
        text = starter.starter(command)
        if file is None:
            writer.write_stdout(text)
            return
        starter.write_new(file, text)
        _stderr().print(f"wrote {file}: run it with `actions {command} {file}`", markup=False)

    _guard(debug, body)


@app.callback(invoke_without_command=True)
def _root(
    ctx: typer.Context,
    version: bool = typer.Option(False, "--version", help="Show the version and exit.", is_eager=True),
) -> None:
    if version:
        from actions_cli import __version__

        typer.echo(f"actions-cli {__version__}")
        raise typer.Exit()
    if ctx.invoked_subcommand is None:
        typer.echo(ctx.get_help())
        raise typer.Exit(EXIT_INPUT)


BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
"""Thread counts of numpy's linear-algebra library, set to one unless the user set them: the
matrices here are small (a member's finite-element model has a few hundred degrees of freedom),
where a second thread costs more than it gives, and a batch's worker processes already use every
CPU; threads spinning against each other made one eigen-solution several times slower on a
loaded 2-CPU machine."""


PYDANTIC_PLUGINS = "PYDANTIC_DISABLE_PLUGINS"
"""Set to ``__all__`` unless the user set it: pydantic otherwise looks for plugins in the
entry points of every installed distribution when it builds the first model (reading their
metadata, about a tenth of the time of a run that writes no report on a machine with many
packages); the command line uses none."""


def main() -> None:
    """Console-script entry point. Once the command has finished, SIGINT and SIGTERM are
    ignored, so an interrupt during interpreter shutdown prints nothing."""
    import os

    for name in BLAS_THREADS:  # read when numpy is first imported, which is later
        os.environ.setdefault(name, "1")
    os.environ.setdefault(PYDANTIC_PLUGINS, "__all__")
    from actions_cli import interrupts

    interrupts.CONSOLE.set()
    try:
        app()
    finally:
        interrupts.ignore()
