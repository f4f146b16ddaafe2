"""The command shape (docs/architecture.md): solve (SI values, no sheet) → typed result → record (sheet).

Checks: impact's solve is pure and its result is what the sheet reports; a step recorded with a
solved value is checked against its formula (CHECK_STEPS, set by conftest); results are
declared once (key, label, unit) and the sheet's labels and units come from there.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from actions_cli import sheet as sheet_module
from actions_cli.commands import impact
from actions_cli.mechanics import impact as mech
from actions_cli.results import ResultSpec, declare, reporting_units
from actions_cli.sheet import CaseSheet
from actions_cli.runner import load_file

from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _impact_cases():
    for path in sorted((EXAMPLES / "impact").glob("*.yaml")):
        loaded = load_file(path, "impact")
        # a member target is solved by impact.member (tests/test_member_cases.py)
        yield from (case for case in loaded.data.cases if case.target.member is None)


def test_check_steps_is_on_in_the_test_suite():
    assert sheet_module.CHECK_STEPS is True


def test_impact_solve_is_pure_and_frozen():
    case = next(iter(_impact_cases()))
    result = impact.solve(case)
    assert isinstance(result, impact.ImpactResult)
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.Tm = 1.0  # type: ignore[misc]
    # the same case solved twice gives the same numbers (no hidden state)
    again = impact.solve(case)
    assert again.design.F == result.design.F and again.V == result.V


@pytest.mark.parametrize("case", list(_impact_cases()), ids=lambda c: c.name[:40])
def test_sheet_reports_what_solve_computed(case):
    """Every design value on the sheet is the solved value (no second computation)."""
    result = impact.solve(case)
    sheet = impact.record(CaseSheet(name=case.name, command="impact"), case, result)
    r = sheet.results
    assert math.isclose(r["reaction_force"].value.value * 1e3, result.design.F, rel_tol=1e-12)
    assert math.isclose(r["displacement"].value.value / 1e3, result.design.D, rel_tol=1e-12)
    assert math.isclose(r["target_velocity"].value.value, result.V, rel_tol=1e-12)
    assert r["governing_model"].value == result.design.governing_model
    # independent: Eq. (4a) by hand
    p, M = case.projectile, case.target.mass
    assert math.isclose(result.V, p.mass * (1 + p.restitution) * result.momentum.v0 / (p.mass + M), rel_tol=1e-12)
    # labels and units from the declaration
    for key, res in r.items():
        spec = impact.RESULTS[key]
        assert res.label == spec.label
        if spec.unit is not None:
            assert res.value.unit == spec.unit


def test_a_step_whose_value_does_not_match_its_formula_is_caught():
    sheet = CaseSheet(name="x", command="impact")
    with pytest.raises(AssertionError, match=r"its formula gives 1\.0"):
        sheet.step("Hard displacement", mech.hard_displacement, value=0.2, V=1.0, T=2 * math.pi)  # = V·T/2π = 1.0


def test_a_step_with_the_right_value_is_recorded_as_given():
    sheet = CaseSheet(name="x", command="impact")
    out = sheet.step("Hard displacement", mech.hard_displacement, value=1.0, V=1.0, T=2 * math.pi)
    assert out == 1.0 and sheet.steps[0].result.value == pytest.approx(1000.0)  # shown in mm


def test_results_are_declared_once():
    with pytest.raises(ValueError, match="declared twice"):
        declare(ResultSpec("a", "A", "kN", "N"), ResultSpec("a", "A again", "kN", "N"))
    table = declare(ResultSpec("f", "Force", "kN", "N"), ResultSpec("name", "Name", None))
    assert reporting_units(table) == {"f": "kN", "name": None}
    assert impact.RESULT_KEYS == reporting_units(impact.RESULTS)


def test_report_converts_from_the_computed_unit():
    sheet = CaseSheet(name="x", command="impact")
    sheet.report(ResultSpec("f", "Force", "kN", "N"), 2500.0)
    sheet.report(ResultSpec("list", "Forces", ("kN",), "N"), [1000.0, 2000.0])
    sheet.report(ResultSpec("what", "What", None), "impact")
    assert sheet.results["f"].value.value == pytest.approx(2.5) and sheet.results["f"].value.unit == "kN"
    assert [q.value for q in sheet.results["list"].value] == pytest.approx([1.0, 2.0])
    assert sheet.results["what"].value == "impact"
