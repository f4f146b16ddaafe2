"""`actions pier-collision`: case validation, the demand models, code loads, the CLI.

Expected numbers are worked values of EN 1991-1-7:2006+A1:2014 Annex C, Eq. (C.1) and of the unified
model's Section 5 (computed by hand), hand calculations shown next to each assertion, or an
independent scipy.integrate.solve_ivp 2DOF run noted where used — never numbers read back
from the code under test.
"""

from __future__ import annotations

import json
import math
import textwrap
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import assert_rejected, invoke, sheets_of
from conftest import write_case as write

from actions_cli.commands import pier_collision as pc
from actions_cli.sheet import Quantity

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples" / "pier-collision"
KIP = 4448.2216152605  # N
LB = 0.45359237  # kg
FT = 0.3048  # m
MPH = 0.44704  # m/s

APPLICABILITY = """\
command: pier-collision
cases:
  - name: applicability
    vehicle: {mass: 30 t, speed: 25 m/s, stiffness: 300 kN/m}
    pier: {mass: 20 t, stiffness: 100 MN/m}
"""


def sheets(path: Path):
    return sheets_of(path, "pier-collision")


def value(sheet, key: str, unit: str) -> float:
    """A result converted to ``unit`` (independent of the display unit chosen)."""
    from actions_cli import units

    q = sheet.results[key].value
    assert isinstance(q, Quantity), key
    return units.convert(q.value, q.unit, unit)


# --------------------------------------------------------------------------- EN Annex C


def test_en_annex_c_worked_lorry(tmp_path):
    # Annex C: 30 t, 25 m/s, 300 kN/m → F = 25·√(300e3·30e3) = 2371.7 kN, Δt = √(0.1) = 0.3162 s
    (s,) = sheets(write(tmp_path, APPLICABILITY))
    assert value(s, "en_annex_c_force", "kN") == pytest.approx(2372, abs=0.5)
    assert value(s, "en_annex_c_duration", "s") == pytest.approx(0.316, abs=0.0005)
    assert value(s, "impact_speed", "m/s") == pytest.approx(25.0)


def test_en_annex_c_worked_car_through_preset(tmp_path):
    # Annex C: 1500 kg at 20 km/h, k = 300 kN/m → (20/3.6)·√(300e3·1500) = 117.85 kN
    path = write(
        tmp_path,
        """\
        command: pier-collision
        cases:
          - name: courtyard car
            vehicle: {preset: "en1991-1-7:courtyard-car"}
            pier: {mass: 2 t, stiffness: 200 MN/m}
        """,
    )
    (s,) = sheets(path)
    assert value(s, "en_annex_c_force", "kN") == pytest.approx(117.9, abs=0.05)
    sources = {row.symbol: row.source for row in s.inputs}
    assert sources["m"] == sources["v_0"] == sources["k"] == "preset en1991-1-7:courtyard-car"
    assert sources[r"\nu"] == "default"


# --------------------------------------------------------------------------- applicability


def test_applicability_example(tmp_path):
    (s,) = sheets(write(tmp_path, APPLICABILITY))
    # V = 30·25/50 = 15 m/s; Tm = 2π√0.1 = 1.987 s; T = 2π√(2e-4) = 0.0889 s ≤ Tm;
    # cap = 20e3·15·2π/1.987 = 948.7 kN
    assert value(s, "target_velocity", "m/s") == pytest.approx(15.0)
    assert value(s, "generalised_force", "kN") == pytest.approx(949, abs=0.5)
    # independent solve_ivp (DOP853, rtol 1e-11, ζ = 5 %): 2388.68 kN
    assert value(s, "th_reaction_force", "kN") == pytest.approx(2389, rel=0.005)
    assert s.results["governing_model"].value in (pc.GOVERNING["th"], pc.GOVERNING["en"])
    F_d = value(s, "design_force", "kN")
    assert F_d == pytest.approx(max(2371.7, 2388.68), rel=0.005)
    assert F_d >= value(s, "en_annex_c_force", "kN") - 1e-9
    assert any("generalised model" in w and "below the 2DOF" in w for w in s.warnings)


def test_hard_model_shown_but_excluded(tmp_path):
    (s,) = sheets(write(tmp_path, APPLICABILITY))
    # hard: A = 2π·15/0.08886 = 1060.7 m/s², F = 20e3·A = 21.21 MN — far above every other model
    table = next(t for t in s.tables if t.title.startswith("Demand models"))
    hard = next(r for r in table.rows if r[0].startswith("Hard"))
    assert hard[2].startswith("2121") and "reference only" in hard[3]
    assert value(s, "design_force", "kN") < 3000


def test_soft_pier_branch_equals_hard_model(tmp_path):
    # car 1500 kg, k 300 kN/m → Tm = 2π√(0.005) = 0.4443 s; pier 20 t, 1 MN/m → T = 0.8886 s > Tm,
    # so the generalised model is the hard model: V = 1500·10/21500 = 0.6977 m/s,
    # F = M·2πV/T = 20e3·2π·0.6977/0.8886 = 98.66 kN
    path = write(
        tmp_path,
        """\
        command: pier-collision
        cases:
          - name: soft pier
            vehicle: {mass: 1500 kg, speed: 10 m/s, stiffness: 300 kN/m}
            pier: {mass: 20 t, stiffness: 1 MN/m}
        """,
    )
    (s,) = sheets(path)
    assert value(s, "generalised_force", "kN") == pytest.approx(98.66, rel=1e-3)
    assert any("T > T_m" in step.title for step in s.steps)


# --------------------------------------------------------------------------- column and presets


LORRY_COLUMN = """\
command: pier-collision
cases:
  - name: lorry column
    vehicle: {preset: "en1991-1-7:motorway-lorry"}
    pier:
      column:
        section: {shape: circular, diameter: 1.2 m}
        height: 7 m
        impact_height: 1.2 m
        elastic_modulus: 32 GPa
        density: 2500 kg/m^3
        support: cantilever
"""


def test_column_derivation_and_low_impact_warning(tmp_path):
    (s,) = sheets(write(tmp_path, LORRY_COLUMN))
    # I = π·1.2⁴/64 = 0.101788 m⁴; K = 3·32e9·0.101788/1.2³ = 5654.9 MN/m
    assert value(s, "pier_stiffness", "MN/m") == pytest.approx(5654.9, rel=1e-4)
    # cantilever, a/L = 1.2/7: ∫ψ²dz/L = 21.393 (scipy quad of the hand-derived shape);
    # μL = 2500·1.13097·7 = 19.792 t → M = 423.4 t (members.py docstring: 21.4 × the mass)
    assert value(s, "pier_mass", "t") == pytest.approx(423.4, rel=1e-3)
    titles = " ".join(step.title for step in s.steps)
    assert "Second moment of area" in titles and "Section area" in titles and "Effective mass" in titles
    assert any("Rayleigh" in step.reference for step in s.steps)
    assert any("higher modes" in w and "21.4" in w for w in s.warnings)
    # 2DOF (solve_ivp, independent): reaction 2374.02 kN
    assert value(s, "th_reaction_force", "kN") == pytest.approx(2374.0, rel=0.005)


def test_no_low_impact_warning_at_the_tip(tmp_path):
    text = LORRY_COLUMN.replace("impact_height: 1.2 m", "impact_height: 7 m")
    (s,) = sheets(write(tmp_path, text))
    # cantilever at its tip: 33/140 = 0.2357 of the column mass
    assert value(s, "pier_mass", "t") == pytest.approx(0.2357 * 19.792, rel=1e-3)
    assert not any("higher modes" in w for w in s.warnings)


def test_preset_field_overridden(tmp_path):
    text = LORRY_COLUMN.replace(
        'vehicle: {preset: "en1991-1-7:motorway-lorry"}',
        'vehicle: {preset: "en1991-1-7:motorway-lorry", speed: 50 km/h}',
    )
    (s,) = sheets(write(tmp_path, text))
    sources = {row.symbol: row.source for row in s.inputs}
    assert sources["v_0"] == "given" and sources["m"] == "preset en1991-1-7:motorway-lorry"
    assert value(s, "impact_speed", "km/h") == pytest.approx(50.0)
    # EN: (50/3.6)·√(300e3·30e3) = 1317.6 kN
    assert value(s, "en_annex_c_force", "kN") == pytest.approx(1317.6, rel=1e-4)


def test_preset_without_stiffness_given_one(tmp_path):
    path = write(
        tmp_path,
        """\
        command: pier-collision
        cases:
          - name: aashto
            vehicle: {preset: "aashto:test-vehicle", stiffness: 300 kN/m}
            pier: {mass: 20 t, stiffness: 100 MN/m}
        """,
    )
    (s,) = sheets(path)
    # 80 000 lb = 36 287 kg at 50 mph = 22.352 m/s: EN = 22.352·√(300e3·36287.4) = 2332.2 kN
    assert value(s, "en_annex_c_force", "kN") == pytest.approx(2332.2, rel=1e-4)


# --------------------------------------------------------------------------- approach


def test_approach_speed(tmp_path):
    path = write(
        tmp_path,
        """\
        command: pier-collision
        cases:
          - name: approach
            vehicle: {mass: 30 t, speed: 50 km/h, stiffness: 300 kN/m}
            approach: {distance: 10 m, deceleration: 3 m/s^2}
            pier: {mass: 20 t, stiffness: 100 MN/m}
        """,
    )
    (s,) = sheets(path)
    # √(13.889² − 60) = 11.528 m/s
    assert value(s, "impact_speed", "m/s") == pytest.approx(11.528, abs=5e-4)


def test_vehicle_stops_before_the_pier(tmp_path):
    path = write(
        tmp_path,
        """\
        command: pier-collision
        cases:
          - name: stops
            vehicle: {preset: "en1991-1-7:parking-car"}
            approach: {distance: 2 m}
            pier: {mass: 1.3 t, stiffness: 420 MN/m}
        """,
    )
    out = tmp_path / "out"
    result = invoke("pier-collision", path, "-o", out)
    assert result.exit_code == 0, result.output
    assert "Traceback" not in result.output
    md = (out / "case.md").read_text()
    # 10 km/h at 3 m/s² stops in 2.778²/6 = 1.286 m < 2 m
    assert "stops before it reaches the pier" in md and "1.286 m" in md
    (s,) = sheets(path)
    assert value(s, "impact_speed", "m/s") == 0.0
    assert value(s, "design_force", "N") == 0.0
    assert "th_reaction_force" not in s.results
    assert any("stops before" in w for w in s.warnings)


# --------------------------------------------------------------------------- code loads


def test_code_loads_default_set(tmp_path):
    (s,) = sheets(write(tmp_path, APPLICABILITY))
    F_d = value(s, "design_force", "kN")
    # AASHTO 600 kip = 2668.93 kN; EN Table 4.1 motorway Fdx = 1000 kN
    assert value(s, "code_load:aashto-lrfd-3.6.5", "kN") == pytest.approx(2668.93, abs=0.01)
    assert value(s, "code_load:en1991-1-7-table-4.1:motorway", "kN") == pytest.approx(1000)
    assert value(s, "utilisation:aashto-lrfd-3.6.5", "") == pytest.approx(F_d / (600 * KIP / 1e3), rel=1e-9)
    assert value(s, "covered_speed:en1991-1-7-table-4.1:motorway", "m/s") == pytest.approx(25 * 1000 / F_d, rel=1e-6)
    assert any("default set" in n for n in s.notes)


def test_covered_speed_gives_the_code_load(tmp_path):
    """Re-run the case at the covered speed: its design force must equal the code load."""
    (s,) = sheets(write(tmp_path, APPLICABILITY))
    vc = value(s, "covered_speed:en1991-1-7-table-4.1:motorway", "m/s")
    (again,) = sheets(write(tmp_path, APPLICABILITY.replace("speed: 25 m/s", f"speed: {vc!r} m/s"), "b.yaml"))
    assert value(again, "design_force", "kN") == pytest.approx(1000.0, rel=1e-6)


def test_custom_and_overridden_code_loads(tmp_path):
    path = write(
        tmp_path,
        APPLICABILITY
        + """\
    code_loads:
      - {id: as5100.2-2004, height: 1.2 m}
      - {name: "Client brief, Cl. 4.2", force: 1500 kN, height: 1.0 m, reference: "Brief rev B"}
""",
    )
    (s,) = sheets(path)
    assert value(s, "code_load:as5100.2-2004", "kN") == pytest.approx(2000)
    assert value(s, "code_load:client-brief-cl.-4.2", "kN") == pytest.approx(1500)
    heights = [row for row in s.inputs if row.symbol == "h_{code}"]
    assert heights[0].source == "value given by user"
    assert "code_load:aashto-lrfd-3.6.5" not in s.results


def test_no_code_loads(tmp_path):
    (s,) = sheets(write(tmp_path, APPLICABILITY + "    code_loads: []\n"))
    assert not [k for k in s.results if ":" in k]


# --------------------------------------------------------------------------- unit invariance


def _si_case(m, v, k, M, K, D, L, a):
    return f"""\
command: pier-collision
cases:
  - name: si
    vehicle: {{mass: {m!r} kg, speed: {v!r} m/s, stiffness: {k!r} N/m}}
    pier: {{mass: {M!r} kg, stiffness: {K!r} N/m}}
  - name: si column
    vehicle: {{mass: {m!r} kg, speed: {v!r} m/s, stiffness: {k!r} N/m}}
    pier:
      column:
        section: {{shape: circular, diameter: {D!r} m}}
        height: {L!r} m
        impact_height: {a!r} m
        elastic_modulus: 32e9 Pa
        density: 2500 kg/m^3
        support: propped
    approach: {{distance: 1 m, deceleration: 2 m/s^2}}
"""


def _imperial_case(m, v, k, M, K, D, L, a):
    kip_ft = KIP / FT
    psi = 4.4482216152605 / 0.0254**2
    lb_ft3 = LB / FT**3
    return f"""\
command: pier-collision
cases:
  - name: imperial
    vehicle: {{mass: {m / LB!r} lb, speed: {v / MPH!r} mph, stiffness: {k / kip_ft!r} kip/ft}}
    pier: {{mass: {M / LB!r} lb, stiffness: {K / (KIP / 0.0254)!r} kip/in}}
  - name: imperial column
    vehicle: {{mass: {m / LB!r} lb, speed: {v / MPH!r} mph, stiffness: {k / kip_ft!r} kip/ft}}
    pier:
      column:
        section: {{shape: circular, diameter: {D / 0.0254!r} in}}
        height: {L / FT!r} ft
        impact_height: {a / FT!r} ft
        elastic_modulus: {32e9 / psi / 1000!r} ksi
        density: {2500 / lb_ft3!r} lb/ft^3
        support: propped
    approach: {{distance: {1 / FT!r} ft, deceleration: {2 / FT!r} ft/s^2}}
"""


@pytest.mark.slow
@settings(max_examples=12, deadline=None)
@given(
    m=st.floats(1000, 40000),
    v=st.floats(3, 35),
    k=st.floats(1e5, 1e6),
    M=st.floats(500, 5e5),
    K=st.floats(1e6, 1e10),
    D=st.floats(0.3, 1.5),
    L=st.floats(3, 10),
    frac=st.floats(0.1, 0.8),
)
def test_unit_invariance(tmp_path_factory, m, v, k, M, K, D, L, frac):
    tmp = tmp_path_factory.mktemp("units")
    a = frac * L
    si = sheets(write(tmp, _si_case(m, v, k, M, K, D, L, a), "si.yaml"))
    imp = sheets(write(tmp, _imperial_case(m, v, k, M, K, D, L, a), "imp.yaml"))
    for s1, s2 in zip(si, imp, strict=True):
        assert s1.results.keys() == s2.results.keys()
        for key, r1 in s1.results.items():
            r2 = s2.results[key].value
            if isinstance(r1.value, Quantity):
                assert r1.value.unit == r2.unit
                assert r2.value == pytest.approx(r1.value.value, rel=1e-7, abs=1e-9), key
            else:
                assert r1.value == r2, key


# --------------------------------------------------------------------------- bad input

GOOD_VEHICLE = "{mass: 30 t, speed: 25 m/s, stiffness: 300 kN/m}"
GOOD_PIER = "{mass: 20 t, stiffness: 100 MN/m}"
COLUMN = (
    "{column: {section: {shape: circular, diameter: 1.2 m}, height: 7 m, impact_height: 1.2 m, "
    "elastic_modulus: 32 GPa, density: 2500 kg/m^3, support: cantilever}}"
)


def bad(vehicle=GOOD_VEHICLE, pier=GOOD_PIER, extra=""):
    return f"command: pier-collision\ncases:\n  - name: c\n    vehicle: {vehicle}\n    pier: {pier}\n{extra}"


BAD = [
    (
        "impact-height-above-column",
        bad(pier=COLUMN.replace("impact_height: 1.2 m", "impact_height: 8 m")),
        ["cases[0].pier.column.impact_height", "impact height a = 8 m", "L = 7 m"],
    ),
    (
        "impact-height-at-held-top",
        bad(pier=COLUMN.replace("impact_height: 1.2 m", "impact_height: 7 m").replace("cantilever", "propped")),
        ["cases[0].pier.column.impact_height", "propped"],
    ),
    (
        "negative-distance",
        bad(extra="    approach: {distance: -5 m, deceleration: 3 m/s^2}\n"),
        ["cases[0].approach.distance", "at least 0"],
    ),
    (
        "unknown-preset",
        bad(vehicle="{preset: lorry-xl}"),
        ["cases[0].vehicle.preset", "lorry-xl", "en1991-1-7:motorway-lorry"],
    ),
    (
        "unknown-code-load",
        bad(extra="    code_loads: [aashto-lrfd-3.6.5, en1991-1-7-table-4.1:autobahn]\n"),
        ["cases[0].code_loads[1]", "en1991-1-7-table-4.1:autobahn", "valid ids"],
    ),
    (
        "preset-without-stiffness",
        bad(vehicle="{preset: 'aashto:test-vehicle'}"),
        ["cases[0].vehicle", "'stiffness'", "aashto:test-vehicle"],
    ),
    ("column-and-mass", bad(pier=COLUMN[:-1] + ", mass: 20 t}"), ["cases[0].pier", "'column'", "'mass'", "not both"]),
    ("no-vehicle-mass", bad(vehicle="{speed: 25 m/s, stiffness: 300 kN/m}"), ["cases[0].vehicle", "'mass'"]),
    ("pier-mass-without-stiffness", bad(pier="{mass: 20 t}"), ["cases[0].pier", "'stiffness' or 'period'"]),
    (
        "approach-without-deceleration",
        bad(extra="    approach: {distance: 5 m}\n"),
        ["cases[0].approach", "'deceleration'"],
    ),
    (
        "custom-code-load-without-force",
        bad(extra="    code_loads: [{name: Brief, reference: B}]\n"),
        ["cases[0].code_loads[0]", "'force'"],
    ),
    (
        "duplicate-code-load",
        bad(extra="    code_loads: [aashto-lrfd-3.6.5, aashto-lrfd-3.6.5]\n"),
        ["cases[0].code_loads", "twice"],
    ),
    (
        "circle-with-width",
        bad(pier=COLUMN.replace("diameter: 1.2 m", "width: 1.2 m")),
        ["cases[0].pier.column.section", "'diameter'"],
    ),
    (
        "unknown-support",
        bad(pier=COLUMN.replace("cantilever", "clamped")),
        ["cases[0].pier.column.support", "cantilever"],
    ),
    (
        "speed-as-mass",
        bad(vehicle="{mass: 30 t, speed: 25 kg, stiffness: 300 kN/m}"),
        ["cases[0].vehicle.speed", "expected a velocity"],
    ),
    (
        "restitution-above-one",
        bad(vehicle="{mass: 30 t, speed: 25 m/s, stiffness: 300 kN/m, restitution: 2}"),
        ["cases[0].vehicle.restitution", "at most 1"],
    ),
    (
        "misspelt-key",
        bad(vehicle="{mass: 30 t, sped: 25 m/s, stiffness: 300 kN/m}"),
        ["cases[0].vehicle.sped", "did you mean 'speed'"],
    ),
    (
        "unknown-expect-key",
        bad(extra="    expect: {design_forse: 1 kN}\n"),
        ["cases[0].expect.design_forse", "did you mean 'design_force'"],
    ),
]


@pytest.mark.parametrize("name, text, fragments", BAD, ids=[b[0] for b in BAD])
def test_bad_input_exits_2(tmp_path, name, text, fragments):
    path = write(tmp_path, text, "bad.yaml")
    out = tmp_path / "reports"
    assert_rejected(invoke("pier-collision", path, "-o", out), path, out, fragments)


# --------------------------------------------------------------------------- CLI, examples


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.stem)
def test_examples_write_reports(tmp_path, path):
    out = tmp_path / "out"
    result = invoke("pier-collision", path, "-o", out)
    assert result.exit_code == 0, result.output
    assert "Traceback" not in result.output
    assert (out / f"{path.stem}.md").is_file() and (out / f"{path.stem}.html").is_file()
    svgs = sorted((out / f"{path.stem}_figures").glob("*.svg"))
    assert svgs and all(p.read_text().lstrip().startswith("<?xml") for p in svgs)


def test_three_figures_for_an_impact(tmp_path):
    path = EXAMPLES / "motorway-lorry-cantilever-pier.yaml"
    out = tmp_path / "out"
    assert invoke("pier-collision", path, "-o", out).exit_code == 0
    names = sorted(
        p.name.rsplit("-", 2)[-2] + "-" + p.name.rsplit("-", 2)[-1]
        for p in (out / f"{path.stem}_figures").glob("*.svg")
    )
    assert names == ["action-diagram.svg", "design-chart.svg", "time-history.svg"]


def test_check_examples():
    result = invoke("check", EXAMPLES)
    assert result.exit_code == 0, result.output
    assert "Traceback" not in result.output
    assert "0 not met" in result.stdout


def test_json_contract(tmp_path):
    path = EXAMPLES / "motorway-lorry-cantilever-pier.yaml"
    result = invoke("pier-collision", path, "-o", tmp_path / "r", "--json", "--format", "none")
    assert result.exit_code == 0
    doc = json.loads(result.stdout)
    assert doc["command"] == "pier-collision"
    results = doc["cases"][0]["results"]
    from actions_cli.units import registry

    for key, val in results.items():
        prefix = key.partition(":")[0]
        assert key in pc.RESULT_KEYS or prefix in pc.RESULT_KEY_PREFIXES, key
        if isinstance(val, dict):
            registry().Unit(val["unit"])
            assert math.isfinite(val["value"])
    assert isinstance(results["governing_model"], str)
    from actions_cli.commands import member_target

    member_only = {*member_target.RESULTS, *member_target.EFFECT_RESULTS, *member_target.MODAL_RESULTS}
    member_only.add("modal_base_moment")  # a member pier analysed multi-mode
    for key in set(pc.RESULT_KEYS) - member_only:  # a column pier: the member's keys are not given
        assert key in results, key


@pytest.mark.usefixtures("drawn_afresh")
def test_deterministic_output(tmp_path):
    path = EXAMPLES / "car-park-column.yaml"
    a, b = tmp_path / "a", tmp_path / "b"
    assert invoke("pier-collision", path, "-o", a).exit_code == 0
    assert invoke("pier-collision", path, "-o", b).exit_code == 0
    for f in a.rglob("*"):
        if f.is_file():
            assert f.read_bytes() == (b / f.relative_to(a)).read_bytes(), f.name


def test_design_chart_uses_500_runs_in_one_call():
    masses, speeds, forces = pc.chart_data(m=30e3, k=300e3, nu=0.0, M=20e3, K=100e6, zeta=0.05, v_max=37.5)
    assert forces.shape == (len(masses), len(speeds)) and forces.size >= 500
    # linear in speed: F(v)/v is the same at every speed for each mass
    ratio = forces / speeds
    assert ratio / ratio[:, :1] == pytest.approx(1.0, rel=1e-9)
    # the 30 t curve at 25 m/s is the applicability example's design force (independent: 2388.68 kN)
    row = list(masses).index(30e3)
    assert float(ratio[row, 0] * 25) == pytest.approx(2388.68e3, rel=0.005)


def test_pier_from_period_and_restitution(tmp_path):
    path = write(
        tmp_path,
        """\
        command: pier-collision
        cases:
          - name: period
            vehicle: {mass: 30 t, speed: 25 m/s, stiffness: 300 kN/m, restitution: 0.5}
            pier: {mass: 20 t, period: 0.08886 s, damping: 2 %}
        """,
    )
    (s,) = sheets(path)
    # K = 20e3·(2π/0.08886)² = 100.0 MN/m; V = 30·1.5·25/50 = 22.5 m/s;
    # cap = 20e3·22.5·2π/1.98692 = 1423.0 kN
    assert value(s, "pier_stiffness", "MN/m") == pytest.approx(100.0, rel=1e-3)
    assert value(s, "target_velocity", "m/s") == pytest.approx(22.5)
    assert value(s, "generalised_force", "kN") == pytest.approx(1423.0, rel=1e-3)
    sources = {row.symbol: row.source for row in s.inputs}
    assert sources[r"\nu"] == "given" and sources[r"\zeta"] == "given"


def test_lumped_pier_impact_height_is_compared_with_code_load_heights(tmp_path):
    text = textwrap.dedent("""\
        command: pier-collision
        cases:
          - name: lumped
            vehicle: {mass: 30 t, speed: 90 km/h, stiffness: 300 kN/m}
            pier: {mass: 20 t, stiffness: 100 MN/m, impact_height: 1.0 m}
            code_loads: [aashto-lrfd-3.6.5]
        """)
    path = write(tmp_path, text, "lumped.yaml")
    result = invoke("pier-collision", path, "-o", tmp_path / "r", "--format", "md")
    assert result.exit_code == 0, result.output
    md = (tmp_path / "r" / "lumped.md").read_text()
    # AASHTO LRFD 3.6.5 acts at 5 ft = 1.524 m; the impact is at 1.0 m: the sheet says so
    assert "AASHTO LRFD 3.6.5 vehicle collision, 6th edition (2012) and later (600 kip) at 1.524 m" in md


def test_impact_height_belongs_to_the_column(tmp_path):
    text = textwrap.dedent("""\
        command: pier-collision
        cases:
          - name: both
            vehicle: {mass: 30 t, speed: 90 km/h, stiffness: 300 kN/m}
            pier:
              impact_height: 1 m
              column:
                section: {shape: circular, diameter: 1.2 m}
                height: 7 m
                impact_height: 1.2 m
                elastic_modulus: 32 GPa
                density: 2500 kg/m^3
                support: cantilever
        """)
    path = write(tmp_path, text, "both.yaml")
    out = tmp_path / "r"
    assert_rejected(invoke("pier-collision", path, "-o", out), path, out, ["cases[0].pier", "column.impact_height"])


# --------------------------------------------------------------------------- one impact engine


def test_pier_demands_are_the_impact_commands_solution():
    from actions_cli.commands import impact
    from actions_cli.commands.pier_collision.demands import impact_problem, solve_demands
    from actions_cli.mechanics.impact import natural_period

    pier = pc.PierModel(20e3, 100e6, float(natural_period(M=20e3, K=100e6)), 0.05, None)
    d = solve_demands(m=30e3, k=300e3, nu=0.0, vr=25.0, pier=pier, rule="envelope")
    alone = impact.solve(impact_problem(m=30e3, k=300e3, nu=0.0, vr=25.0, pier=pier, rule="envelope"))
    # the same engine, the same numbers
    assert (d.impact.momentum, d.impact.target, d.impact.simplified) == (alone.momentum, alone.target, alone.simplified)
    assert (d.th.reaction_force, d.th.contact_force, d.th.end_time) == (
        alone.run.reaction_force,
        alone.run.contact_force,
        alone.run.end_time,
    )
    assert (d.V, d.F_gen, d.F_th) == (alone.V, alone.simplified.F, alone.run.reaction_force)
    # independent: V = 30·25/50 = 15 m/s; solve_ivp 2DOF peak 2388.68 kN (the applicability example)
    assert d.V == pytest.approx(15.0, rel=1e-12)
    assert d.F_th == pytest.approx(2388.68e3, rel=0.005)


@settings(max_examples=30, deadline=None)
@given(
    m=st.floats(1.0, 1e6),
    k=st.floats(1e3, 1e9),
    vr=st.floats(0.01, 100.0),
    M=st.floats(1.0, 1e8),
    K=st.floats(1e3, 1e12),
    T=st.floats(1e-4, 10.0),
    zeta=st.one_of(st.just(0.0), st.floats(1e-9, 0.5)),
    primary=st.sampled_from(["stiffness", "period"]),
)
def test_impact_problem_keeps_every_bit_of_the_si_values(m, k, vr, M, K, T, zeta, primary):
    from actions_cli.commands.pier_collision.demands import impact_problem

    case = impact_problem(
        m=m, k=k, nu=0.0, vr=vr, pier=pc.PierModel(M, K, T, zeta, None, primary=primary), rule="envelope"
    )
    p, t = case.projectile, case.target
    assert (p.mass, p.stiffness, p.velocity, t.mass, t.damping) == (m, k, vr, M, zeta)
    assert (t.period if primary == "period" else t.stiffness) == (T if primary == "period" else K)


def test_a_derived_value_beyond_the_range_is_a_calculation_error():
    from actions_cli.commands.pier_collision.demands import impact_problem
    from actions_cli.errors import CalculationError

    pier = pc.PierModel(1e3, 1e18, 1e-7, 0.05, None)  # a stiffness no case could give (above 1e15 N/m)
    with pytest.raises(CalculationError, match=r"target\.stiffness"):
        impact_problem(m=1e3, k=1e5, nu=0.0, vr=1.0, pier=pier, rule="envelope")
