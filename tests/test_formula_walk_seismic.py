"""Every Formula of the seismic core is dimensionally consistent.

Walks the formulas of ``mechanics/spectrum.py`` and ``provisions/as1170_4.py`` (module
attributes and the branches of their piecewise formulas), calls each with pint Quantities in
its declared ``units`` and checks that the result converts to ``result_unit`` with the same
number as the call on SI floats, so no acceleration is silently "in g". Empirical formulas
(``empirical=True``, e.g. T1 = 1.25 kt hn^0.75 of AS 1170.4–2007 Cl 6.2.3) are inconsistent by
nature and are checked with magnitudes only.
"""

from __future__ import annotations

import re
import warnings

import numpy as np
import pytest

from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.formula import Formula, Piecewise
from actions_cli.mechanics import spectrum
from actions_cli.provisions import as1170_4
from actions_cli.units import registry

MODULES = (spectrum, as1170_4)

#: Argument values (SI magnitudes) that every formula accepts; arrays for the per-level ones.
VALUES = {
    "weights": np.array([2.0e6, 1.5e6, 1.0e6]),
    "heights": np.array([4.0, 7.5, 11.0]),
    "k": 1.4,
    "g": STANDARD_GRAVITY,
    "pgv_per_z": spectrum.PAPER_PGV_PER_Z,
}
DEFAULT = 0.7


def _formulas() -> dict[str, Formula]:
    found: dict[str, Formula] = {}
    for module in MODULES:
        for obj in vars(module).values():
            if isinstance(obj, Formula):
                found[f"{module.__name__.rsplit('.', 1)[-1]}.{obj.name}"] = obj
            elif isinstance(obj, Piecewise):
                for branch in obj.branches:
                    found[f"{module.__name__.rsplit('.', 1)[-1]}.{branch.formula.name}"] = branch.formula
    return found


FORMULAS = _formulas()


def test_the_walk_finds_the_formulas():
    # the seismic core's formulas, including the branches of Table 6.4 and Eq. (1a)–(1c)
    assert len(FORMULAS) >= 35
    for name in ("as1170_4.shape_factor_velocity", "spectrum.trilinear_displacement", "spectrum.rsa_from_rsv"):
        assert name in FORMULAS


@pytest.mark.parametrize("name", sorted(FORMULAS))
def test_every_argument_has_a_unit_and_every_placeholder_an_argument(name):
    f = FORMULAS[name]
    assert set(f.parameters) == set(f.units), name
    assert set(f.placeholders) <= set(f.parameters), name
    for unit in [*f.units.values(), f.result_unit, f.display or "", *f.show.values()]:
        registry().Unit(unit)  # parses
    assert "9.80665" not in f.latex and "9.81" not in f.latex, "g is a symbol in the LaTeX"


@pytest.mark.parametrize("name", sorted(n for n, f in FORMULAS.items() if not f.empirical))
def test_formula_is_dimensionally_consistent(name):
    f = FORMULAS[name]
    ureg = registry()
    si = {p: VALUES.get(p, DEFAULT) for p in f.parameters}
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a function that strips the units (np.asarray) fails here
        got = f(**{p: ureg.Quantity(v, f.units[p]) for p, v in si.items()})
    got = got if isinstance(got, ureg.Quantity) else ureg.Quantity(got, "")
    expected = f(**si)
    np.testing.assert_allclose(got.to(f.result_unit).magnitude, expected, rtol=1e-12)


@pytest.mark.parametrize("name", sorted(n for n, f in FORMULAS.items() if f.empirical))
def test_empirical_formula_with_magnitudes(name):
    f = FORMULAS[name]
    value = f(**{p: VALUES.get(p, DEFAULT) for p in f.parameters})
    assert np.all(np.isfinite(value))


def test_the_empirical_formulas_are_the_code_fits():
    # Cl 6.2.3 T1 = 1.25 kt hn^0.75 (hn in m, T1 in s) and Cl 6.3 k = 1 + (T1 - 0.5)/2 (T1 in s)
    assert sorted(n for n, f in FORMULAS.items() if f.empirical) == [
        "as1170_4.distribution_exponent",
        "as1170_4.fundamental_period",
    ]
    # the fit in its units: kt = 0.075, hn = 18 m -> 1.25 x 0.075 x 18^0.75 = 0.09375 x 8.73851
    # = 0.81923 s
    assert as1170_4.fundamental_period(0.075, 18.0) == pytest.approx(0.81923, rel=1e-4)


def test_fundamental_period_is_inconsistent_with_units():
    # why it is marked: with pint the result is s·m^0.75 / s-less, not a time
    ureg = registry()
    got = as1170_4.fundamental_period(ureg.Quantity(0.075, ""), ureg.Quantity(18.0, "m"))
    assert not got.check("[time]")


def test_no_literal_gravity_in_the_seismic_templates():
    # the substitution templates that write g's value take it from the one constant
    literal = re.compile(r"9\.8066|9\.81\b")
    for name, f in FORMULAS.items():
        text = f.subst.replace(spectrum.G_LATEX, "")
        assert not literal.search(text), name
    assert spectrum.G is STANDARD_GRAVITY


# ---------------------------------------------------------------------------------------
# The constructs compute the spectrum once, through their step (a sheet records each value)
# ---------------------------------------------------------------------------------------


def _recording(log):
    def step(key, f, **kwargs):
        value = f(**kwargs)
        log.append((key, f.name, value))
        return value

    return step


@pytest.mark.parametrize(
    ("build", "order"),
    [
        (lambda step: as1170_4.standard_spectrum(0.08, "Be", step=step), ["t1", "amax", "vmax", "dmax", "c2", "c3"]),
        (lambda step: spectrum.paper_spectrum(0.08, 1.25, 3.5, step=step), ["amax", "vmax", "dmax", "t1", "c2", "c3"]),
    ],
)
def test_construct_steps_are_the_spectrum(build, order):
    log = []
    spec = build(_recording(log))
    assert [key for key, _, _ in log] == order
    for key, _, value in log:
        assert getattr(spec, key) == value  # the very value recorded, not a second computation
    assert spec == build(spectrum.evaluate)


def test_standard_spectrum_in_si_hand_values():
    # Be, kpZ = 0.08: Amax = 0.08 x 2.94 x 9.80665 = 2.3065241 m/s²; C2 = 0.08 x 0.88 x 9.80665
    # = 0.6903882 m/s; C3 = 0.08 x 1.32 x 9.80665 = 1.0355822 m
    spec = as1170_4.standard_spectrum(0.08, "Be")
    assert spec.amax == pytest.approx(2.3065241, rel=1e-7)
    assert spec.c2 == pytest.approx(0.6903882, rel=1e-7)
    assert spec.c3 == pytest.approx(1.0355822, rel=1e-7)


@pytest.mark.parametrize(
    ("t", "ramp", "branch", "expected"),
    [
        (0.05, True, "shape_factor_ramp", 1.0 + 19.4 * 0.05),  # Be ramp: 1.97
        (0.05, False, "shape_factor_plateau", 2.94),
        (0.8, True, "shape_factor_velocity", 0.88 / 0.8),  # 1.1
        (2.0, True, "shape_factor_displacement", 1.32 / 4.0),  # 0.33
    ],
)
def test_shape_factor_piecewise_branch_and_value(t, ramp, branch, expected):
    args = as1170_4.shape_factor_arguments("Be", t, ramp)
    assert as1170_4.SHAPE_FACTOR.choose(**args).formula.name == branch
    assert as1170_4.spectral_shape_factor(t, "Be", ramp=ramp) == pytest.approx(expected, rel=1e-12)
