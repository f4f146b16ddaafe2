"""Every referenced equation (Formula) is well formed and dimensionally consistent.

Walks every Formula in the impact, member, 2DOF and pier-collision modules and the code
modules other than AS 1170.4 (whose formulas, with the seismic spectrum's, are walked in
test_formula_walk_seismic.py): the placeholders of its substitution have units, its LaTeX
converts to MathML, and its function, called with pint quantities in its declared units,
returns a quantity in its declared result unit.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil

import latex2mathml.converter
import pytest

from actions_cli import units
from actions_cli.formula import Formula, Piecewise

PACKAGES = ("actions_cli.mechanics", "actions_cli.provisions", "actions_cli.commands")
SEISMIC = (
    "actions_cli.mechanics.spectrum",
    "actions_cli.provisions.as1170_4",
    "actions_cli.commands.seismic",
)
"""Walked with the seismic refactor's own test (g as a display unit only)."""


def _formulas():
    found = {}
    for name in PACKAGES:
        package = importlib.import_module(name)
        for info in pkgutil.walk_packages(package.__path__, name + "."):
            if info.name.startswith(SEISMIC):
                continue
            module = importlib.import_module(info.name)
            for attr, obj in vars(module).items():
                if isinstance(obj, Piecewise):
                    for i, branch in enumerate(obj.branches):
                        found.setdefault(id(branch.formula), (f"{info.name}.{attr}[{i}]", branch.formula))
                elif isinstance(obj, Formula):
                    found.setdefault(id(obj), (f"{info.name}.{attr}", obj))
    return sorted(found.values(), key=lambda item: item[0])


FORMULAS = _formulas()


def test_the_walk_finds_the_formulas():
    names = {name.rsplit(".", 1)[-1] for name, _ in FORMULAS}
    assert len(FORMULAS) >= 40
    assert {"target_velocity", "peak_force_cap", "dashpot_coefficient", "annex_c_force"} <= names


@pytest.mark.parametrize("name, f", FORMULAS, ids=[n for n, _ in FORMULAS])
def test_placeholders_have_units_and_latex_parses(name, f):
    assert set(f.placeholders) <= set(f.units), name
    assert set(f.units) <= set(inspect.signature(f.func).parameters), name
    for text in (f.latex, f.substitute({p: "1" for p in f.placeholders})):
        assert "<math" in latex2mathml.converter.convert(text), name


@pytest.mark.parametrize("name, f", FORMULAS, ids=[n for n, _ in FORMULAS])
def test_units_are_consistent(name, f):
    ureg = units.registry()
    # distinct magnitudes, so that no difference such as L − a vanishes by accident
    values = {p: ureg.Quantity(1.1 + 0.37 * i, f.units[p] or "dimensionless") for i, p in enumerate(f.units)}
    result = f.func(**values)
    quantity = result if isinstance(result, ureg.Quantity) else ureg.Quantity(result, "dimensionless")
    assert quantity.check(ureg.Quantity(1.0, f.result_unit or "dimensionless").dimensionality), (
        f"{name}: {quantity.units} is not {f.result_unit}"
    )
