"""The import layers of the package, checked on the source (ast), so a change that breaks them
fails in CI:

    citations ← base ← mechanics ← provisions ← cases ← drawing ← commands ← report ← app

A module may import modules of its own layer and of the layers before it, never after.
``citations`` (the registered documents and the Ref value type) is at the bottom and imports
nothing of the package, so that every module, a formula's included, can cite.
``drawing`` is ``report/figures/`` (arrays in, SVG out), which the commands' figures call;
the rest of ``report/`` lays out finished sheets. Imports inside functions count; imports
under ``if TYPE_CHECKING:`` count too (as type-only edges). There is no import cycle between
modules. An exception is listed in :data:`ALLOWED` with its reason.
"""

from __future__ import annotations

import ast
import functools
import itertools
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "actions_cli"

LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("citations", ("actions_cli.citations",)),
    (
        "base",
        (
            "actions_cli",
            "actions_cli.cache",
            "actions_cli.constants",
            "actions_cli.discovery",
            "actions_cli.errors",
            "actions_cli.formula",
            "actions_cli.interrupts",
            "actions_cli.records",
            "actions_cli.registry",
            "actions_cli.slugs",
            "actions_cli.units",
            "actions_cli.yamlio",
        ),
    ),
    ("mechanics", ("actions_cli.mechanics",)),
    ("provisions", ("actions_cli.provisions",)),
    ("cases", ("actions_cli.cases", "actions_cli.expect")),
    ("drawing", ("actions_cli.report.figures",)),
    ("commands", ("actions_cli.commands", "actions_cli.sheet", "actions_cli.results")),
    ("report", ("actions_cli.report",)),
    (
        "app",
        (
            "actions_cli.__main__",
            "actions_cli.api",
            "actions_cli.batch",
            "actions_cli.check",
            "actions_cli.cli",
            "actions_cli.package",
            "actions_cli.runner",
            "actions_cli.schema",
            "actions_cli.starter",
        ),
    ),
)

ALLOWED: dict[tuple[str, str], str] = {
    # (importer, imported): why
    ("actions_cli", "actions_cli.api"): "the lazy attributes (from actions_cli import impact), loaded on first use",
    (
        "actions_cli.__main__",
        "actions_cli.cli",
    ): "`python -m actions_cli` runs the CLI: the entry point, imports nothing else",
    ("actions_cli.report.figures.sweep", "actions_cli.commands.impact.sweep"): (
        "type annotation only (TYPE_CHECKING): the figure draws the sweep's data object"
    ),
    ("actions_cli.report.figures.seismic", "actions_cli.commands.seismic.unified"): (
        "type annotation only (TYPE_CHECKING): the figure draws the unified view's data object"
    ),
}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _layer(module: str) -> int:
    best, best_len = None, -1
    for i, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > best_len:
                best, best_len = i, len(prefix)
    assert best is not None, f"{module} is in no layer: add it to LAYERS in tests/test_layers.py"
    return best


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _imports(module: str, path: Path, known: set[str]) -> set[str]:
    """The package's modules that ``module`` imports (anywhere in its source)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            names = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names]
        else:
            continue
        for name in names:
            found = name
            while found and found not in known:  # a name imported from a module: the module
                found = found.rpartition(".")[0]
            if found.startswith("actions_cli") and found != module:
                out.add(found)
    return out


@functools.lru_cache(maxsize=1)
def _graph() -> dict[str, set[str]]:
    """Module → the package modules it imports (parsed once a test process; not to be changed)."""
    modules = _modules()
    known = set(modules)
    return {m: _imports(m, p, known) for m, p in modules.items()}


def test_every_module_has_a_layer():
    for module in _modules():
        _layer(module)


def test_imports_go_down_the_layers():
    wrong = []
    for module, imported in _graph().items():
        for other in sorted(imported):
            if other == "actions_cli":  # the package itself (its version): base
                continue
            if _layer(other) > _layer(module) and (module, other) not in ALLOWED:
                wrong.append(f"{module} ({LAYERS[_layer(module)][0]}) imports {other} ({LAYERS[_layer(other)][0]})")
    assert not wrong, "imports up the layers:\n" + "\n".join(wrong)


def test_citations_import_nothing_of_the_package():
    assert _graph()["actions_cli.citations"] == set()


def test_no_command_imports_another_commands_private_module():
    wrong = []
    for module, imported in _graph().items():
        if not module.startswith("actions_cli.commands."):
            continue
        own = module.split(".")[2]
        for other in imported:
            parts = other.split(".")
            private = len(parts) > 3 and parts[1] == "commands" and parts[2] != own and parts[3].startswith("_")
            if private and (module, other) not in ALLOWED:
                wrong.append(f"{module} imports {other}")
    assert not wrong, "\n".join(wrong)


def test_no_import_cycles():
    graph = {m: {o for o in imp if (m, o) not in ALLOWED and o != "actions_cli"} for m, imp in _graph().items()}
    # a package imports its own submodules: that is not a cycle through the package
    cycles = []
    state: dict[str, int] = {}

    def visit(m: str, stack: list[str]) -> None:
        state[m] = 1
        stack.append(m)
        for o in sorted(graph.get(m, ())):
            if m.startswith(o + "."):  # a module importing its parent package
                continue
            if state.get(o) == 1:
                cycle = stack[stack.index(o) :] + [o]
                if not any(a.startswith(b + ".") or b.startswith(a + ".") for a, b in itertools.pairwise(cycle)):
                    cycles.append(" → ".join(cycle))
            elif o not in state:
                visit(o, stack)
        stack.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [])
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


def test_no_formula_is_defined_in_a_command():
    """Equations live in mechanics/ (the paper, structural mechanics) or provisions/ (a code's),
    where they are pure and walked by the formula tests; a command only sequences and records them."""
    import importlib

    from actions_cli.formula import Formula, Piecewise

    defined = []
    for module_name in _modules():
        if not module_name.startswith("actions_cli.commands"):
            continue
        module = importlib.import_module(module_name)
        for attr, obj in vars(module).items():
            formulas = [b.formula for b in obj.branches] if isinstance(obj, Piecewise) else [obj]
            for f in formulas:
                if isinstance(f, Formula) and f.func.__module__.startswith("actions_cli.commands"):
                    defined.append(f"{module_name}.{attr}")
    assert not defined, defined
