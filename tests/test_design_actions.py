"""Page 1 lists, per case, the design actions a designer carries forward and where they act.

A command opts a result in with ``design_action=True`` on its ``ResultSpec`` (``at`` names the
point of application, ``{key}`` standing for another result of the case); the page-1 summary
of every layout lists those results, in the order the case reports them, with the step that
gives each.
"""

from __future__ import annotations

import re

import pytest
from conftest import EXAMPLES

from actions_cli import commands, runner
from actions_cli.report import document
from actions_cli.report.render import markdown
from actions_cli.commands.impact.results import MEMBER_FORCE_LABEL
from actions_cli.results import ResultSpec
from actions_cli.sheet import CaseSheet

COMMANDS = list(commands.MODULES)


def _specs(command: str) -> list[ResultSpec]:
    import importlib

    module = importlib.import_module(commands.MODULES[command].rsplit(".", 1)[0] + ".results")
    return list(module.RESULTS.values())


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_declares_its_design_actions(command):
    specs = _specs(command)
    keys = {s.key for s in specs}
    actions = [s for s in specs if s.design_action]
    assert actions, f"{command} declares no design action"
    for spec in actions:
        for key in re.findall(r"\{([^{}]+)\}", spec.at):
            assert key in keys, f"{command}: {spec.key} acts at {{{key}}}, which is no result of the command"


def _summary(path):
    loaded = runner.load_file(path, None)
    sheets = runner.compute(loaded)
    part = document.part(loaded, sheets, {})
    return document.build(runner.part_project(loaded), [part])


def test_a_member_targets_page_1_gives_force_reactions_and_moment_with_their_positions():
    """A 6 m simply supported 310UB40.4 struck at midspan (the file's hand calculation): page 1
    gives the design force at the point struck, both reactions F/2 and the largest moment F·L/4
    at x = 3 m, each with its step."""
    doc = _summary(EXAMPLES / "impact" / "toolbox-on-310ub-canopy-beam.yaml")
    rows = {r.label: r for r in doc.summary}
    force = rows[MEMBER_FORCE_LABEL]  # on a member: the equivalent static force at the impact point
    assert force.at == "the point struck" and force.basis.startswith("Step 1.")
    F = float(force.value.split()[0])
    reactions = rows["Support reactions (from the first support)"]
    assert [float(v.split()[0]) for v in reactions.value.split(", ")] == pytest.approx([F / 2, F / 2], rel=2e-3)
    assert reactions.at == "the supports" and reactions.basis.startswith("Steps 1.")
    a, b = re.findall(r"1\.(\d+)", reactions.basis)[:2]
    assert a != b  # each reaction its own step
    moment = rows["Largest bending moment (equivalent static)"]
    assert float(moment.value.split()[0]) == pytest.approx(F * 6.0 / 4, rel=2e-3)
    assert moment.at == "x = 3 m from the first support"
    assert rows["Governing model"].value
    md = markdown(doc)
    assert "| Case | Design action | Value | Where it acts | Basis |" in md
    assert "x = 3 m from the first support" in md


def test_seismic_page_1_gives_base_shear_at_the_base_and_the_level_forces():
    doc = _summary(EXAMPLES / "seismic" / "melbourne-office.yaml")
    rows = {r.label: r for r in doc.summary}
    assert rows["Base shear V"].at == "the base of the structure"
    assert rows["Level forces Fi (bottom level first)"].value.count("kN") == 5
    assert rows["Spectral acceleration RSA(T1)"].at.startswith("T1 = ")
    assert rows["Earthquake design category"].value == "II"


def test_a_point_of_application_naming_a_result_the_case_lacks_is_left_blank():
    sheet = CaseSheet("c", "impact")
    spec = ResultSpec(
        "max_moment", "M", "kN*m", "N*m", design_action=True, at="x = {max_moment_at} from the first support"
    )
    sheet.report(spec, 1000.0)
    assert document.point_of_application(sheet, sheet.results["max_moment"]) == ""
    sheet.report(ResultSpec("max_moment_at", "x", "m"), 2.5)
    assert document.point_of_application(sheet, sheet.results["max_moment"]) == "x = 2.5 m from the first support"
