"""The `member:` case model (actions_cli.cases.member): parsing to SI, material defaults with
their sources, and one keyed, located message per bad input (FILE:LINE: key.path: message).

The member is validated here inside a minimal case model, through the same validate_file the
commands use, so the messages are the ones a user sees.
"""

from __future__ import annotations

import math
import re
import textwrap

import pytest
from conftest import problems_of, sheets_of

from actions_cli import yamlio
from actions_cli.cases.base import CaseBase, validate_file
from actions_cli.cases.member import Member
from actions_cli.errors import InputError
from actions_cli.provisions import as4100


class _Case(CaseBase):
    member: Member


GOOD = """\
    support: simply-supported
    length: 6 m
    impact_at: 3 m
    section:
      shape: i-section
      depth: 304 mm
      flange_width: 165 mm
      flange_thickness: 10.2 mm
      web_thickness: 6.1 mm
      root_radius: 11.4 mm
      axis: major
    material: steel
"""


def _file(member: str) -> bytes:
    body = textwrap.indent(textwrap.dedent(member), "      ")
    return f"cases:\n  - name: c\n    member:\n{body}".encode()


def _validate(member: str):
    data, lines = yamlio.load("case.yaml", _file(member))
    validated, _ = validate_file(data, lines, "case.yaml", _Case)
    return validated.cases[0].member


def _problems(member: str) -> list[str]:
    with pytest.raises(InputError) as info:
        _validate(member)
    return [str(p) for p in info.value.problems]


def test_a_good_member_parses_to_si():
    m = _validate(GOOD)
    model = m.model()
    assert model.support == "pinned-pinned"
    assert (model.L, model.a) == (6.0, 3.0)
    assert model.E == 200e9 and model.rho == 7850.0
    assert m.material.modulus().source == as4100.REFERENCE
    assert model.A == pytest.approx(5210e-6, rel=2e-3)
    assert model.I == pytest.approx(86.4e-6, rel=5e-3)
    assert model.mu == pytest.approx(7850 * model.A)
    assert m.effective_mass == "rayleigh"


def test_added_and_lumped_masses():
    m = _validate(_with(added_mass="120 kg/m", lumped_masses="[{at: 6 m, mass: 200 kg}]", effective_mass="both"))
    model = m.model()
    assert model.added == 120.0 and model.lumped == ((6.0, 200.0),)
    assert model.mu == pytest.approx(7850 * model.A + 120)
    assert m.effective_mass == "both"


def test_concrete_grade_and_reinforcement():
    m = _validate(
        """\
        support: cantilever
        length: 7 m
        impact_at: 1.2 m
        section: {shape: circular, diameter: 1.5 m}
        material: {name: concrete, grade: 40 MPa, reinforcement: 150 kg/m^3}
        """
    )
    assert m.material.modulus().value == 32.8e9  # AS 3600:2018 Table 3.1.2
    assert m.material.modulus().source == "AS 3600:2018 Table 3.1.2"
    # 2400 + 150 (1 − 2400/7850) = 2504.14 kg/m³ (the bars displace concrete)
    assert m.material.mass_density() == pytest.approx(2400 + 150 * (1 - 2400 / 7850))


@pytest.mark.parametrize("steel", ["1e9 kg/m^3", "7850 kg/m^3", "786 kg/m^3"])
def test_reinforcement_beyond_a_tenth_of_the_volume_is_refused(steel):
    member = f"""\
        support: cantilever
        length: 7 m
        impact_at: 1.2 m
        section: {{shape: circular, diameter: 1.5 m}}
        material: {{name: concrete, grade: 40 MPa, reinforcement: {steel}}}
        """
    (problem,) = _problems(member)
    assert "member.material.reinforcement" in problem and "more than 10% of the member's volume" in problem
    at_bound = _validate(member.replace(steel, "785 kg/m^3"))  # 10 % of 7850 kg/m³: read
    assert at_bound.material.reinforcement == 785.0


def test_timber_with_its_properties():
    m = _validate(
        """\
        support: propped
        length: 4 m
        impact_at: 1 m
        section: {shape: rectangular, depth: 300 mm, width: 90 mm}
        material: {name: timber, elastic_modulus: 12 GPa, density: 550 kg/m^3}
        """
    )
    assert m.model().E == 12e9 and m.model().rho == 550.0
    assert m.model().I == pytest.approx(0.09 * 0.3**3 / 12)


def _with(**changes: str) -> str:
    """GOOD with top-level keys replaced (or added)."""
    text = textwrap.dedent(GOOD)
    for key, value in changes.items():
        text, n = re.subn(rf"^{key}: .*$", f"{key}: {value}", text, flags=re.M)
        if not n:
            text += f"{key}: {value}\n"
    return text


@pytest.mark.parametrize(
    "member, fragments",
    [
        (_with(impact_at="7 m"), ["case.yaml:6: cases[0].member.impact_at:", "not between the supports"]),
        (_with(impact_at="6 m"), ["cases[0].member.impact_at:", "strictly inside the span"]),
        (
            _with(support="cantilever", impact_at="6.5 m"),
            ["cases[0].member.impact_at:", "beyond the free end of the cantilever"],
        ),
        (_with(material="stel"), ["case.yaml:15: cases[0].member.material:", "unknown material 'stel'", "'steel'"]),
        (_with(material="timber"), ["cases[0].member.material:", "give 'elastic_modulus' and 'density'"]),
        (_with(material="{name: concrete}"), ["cases[0].member.material:", "concrete needs 'elastic_modulus'"]),
        (_with(material="{name: concrete, grade: 33 MPa}"), ["cases[0].member.material.grade:", "Table 3.1.2"]),
        (_with(material="{name: steel, grade: 40 MPa}"), ["cases[0].member.material:", "only for concrete"]),
        (_with(material="{density: 7850 kg/m^3}"), ["cases[0].member.material:", "'elastic_modulus'"]),
        (
            _with(lumped_masses="[{at: 7 m, mass: 1 kg}]"),
            ["cases[0].member.lumped_masses:", "7 m is beyond the member"],
        ),
        (_with(effective_mass="exact"), ["cases[0].member.effective_mass:", "expected one of"]),
        (_with(added_mass="120 kg"), ["cases[0].member.added_mass:", "mass per length"]),
    ],
)
def test_bad_member_inputs_are_keyed(member, fragments):
    (problem,) = _problems(member)
    for fragment in fragments:
        assert fragment in problem, problem


@pytest.mark.parametrize(
    "section, fragments",
    [
        (
            "{shape: hollow-circular, diameter: 100 mm, thickness: 0 mm}",
            ["cases[0].member.section.thickness:", "greater than 0"],
        ),
        (
            "{shape: hollow-circular, diameter: 100 mm, thickness: 60 mm}",
            ["cases[0].member.section.thickness:", "more than half the diameter"],
        ),
        (
            "{shape: hollow-rectangular, depth: 100 mm, width: 200 mm, thickness: 50 mm}",
            ["cases[0].member.section.thickness:", "half the depth"],
        ),
        (
            "{shape: i-section, depth: 100 mm, flange_width: 100 mm, flange_thickness: 60 mm, web_thickness: 5 mm}",
            ["cases[0].member.section.flange_thickness:", "not less than half the depth"],
        ),
        (
            "{shape: i-section, depth: 300 mm, flange_width: 100 mm, flange_thickness: 10 mm, web_thickness: 0 mm}",
            ["cases[0].member.section.web_thickness:", "greater than 0"],
        ),
        ("{shape: rectangular, depth: 300 mm}", ["cases[0].member.section:", "needs 'width'"]),
        (
            "{shape: circular, diameter: 1 m, width: 1 m}",
            ["cases[0].member.section:", "takes 'diameter'", "not 'width'"],
        ),
        ("{shape: circular, diameter: 1 m, axis: minor}", ["cases[0].member.section:", "has no 'axis'"]),
        ("{shape: octagon, diameter: 1 m}", ["cases[0].member.section.shape:", "expected one of"]),
        ("{shape: properties, second_moment: 1 m^3, area: 1 m^2}", ["section.second_moment:", "expected"]),
    ],
)
def test_bad_sections_are_keyed(section, fragments):
    text = textwrap.dedent(GOOD)
    start = text.index("section:")
    end = text.index("material:")
    member = text[:start] + f"section: {section}\n" + text[end:]
    (problem,) = _problems(member)
    for fragment in fragments:
        assert fragment in problem, problem


def test_direct_properties_and_minor_axis():
    text = textwrap.dedent(GOOD)
    start, end = text.index("section:"), text.index("material:")
    m = _validate(
        text[:start] + "section: {shape: properties, second_moment: 86.4e6 mm^4, area: 5210 mm^2}\n" + text[end:]
    )
    assert m.model().I == pytest.approx(86.4e-6) and m.model().A == pytest.approx(5210e-6)
    minor = _validate(GOOD.replace("axis: major", "axis: minor"))
    assert minor.model().I == pytest.approx(7.65e-6, rel=5e-3)


# --------------------------------------------------------------------------- in the commands' case models

MEMBER_FLOW = textwrap.indent(textwrap.dedent(GOOD), "          ")


def _impact(target_extra: str = "", member: bool = True) -> bytes:
    target = "      member:\n" + MEMBER_FLOW if member else ""
    return (
        "command: impact\ncases:\n  - name: c\n"
        "    projectile: {mass: 20 kg, drop_height: 15 m, restitution: 0}\n"
        f"    target:\n{target}{target_extra}"
    ).encode()


def _impact_problems(text: bytes) -> list[str]:
    return problems_of(text.decode(), "impact")


def test_an_impact_target_can_be_a_member():
    from actions_cli.cases.impact import ImpactCase

    data, lines = yamlio.load("case.yaml", _impact("      damping: 2 %\n"))
    validated, _ = validate_file(data, lines, "case.yaml", ImpactCase)
    target = validated.cases[0].target
    assert target.mass is None and target.member is not None and target.damping == pytest.approx(0.02)


@pytest.mark.parametrize(
    "extra, fragment",
    [
        ("      mass: 100 kg\n", "give either 'mass' or 'member', not both"),
        ("      period: 0.1 s\n", "drop 'period'"),
        ("      lever_arm: 1 m\n", "drop 'lever_arm'"),
    ],
)
def test_a_member_target_takes_no_lumped_description(extra, fragment):
    problems = _impact_problems(_impact(extra))
    assert any("cases[0].target" in p and fragment in p for p in problems), problems


def test_a_lumped_target_still_needs_its_mass_and_stiffness():
    problems = _impact_problems(_impact("      damping: 2 %\n", member=False))
    assert any("give 'mass' or 'member'" in p for p in problems), problems
    assert any("give 'period' or 'stiffness'" in p for p in problems), problems


def _pier(pier_text: str, extra: str = "") -> bytes:
    return (
        "command: pier-collision\ncases:\n  - name: c\n"
        "    vehicle: {mass: 30 t, speed: 90 km/h, stiffness: 300 kN/m}\n"
        f"    pier:\n{pier_text}{extra}"
    ).encode()


PIER_MEMBER = """\
      member:
        support: cantilever
        length: 7 m
        impact_at: 1.2 m
        section: {shape: circular, diameter: 1.5 m}
        material: {name: concrete, elastic_modulus: 32 GPa}
"""


def test_a_pier_can_be_a_member_and_the_chart_takes_masses():
    from actions_cli.cases.pier_collision import PierCollisionCase

    data, lines = yamlio.load("case.yaml", _pier(PIER_MEMBER, "    chart: {masses: [10 t, 30 t]}\n"))
    validated, _ = validate_file(data, lines, "case.yaml", PierCollisionCase)
    case = validated.cases[0]
    assert case.pier.member.model().rho == 2400.0  # AS 3600:2018 Cl 3.1.3
    assert case.chart.masses == [10e3, 30e3]


@pytest.mark.parametrize(
    "extra, fragment",
    [
        ("      mass: 20 t\n", "give either 'member' or 'mass'"),
        ("      impact_height: 1 m\n", "give the impact height as 'member.impact_at'"),
    ],
)
def test_a_member_pier_takes_no_lumped_description(extra, fragment):
    from actions_cli.cases.pier_collision import PierCollisionCase

    data, lines = yamlio.load("case.yaml", _pier(PIER_MEMBER + extra))
    with pytest.raises(InputError) as info:
        validate_file(data, lines, "case.yaml", PierCollisionCase)
    problems = [str(p) for p in info.value.problems]
    assert any("cases[0].pier" in p and fragment in p for p in problems), problems


# --------------------------------------------------------------------------- EN 1991-1-7 Table 4.1 Fdy


@pytest.mark.parametrize(
    "key, fdy",
    [("motorway", 500e3), ("country", 375e3), ("urban", 250e3), ("courtyard-cars", 25e3), ("courtyard-lorries", 75e3)],
)
def test_table_4_1_fdy_is_a_code_load_of_its_own(key, fdy):
    # EN 1991-1-7:2006+A1:2014 Table 4.1: Fdy is half of Fdx in every category
    from actions_cli.provisions.code_loads import code_load

    load = code_load(f"en1991-1-7-table-4.1:{key}:fdy")
    assert load.force == fdy
    assert "Fdy" in load.name and "perpendicular" in load.name
    assert load.reference == "EN 1991-1-7:2006+A1:2014 Cl 4.3.1, Table 4.1"
    assert load.height_range == code_load(f"en1991-1-7-table-4.1:{key}").height_range


def test_an_impact_point_at_a_support_is_refused():
    (problem,) = _problems(_with(impact_at="0.000001 mm"))
    assert "cases[0].member.impact_at:" in problem and "too little to model" in problem


# --------------------------------------------------------------------------- through the commands


def _sheet_of(command: str, text: str):
    """The sheet (and typed result) of the first case of a case-file text, built in process."""
    return sheets_of(text, command)[0]


TOOLBOX = """\
command: impact
cases:
  - name: toolbox
    projectile: {mass: 20 kg, drop_height: 15 m, restitution: 0}
    target:
      member:
        support: simply-supported
        length: 6 m
        impact_at: 3 m
        section: {shape: i-section, depth: 304 mm, flange_width: 165 mm, flange_thickness: 10.2 mm,
                  web_thickness: 6.1 mm, root_radius: 11.4 mm}
        material: steel
        effective_mass: EFFECTIVE
      damping: 2 %
"""


def _value(sheet, key, unit):
    from actions_cli import units

    q = sheet.results[key].value
    return units.convert(q.value, q.unit, unit)


def test_impact_on_a_member_rayleigh():
    s = _sheet_of("impact", TOOLBOX.replace("EFFECTIVE", "rayleigh"))
    mu = 7850 * _value(s, "section_area", "m^2")
    EI = 200e9 * _value(s, "section_second_moment", "m^4")
    # 17/35 μL and 48EI/L³ at midspan, and the impact solved with them
    assert _value(s, "target_mass", "kg") == pytest.approx(17 / 35 * mu * 6, rel=1e-12)
    assert _value(s, "target_stiffness", "N/m") == pytest.approx(48 * EI / 216, rel=1e-12)
    M, K = 17 / 35 * mu * 6, 48 * EI / 216
    assert _value(s, "target_period", "s") == pytest.approx(2 * math.pi * math.sqrt(M / K), rel=1e-12)
    V0 = math.sqrt(2 * 9.80665 * 15)
    assert _value(s, "target_velocity", "m/s") == pytest.approx(20 * V0 / (20 + M), rel=1e-12)
    F = _value(s, "reaction_force", "N")
    reactions = [q.value for q in s.results["support_reactions"].value]
    assert reactions == pytest.approx([F / 2e3, F / 2e3], rel=1e-12)  # kN
    assert _value(s, "max_moment", "N*m") == pytest.approx(F * 6 / 4, rel=1e-12)
    assert _value(s, "max_moment_at", "m") == 3.0
    assert any("dynamic distribution of moment" in n for n in s.notes)
    # M and K are derived, not inputs
    assert not [row for row in s.inputs if row.symbol in ("M", "K")]
    titles = [step.title for step in s.steps]
    assert "Effective mass at the impact point, Rayleigh (static deflected shape)" in titles
    assert "Effective mass at the impact point, fundamental mode" not in titles  # modal shown only when asked


def test_impact_on_a_member_both_is_the_envelope():
    both = _sheet_of("impact", TOOLBOX.replace("EFFECTIVE", "both"))
    rayleigh = _sheet_of("impact", TOOLBOX.replace("EFFECTIVE", "rayleigh"))
    modal = _sheet_of("impact", TOOLBOX.replace("EFFECTIVE", "modal"))
    forces = [_value(x, "reaction_force", "N") for x in (rayleigh, modal)]
    assert _value(both, "reaction_force", "N") == pytest.approx(max(forces), rel=1e-12)
    displacements = [_value(x, "displacement", "m") for x in (rayleigh, modal)]
    assert _value(both, "displacement", "m") == pytest.approx(max(displacements), rel=1e-12)
    governing = rayleigh if forces[0] >= forces[1] else modal
    assert _value(both, "target_mass", "kg") == pytest.approx(_value(governing, "target_mass", "kg"))
    # the modal idealisation: M = μL/2 at midspan, K = ω₁²M, its period the first-mode period
    mu = _value(modal, "mass_per_length", "kg/m")
    assert _value(modal, "target_mass", "kg") == pytest.approx(mu * 3, rel=1e-7)
    EI = 200e9 * _value(modal, "section_second_moment", "m^4")
    T1 = 2 * math.pi / ((math.pi / 6) ** 2 * math.sqrt(EI / mu))
    assert _value(modal, "target_period", "s") == pytest.approx(T1, rel=1e-6)
    titles = [step.title for step in both.steps]
    assert "Design equivalent static force at the impact point: the envelope of the two idealisations" in titles


def test_a_lumped_target_with_a_lever_arm_gets_its_base_moment():
    s = _sheet_of(
        "impact",
        """\
        command: impact
        cases:
          - name: bollard
            projectile: {mass: 1500 kg, velocity: 3 m/s, restitution: 0, stiffness: 500 kN/m}
            target: {mass: 2000 kg, stiffness: 5 MN/m, lever_arm: 0.8 m}
        """,
    )
    F = _value(s, "reaction_force", "N")
    assert [q.value for q in s.results["support_reactions"].value] == pytest.approx([F / 1e3])
    assert _value(s, "max_moment", "N*m") == pytest.approx(0.8 * F, rel=1e-12)


PIER = """\
command: pier-collision
cases:
  - name: pier
    vehicle: {preset: "en1991-1-7:motorway-lorry"}
    pier:
      member:
        support: cantilever
        length: 7 m
        impact_at: 7 m
        section: {shape: circular, diameter: 1.2 m}
        material: {elastic_modulus: 32 GPa, density: 2500 kg/m^3}
        lumped_masses: [{at: 7 m, mass: 50 t}]
        effective_mass: EFFECTIVE
    code_loads: [aashto-lrfd-3.6.5]
"""


def test_pier_member_struck_at_its_tip_with_a_top_mass():
    s = _sheet_of("pier-collision", PIER.replace("EFFECTIVE", "rayleigh"))
    A, I = math.pi * 1.2**2 / 4, math.pi * 1.2**4 / 64
    mu = 2500 * A
    # cantilever tip: 33/140 μL + the top mass (ψ(L) = 1), K = 3EI/L³
    assert _value(s, "pier_mass", "kg") == pytest.approx(33 / 140 * mu * 7 + 50e3, rel=1e-12)
    assert _value(s, "pier_stiffness", "N/m") == pytest.approx(3 * 32e9 * I / 7**3, rel=1e-12)
    F = _value(s, "design_force", "N")
    assert _value(s, "max_moment", "N*m") == pytest.approx(F * 7, rel=1e-12)  # base moment F·a
    assert _value(s, "max_moment_at", "m") == 0.0


def test_pier_member_both_takes_the_larger_design_force():
    both = _sheet_of("pier-collision", PIER.replace("EFFECTIVE", "both"))
    each = [_sheet_of("pier-collision", PIER.replace("EFFECTIVE", e)) for e in ("rayleigh", "modal")]
    forces = [_value(x, "design_force", "N") for x in each]
    assert _value(both, "design_force", "N") == pytest.approx(max(forces), rel=1e-12)
    assert _value(both, "target_mass_modal", "kg") == pytest.approx(_value(each[1], "pier_mass", "kg"), rel=1e-12)


def test_chart_masses_spread_around_the_vehicle_or_as_given():
    from actions_cli.commands.pier_collision import chart_masses

    assert list(chart_masses(30e3)) == [15e3, 22.5e3, 30e3, 45e3, 60e3]
    assert list(chart_masses(1.5e3, [10e3, 2e3])) == [1.5e3, 2e3, 10e3]


@pytest.mark.parametrize(
    "member, fragments",
    [
        (
            "{support: cantilever, length: 7 m, impact_at: 8 m, section: {shape: circular, diameter: 1 m}, "
            "material: steel}",
            ["cases[0].pier.member.impact_at", "beyond the free end"],
        ),
        (
            "{support: cantilever, length: 7 m, impact_at: 1 m, section: {shape: hollow-circular, diameter: 1 m, "
            "thickness: 0.6 m}, material: steel}",
            ["cases[0].pier.member.section.thickness", "more than half the diameter"],
        ),
        (
            "{support: cantilever, length: 7 m, impact_at: 1 m, section: {shape: circular, diameter: 1 m}, "
            "material: granite}",
            ["cases[0].pier.member.material", "unknown material 'granite'"],
        ),
    ],
)
def test_bad_member_piers_exit_2_with_a_keyed_message(cli, tmp_path, member, fragments):
    from conftest import assert_rejected

    path = tmp_path / "case.yaml"
    path.write_text(
        'command: pier-collision\ncases:\n  - name: c\n    vehicle: {preset: "en1991-1-7:motorway-lorry"}\n'
        f"    pier:\n      member: {member}\n",
        encoding="utf-8",
    )
    out = tmp_path / "out"
    assert_rejected(cli("pier-collision", path, "-o", out), path, out, fragments)


def test_member_impact_sheet_reports_what_solve_computed():
    from actions_cli.cases.impact import ImpactCase
    from actions_cli.commands.impact import member
    from actions_cli.sheet import CaseSheet

    data, lines = yamlio.load("case.yaml", TOOLBOX.replace("EFFECTIVE", "both").encode())
    validated, _ = validate_file(data, lines, "case.yaml", ImpactCase)
    case = validated.cases[0]
    result = member.solve(case)
    sheet = member.record(CaseSheet(name=case.name, command="impact"), case, result)
    r = sheet.results
    assert math.isclose(r["reaction_force"].value.value * 1e3, result.F, rel_tol=1e-12)
    assert math.isclose(r["displacement"].value.value / 1e3, result.D, rel_tol=1e-12)
    ideal, _ = result.governing_run
    assert math.isclose(r["target_mass"].value.value, ideal.M, rel_tol=1e-12)
    assert result.F == max(run.design.F for _, run in result.runs)
    assert math.isclose(r["max_moment"].value.value * 1e3, result.F * 6 / 4, rel_tol=1e-12)


def test_a_spectrum_collision_pulse_refuses_a_member_target():
    from actions_cli.cases.spectrum import Pulse

    member = yamlio.load("m.yaml", _file(GOOD))[0]["cases"][0]["member"]
    with pytest.raises(ValueError, match="lumped target"):
        Pulse.model_validate(
            {
                "shape": "collision",
                "projectile": {"mass": "10 kg", "velocity": "10 m/s", "restitution": 1, "stiffness": "25 kN/m"},
                "target": {"member": member},
            }
        )
