"""Hostile and careless inputs (the README, "Bad input").

Each corpus entry is an audit reproducer or a variant of it. Every one must exit 2 with a
located message (``FILE:LINE: key.path: ...``), print no traceback, finish within seconds,
and leave the reports of an earlier run untouched.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import SECTION4

from actions_cli import expect, units, yamlio
from actions_cli.cases.base import MAX_CASES
from actions_cli.commands import impact as impact_cmd
from actions_cli.commands import pier_collision as pier_cmd
from actions_cli.commands import seismic as seismic_cmd

PROJECTILE = "{mass: 10 kg, velocity: 10 m/s, restitution: 1}"
TARGET = "{mass: 100 kg, period: 0.28 s}"


def impact(projectile=PROJECTILE, target=TARGET, extra="", head="command: impact\n"):
    """An impact file: the projectile on line 4, the target on line 5, ``extra`` from line 6."""
    return f"{head}cases:\n  - name: c\n    projectile: {projectile}\n    target: {target}\n{extra}"


def mass(text):
    return impact(projectile=f"{{mass: {text}, velocity: 10 m/s, restitution: 1}}")


def pier(
    vehicle="{mass: 30 t, speed: 90 km/h, stiffness: 300 kN/m}", pier_="{mass: 20 t, stiffness: 100 MN/m}", extra=""
):
    """A pier-collision file: the vehicle on line 4, the pier on line 5, ``extra`` from line 6."""
    return f"command: pier-collision\ncases:\n  - name: c\n    vehicle: {vehicle}\n    pier: {pier_}\n{extra}"


def code_load_force(text):
    return pier(extra=f"    code_loads: [{{name: X, force: {text}, reference: R}}]\n")  # line 6


def deceleration(text):
    return pier(extra=f"    approach: {{distance: 5 m, deceleration: {text}}}\n")  # line 6


def expected(value, key="reaction_force"):
    return impact(extra=f"    expect:\n      {key}: {value}\n")  # the value on line 7


MASS = "cases[0].projectile.mass"
NU = "cases[0].projectile.restitution"
FORCE = "cases[0].code_loads[0].force"
DECEL = "cases[0].approach.deceleration"
DEEP = 5000

# (id, command, file text or bytes, line, key path, fragments of the message)
CORPUS = [
    # --- numbers written side by side, commas, arithmetic (pint would multiply them)
    ("digit-groups", "impact", mass("1 500 kg"), 4, MASS, ["digit groups", "'1500 kg'"]),
    ("digit-groups-2", "impact", mass("2 500 kg"), 4, MASS, ["digit groups"]),
    ("digit-groups-million", "impact", mass("1 000 000 kg"), 4, MASS, ["digit groups"]),
    ("digit-groups-decimal", "impact", mass("1 500.5 kg"), 4, MASS, ["digit groups"]),
    ("digit-groups-nbsp", "impact", mass("1\u00a0500 kg"), 4, MASS, ["digit groups"]),
    ("digit-groups-underscore", "impact", mass("1_500 kg"), 4, MASS, ["digit groups"]),
    ("digit-groups-apostrophe", "impact", mass('"1\'500 kg"'), 4, MASS, ["digit groups"]),
    ("number-after-unit", "impact", mass("10 kg 5"), 4, MASS, ["only one number", "one number and one unit"]),
    ("two-quantities", "impact", mass("10 kg 5 g"), 4, MASS, ["only one number"]),
    (
        "feet-and-inches",
        "impact",
        impact(projectile="{mass: 10 kg, drop_height: 5 ft 3 in, restitution: 1}"),
        4,
        "cases[0].projectile.drop_height",
        ["only one number"],
    ),
    ("decimal-comma", "impact", mass("'10,5 kg'"), 4, MASS, ["commas", "'10.5 kg'"]),
    ("thousands-comma", "impact", mass("'1,500 kg'"), 4, MASS, ["commas", "'1500 kg'"]),
    (
        "decimal-comma-block-style",
        "impact",
        "command: impact\ncases:\n  - name: c\n    projectile:\n      mass: 10,5 kg\n"
        f"      velocity: 10 m/s\n      restitution: 1\n    target: {TARGET}\n",
        5,
        MASS,
        ["commas"],
    ),
    (
        "decimal-comma-ratio",
        "impact",
        impact(projectile="{mass: 10 kg, velocity: 10 m/s, restitution: '0,5'}"),
        4,
        NU,
        ["commas"],
    ),
    ("product-of-numbers", "impact", mass("2*5 kg"), 4, MASS, ["only one number"]),
    ("number-times-unit-times-number", "impact", mass("10 kg*2"), 4, MASS, ["only one number"]),
    ("unit-over-number", "impact", mass("10 kg/2"), 4, MASS, ["only one number"]),
    ("parenthesised-number", "impact", mass("(10) kg"), 4, MASS, ["does not start with a number"]),
    ("no-number", "impact", mass("kg"), 4, MASS, ["does not start with a number"]),
    ("fraction-with-unit", "impact", mass("1/2 kg"), 4, MASS, ["only without a unit"]),
    ("unit-minus-unit", "impact", mass("10 ft-lb"), 4, MASS, ["'-' is not read"]),
    # --- exponent operators and absurd lengths, refused before pint sees them (no hang)
    ("power-tower", "impact", mass("'10**10**10 kg'"), 4, MASS, ["powers of numbers", "'1e10'"]),
    ("power-tower-9", "impact", mass("'9**9**9 kg'"), 4, MASS, ["powers of numbers"]),
    ("caret-power", "impact", mass("'10^3 kg'"), 4, MASS, ["powers of numbers"]),
    ("long-quantity", "impact", mass("1" + "0" * 100_000 + " kg"), 4, MASS, ["longer than 64 characters"]),
    ("thousand-digit-mass", "impact", mass("9" * 1000 + " kg"), 4, MASS, ["longer than 64 characters"]),
    ("padded-quantity", "impact", mass("'10" + " " * 70 + "kg'"), 4, MASS, ["longer than 64"]),
    (
        "int-string-limit",
        "impact",
        impact(projectile="{mass: 10 kg, velocity: 10 m/s, restitution: 1" + "0" * 5000 + "}"),
        4,
        NU,
        ["5001 characters", "longer than 32"],
    ),
    (
        "long-bare-fraction",
        "impact",
        impact(projectile="{mass: 10 kg, velocity: 10 m/s, restitution: 0." + "0" * 5000 + "1}"),
        4,
        NU,
        ["longer than 32"],
    ),
    ("huge-mass", "impact", mass("1e308 kg"), 4, MASS, ["outside the range", "1e+15 kg"]),
    ("tiny-mass", "impact", mass("1e-300 kg"), 4, MASS, ["outside the range", "1e-12"]),
    ("overflowing-mass", "impact", mass("1e400 kg"), 4, MASS, ["finite"]),
    ("infinite-mass", "impact", mass("-inf kg"), 4, MASS, ["finite"]),
    # --- unit traps
    ("ton", "impact", mass("1.2 ton"), 4, MASS, ["short ton", "'t'", "'tonne'", "'short_ton'", "'long_ton'"]),
    ("tons", "impact", mass("2 tons"), 4, MASS, ["short ton"]),
    ("kiloton", "impact", mass("2 kton"), 4, MASS, ["short ton"]),
    ("megatonne", "impact", mass("30 Mt"), 4, MASS, ["megatonne", "'t'"]),
    ("hundredweight", "impact", mass("10 cwt"), 4, MASS, ["US hundredweight", "long_hundredweight"]),
    ("tesla-for-tonne", "impact", mass("30 T"), 4, MASS, ["tesla", "'t'"]),
    ("weight-for-mass", "impact", mass("10 kN"), 4, MASS, ["a force", "not a weight"]),
    (
        "kmph",
        "impact",
        impact(projectile="{mass: 10 kg, velocity: 36 kmph, restitution: 1}"),
        4,
        "cases[0].projectile.velocity",
        ["1000 mph", "'km/h'"],
    ),
    (
        "kmh-unknown",
        "impact",
        impact(projectile="{mass: 10 kg, velocity: 36 kmh, restitution: 1}"),
        4,
        "cases[0].projectile.velocity",
        ["unknown unit 'kmh'", "'km/h'"],
    ),
    (
        "mil",
        "impact",
        impact(projectile="{mass: 10 kg, drop_height: 50 mil, restitution: 1}"),
        4,
        "cases[0].projectile.drop_height",
        ["milliradian", "'thou'"],
    ),
    (
        "angle-for-ratio",
        "impact",
        impact(projectile="{mass: 10 kg, velocity: 10 m/s, restitution: 5 deg}"),
        4,
        NU,
        ["dimensionless number"],
    ),
    (
        "hertz-for-period",
        "impact",
        impact(target="{mass: 100 kg, period: 3.6 Hz}"),
        5,
        "cases[0].target.period",
        ["frequency", "1/f"],
    ),
    ("wrong-case-unit", "impact", impact(target="{mass: 100 KG, period: 0.28 s}"), 5, "cases[0].target.mass", ["'kg'"]),
    (
        "power-without-caret",
        "pier-collision",
        pier(extra="    approach: {distance: 5 m3}\n"),
        6,
        "cases[0].approach.distance",
        ["'m^3'"],
    ),
    ("short-ton-force", "pier-collision", code_load_force("100 ton_force"), 6, FORCE, ["short ton-force", "'tf'"]),
    ("pound-mass-for-force", "pier-collision", code_load_force("50000 lb"), 6, FORCE, ["'lbf'"]),
    ("knot-for-kilonewton", "pier-collision", code_load_force("500 kn"), 6, FORCE, ["knot", "'kN'"]),
    ("gallon-for-galileo", "pier-collision", deceleration("300 gal"), 6, DECEL, ["gallon", "'Gal'"]),
    ("grams-for-gravity", "pier-collision", deceleration("0.3 g"), 6, DECEL, ["grams", "'g0'"]),
    (
        "short-ton-density",
        "pier-collision",
        pier(
            pier_="{column: {section: {shape: circular, diameter: 1.2 m}, height: 7 m, impact_height: 1.2 m, "
            "elastic_modulus: 32 GPa, density: 2.5 ton/m^3, support: cantilever}}"
        ),
        5,
        "cases[0].pier.column.density",
        ["short ton"],
    ),
    # --- YAML structure
    ("deep-lists", "impact", impact(extra="    x: " + "[" * DEEP + "]" * DEEP + "\n"), 6, "", ["nested more than 32"]),
    ("deep-mappings", "impact", impact(extra="    x: " + "{a: " * DEEP + "1" + "}" * DEEP + "\n"), 6, "", ["32 deep"]),
    ("deep-mixed", "impact", impact(extra="    x: " + "[{a: " * DEEP + "1" + "}]" * DEEP + "\n"), 6, "", ["32 deep"]),
    ("nul-byte", "impact", impact().replace("name: c", "name: a\x00b").encode(), 3, "", ["U+0000 (NUL)", "column 12"]),
    ("bel-byte", "impact", impact().replace("name: c", "name: a\x07b").encode(), 3, "", ["U+0007 (BEL)"]),
    ("esc-byte", "impact", impact().replace("name: c", "name: a\x1b[31mb").encode(), 3, "", ["U+001B (ESC)"]),
    ("del-byte", "impact", impact().replace("name: c", "name: a\x7fb").encode(), 3, "", ["U+007F (DEL)"]),
    ("escaped-nul", "impact", impact().replace("name: c", 'name: "a\\0b"'), 3, "cases[0].name", ["U+0000"]),
    ("escaped-bel", "impact", impact().replace("name: c", 'name: "a\\ab"'), 3, "cases[0].name", ["U+0007"]),
    (
        "impossible-date",
        "impact",
        impact(head="command: impact\nproject: {date: 2026-13-45}\n"),
        2,
        "project.date",
        ["'2026-13-45' is not a valid date", "YYYY-MM-DD"],
    ),
    (
        "february-30",
        "impact",
        impact(head="command: impact\nproject: {date: 2026-02-30}\n"),
        2,
        "project.date",
        ["valid date"],
    ),
    (
        "date-as-list",
        "impact",
        impact(head="command: impact\nproject: {date: [1]}\n"),
        2,
        "project.date",
        ["expected text"],
    ),
    ("float-key", "impact", impact(extra="    1.5: 3\n"), 6, "cases[0]", ["a key must be text, got 1.5"]),
    ("int-key", "impact", impact(extra="    7: 3\n"), 6, "cases[0]", ["a key must be text, got 7"]),
    ("bool-key", "impact", impact(extra="    yes: 3\n"), 6, "cases[0]", ["got true", "quote the key"]),
    ("null-key", "impact", impact(extra="    null: 3\n"), 6, "cases[0]", ["a key must be text, got null"]),
    ("date-key", "impact", impact(extra="    2026-01-01: 3\n"), 6, "cases[0]", ["a key must be text"]),
    ("list-key", "impact", impact(extra="    ? [1, 2]\n    : 3\n"), 6, "cases[0]", ["not a list or a mapping"]),
    (
        "merge-non-mapping",
        "impact",
        impact(target="{<<: 5, mass: 100 kg, period: 0.28 s}"),
        5,
        "cases[0].target",
        ["merge"],
    ),
    (
        "duplicate-key-after-merge",
        "impact",
        impact(projectile="&p {mass: 10 kg, velocity: 10 m/s, restitution: 1}")
        + f"  - name: d\n    projectile: {{<<: *p, mass: 20 kg, mass: 30 kg}}\n    target: {TARGET}\n",
        7,
        "cases[1].projectile.mass",
        ["given twice"],
    ),
    # --- commands, names, sizes
    (
        "unknown-command",
        "impact",
        impact(head="command: rm -rf\n"),
        1,
        "command",
        ["unknown command 'rm -rf'", "impact, seismic, pier-collision"],
    ),
    ("command-not-text", "impact", impact(head="command: [impact]\n"), 1, "command", ["unknown command ['impact']"]),
    ("empty-case-name", "impact", impact().replace("name: c", "name: ''"), 3, "cases[0].name", ["cannot be empty"]),
    ("blank-case-name", "impact", impact().replace("name: c", "name: '   '"), 3, "cases[0].name", ["cannot be empty"]),
    (
        "duplicate-case-name",
        "impact",
        impact() + impact()[impact().index("  - name") :],
        6,
        "cases[1].name",
        ["already used by cases[0]"],
    ),
    (
        "duplicate-case-name-folded",
        "impact",
        impact() + impact()[impact().index("  - name") :].replace("name: c", "name: ' C '"),
        6,
        "cases[1].name",
        ["already used by cases[0]"],
    ),
    (
        "too-many-cases",
        "impact",
        impact() + impact()[impact().index("  - name") :] * MAX_CASES,
        2,
        "cases",
        ["101 cases", f"at most {MAX_CASES}"],
    ),
    (
        "large-file",
        "impact",
        impact() + ("# " + "x" * 98 + "\n") * 10_001,
        None,
        "",
        ["larger than 1 MB", "100 cases per file"],
    ),
    (
        "ordinary-cases-beyond-the-limits",
        "impact",
        "command: impact\ncases:\n"
        + "".join(f"  - name: c{i}\n    projectile: {PROJECTILE}\n    target: {TARGET}\n" for i in range(12_000)),
        None,
        "",
        ["larger than 1 MB", "50000 values", "100 cases per file"],
    ),
]

# --- expect: values checked at load time against the result's declared unit (line 7)
EXPECT = "cases[0].expect.reaction_force"
CORPUS += [
    (f"expect-{name}", "impact", expected(value), 7, EXPECT, fragments)
    for name, value, fragments in [
        ("mass-for-force", "4.08 kg", ["expected a force", "(a mass)"]),
        ("temperature", "4.08 degC", ["(a temperature)"]),
        ("bare-number", "4080", ["with a unit", "bare number 4080"]),
        ("knm", "4.08 kNm", ["'kN*m'"]),
        ("grams", "4.6 g", ["(a mass)"]),
        ("infinite-tolerance", "4.08 kN ± inf%", ["tolerance", "finite"]),
        ("overflowing-tolerance", "4.08 kN ± 1e400%", ["finite"]),
        ("nan-tolerance", "4.08 kN ± nan%", ["finite"]),
        ("negative-tolerance", "4.08 kN ± -1%", ["cannot be negative"]),
        ("useless-tolerance", "4.08 kN ± 200%", ["above 100%"]),
        ("tolerance-wrong-unit", "4.08 kN ± 10 mm", ["tolerance must be a percentage or in a unit of the value"]),
        ("tolerance-without-unit", "4.08 kN ± 0.1", ["tolerance must be"]),
        ("two-tolerances", "4.08 kN ± 1% ± 2%", ["one tolerance"]),
        ("word", "big", ["expected a force", "'big'"]),
        ("nan", "nan kN", ["finite"]),
        ("bool", "true", ["expected a force", "true"]),
        ("comma", "4,08 kN", ["commas"]),
        ("list-for-one-value", "[4 kN]", ["one value, not a list"]),
        ("mapping", "{a: 1}", ["expected a force"]),
        ("digit-groups", "4 080 N", ["digit groups"]),
        ("ton-force", "1 ton_force", ["short ton-force"]),
    ]
]
CORPUS += [
    (
        "expect-unknown-key",
        "impact",
        expected("4 kN", "reaction_forse"),
        7,
        "cases[0].expect.reaction_forse",
        ["did you mean 'reaction_force'"],
    ),
    (
        "expect-grams-for-acceleration",
        "impact",
        expected("4.6 g", "acceleration"),
        7,
        "cases[0].expect.acceleration",
        ["'g0'", "grams"],
    ),
    (
        "expect-number-for-text",
        "seismic",
        "command: seismic\ncases:\n  - name: c\n    site: {hazard_factor: 0.1, subsoil_class: Be}\n"
        "    importance_level: 2\n    expect:\n      earthquake_design_category: 2\n",
        7,
        "cases[0].expect.earthquake_design_category",
        ["this result is text"],
    ),
    (
        "expect-one-value-for-list",
        "seismic",
        "command: seismic\ncases:\n  - name: c\n    site: {hazard_factor: 0.1, subsoil_class: Be}\n"
        "    importance_level: 2\n    expect:\n      level_forces: 10 kN\n",
        7,
        "cases[0].expect.level_forces",
        ["this result is a list"],
    ),
    (
        "expect-code-load-force-in-metres",
        "pier-collision",
        pier(extra="    expect:\n      'code_load:aashto-lrfd-3.6.5': 2.6 m\n"),
        7,
        "cases[0].expect.code_load:aashto-lrfd-3.6.5",
        ["expected a force", "(a length)"],
    ),
]
# --- a per-cent slip beyond the range is an error with the % hint
CORPUS += [
    (
        "damping-five",
        "impact",
        impact(target="{mass: 100 kg, period: 0.28 s, damping: 5}"),
        5,
        "cases[0].target.damping",
        ["write '5 %'"],
    ),
    (
        "pier-damping-five",
        "pier-collision",
        pier(pier_="{mass: 20 t, stiffness: 100 MN/m, damping: 5}"),
        5,
        "cases[0].pier.damping",
        ["write '5 %'"],
    ),
    # the design-model choice is one of three words
    (
        "design-model-unknown",
        "impact",
        impact(extra="    design_model: largest\n"),
        6,
        "cases[0].design_model",
        ["envelope", "simplified", "time-history"],
    ),
    (
        "design-model-misspelt-key",
        "impact",
        impact(extra="    design_modle: envelope\n"),
        6,
        "cases[0].design_modle",
        ["design_model"],
    ),
    (
        "pier-design-model-unknown",
        "pier-collision",
        pier(extra="    design_model: 2dof\n"),
        6,
        "cases[0].design_model",
        ["envelope", "simplified", "time-history"],
    ),
]


def _earlier_report(out: Path) -> dict[Path, bytes]:
    """Reports of an earlier run into the same folder (the bad file has the same name)."""
    (out / "bad_figures").mkdir(parents=True)
    files = {
        out / "bad.md": b"# earlier\n",
        out / "bad.html": b"<p>earlier</p>\n",
        out / "bad_figures" / "01-c.svg": b"<svg/>",
    }
    for path, data in files.items():
        path.write_bytes(data)
    return files


@pytest.mark.parametrize("name, command, text, line, key, fragments", CORPUS, ids=[c[0] for c in CORPUS])
def test_hostile_input_is_refused_cleanly(tmp_path, cli, name, command, text, line, key, fragments):
    path = tmp_path / "bad.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    out = tmp_path / "reports"
    earlier = _earlier_report(out)
    start = time.perf_counter()
    result = cli(command, path, "-o", out)
    elapsed = time.perf_counter() - start
    assert result.exit_code == 2, result.output
    err = result.stderr
    assert "Traceback" not in result.output and "internal error" not in err
    where = f"{path}:{line}: " if line else f"{path}: "
    assert (where + (f"{key}: " if key else "")) in err, err[:2000]
    for fragment in fragments:
        assert fragment in err, f"{fragment!r} not in {err[:2000]!r}"
    assert {p: p.read_bytes() for p in earlier} == earlier, "an earlier report changed"
    assert sorted(out.rglob("*")) == sorted([*earlier, out / "bad_figures"]), "new files written"
    assert all(len(line_) < 400 for line_ in err.splitlines()), "a message echoes too much of the input"
    assert elapsed < 10, f"took {elapsed:.1f} s"


def test_one_message_per_bad_key(tmp_path, cli):
    for text in (impact(head="command: impact\nproject: {date: [1]}\n"), expected("{a: 1}")):
        path = tmp_path / "bad.yaml"
        path.write_text(text)
        err = cli("impact", path, "-o", tmp_path / "r").stderr
        assert len(err.strip().splitlines()) == 1, err


def test_messages_echo_at_most_about_80_characters(tmp_path, cli):
    long = "x" * 5000
    for command, text in (
        ("impact", impact(head=f"command: {long}\n")),
        ("impact", impact(extra=f"    {long}: 1\n")),
        ("impact", impact(projectile=f"{{mass: [{', '.join(['1'] * 3000)}], velocity: 10 m/s, restitution: 1}}")),
        ("impact", impact(head=f"command: impact\nproject: {{title: [{long}]}}\n")),
        ("impact", impact().replace("name: c", f"name: [{long}]")),
        (
            "seismic",
            f"command: seismic\ncases:\n  - name: c\n    site: {{location: {long}, subsoil_class: {long}}}\n"
            f"    importance_level: 2\n    structure: {{height: 10 m, system: {long}}}\n",
        ),
        ("pier-collision", pier(vehicle=f"{{preset: {long}}}", extra=f"    code_loads: [{long}]\n")),
    ):
        path = tmp_path / "bad.yaml"
        path.write_text(text)
        result = cli(command, path, "-o", tmp_path / "r")
        assert result.exit_code == 2
        for line in result.stderr.splitlines():
            assert line.count("x") <= 80 and line.count("1, ") <= 80, line[:300]


def test_every_case_and_every_rule_reported_in_one_run(tmp_path, cli):
    """A missing key in one case, both velocity and drop_height in another,
    stiffness and period in a third, and in a fourth the either/or rule with a missing field."""
    cases = [
        ("a", "{mass: 10 kg, velocity: 10 m/s}", TARGET),
        ("b", "{mass: 10 kg, velocity: 10 m/s, drop_height: 2 m, restitution: 1}", TARGET),
        ("c", PROJECTILE, "{mass: 100 kg, period: 0.28 s, stiffness: 5 kN/m}"),
        ("d", "{mass: 10 m, velocity: 10 m/s, drop_height: 2 m, stiffness: 1 kN/m, period: 1 s}", "{mass: 100 kg}"),
    ]
    text = "command: impact\ncases:\n" + "".join(
        f"  - name: {n}\n    projectile: {p}\n    target: {t}\n" for n, p, t in cases
    )
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    err = cli("impact", path, "-o", tmp_path / "r").stderr
    for expected_line in (
        f"{path}:4: cases[0].projectile.restitution: required key is missing",
        f"{path}:7: cases[1].projectile: give either 'velocity' or 'drop_height', not both",
        f"{path}:11: cases[2].target: give either 'period' or 'stiffness', not both",
        f"{path}:13: cases[3].projectile.mass: expected a mass",
        f"{path}:13: cases[3].projectile.restitution: required key is missing",
        f"{path}:13: cases[3].projectile: give either 'velocity' or 'drop_height', not both",
        f"{path}:13: cases[3].projectile: give either 'stiffness' or 'period', not both",
        f"{path}:14: cases[3].target: give 'period' or 'stiffness'",
    ):
        assert expected_line in err, (expected_line, err)
    assert len(err.strip().splitlines()) == 8, err  # each once


def test_merge_keys_override(tmp_path, cli):
    """`<<: *anchor` with a key written after it: the written key wins (YAML merge)."""
    text = (
        "command: impact\ncases:\n"
        f"  - name: a\n    projectile: &p {{mass: 10 kg, velocity: 10 m/s, restitution: 1}}\n    target: &t {TARGET}\n"
        "  - name: b\n    projectile: {<<: *p, mass: 20 kg}\n    target:\n      <<: *t\n      damping: 1 %\n"
        f"  - name: c\n    projectile: {{mass: 20 kg, velocity: 10 m/s, restitution: 1}}\n"
        "    target: {mass: 100 kg, period: 0.28 s, damping: 1 %}\n"
    )
    path = tmp_path / "merge.yaml"
    path.write_text(text)
    result = cli("impact", path, "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    a, b, c = json.loads(result.stdout)["cases"]
    assert b["results"] == c["results"] and b["results"] != a["results"]


def test_ratio_slip_warns_on_the_sheet(tmp_path, cli):
    """A bare damping above 20 % is computed as written, with a warning naming the key."""
    path = tmp_path / "slip.yaml"
    text = "command: impact\ncases:\n" + "".join(
        f"  - name: {n}\n    projectile: {PROJECTILE}\n    target: {{mass: 100 kg, period: 0.28 s, damping: {d}}}\n"
        for n, d in (("bare", "0.5"), ("quoted", "'0.5'"), ("usual", "0.15"), ("percent", "50 %"), ("small", "0.5 %"))
    )
    path.write_text(text)
    out = tmp_path / "r"
    result = cli("impact", path, "--json", "-o", out)
    assert result.exit_code == 0, result.output
    warnings = {c["name"]: c["warnings"] for c in json.loads(result.stdout)["cases"]}
    for name in ("bare", "quoted"):
        slip = [w for w in warnings[name] if "target.damping" in w]
        assert len(slip) == 1 and "write '0.5 %'" in slip[0] and "50 %" in slip[0], warnings[name]
    for name in ("usual", "percent", "small"):
        assert not [w for w in warnings[name] if "target.damping" in w], warnings[name]
    assert "target.damping: the bare number 0.5" in (out / "slip.md").read_text()


def test_pier_ratio_slip_warns(tmp_path, cli):
    path = tmp_path / "slip.yaml"
    path.write_text(pier(pier_="{mass: 20 t, stiffness: 100 MN/m, damping: 0.3}"))
    result = cli("pier-collision", path, "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    (case,) = json.loads(result.stdout)["cases"]
    assert any(w.startswith("pier.damping: the bare number 0.3") and "'0.3 %'" in w for w in case["warnings"])


def test_calculation_failure_names_the_case_once(tmp_path, cli):
    path = tmp_path / "weak.yaml"
    path.write_text(impact(target="{mass: 100 kg, capacity: [[0 mm, 0 kN], [1 mm, 0.1 kN]]}"))
    result = cli("impact", path, "-o", tmp_path / "r")
    assert result.exit_code == 1
    assert result.stderr.count("case 'c'") == 1, result.stderr


# --- files that are not regular files: a real process, so a blocking read would time out


def _actions(*args: str, timeout: float = 20) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "actions_cli", *args], capture_output=True, text=True, timeout=timeout, check=False
    )


def test_dev_zero_is_refused_without_reading_it(tmp_path):
    result = _actions("impact", "/dev/zero", "-o", str(tmp_path / "r"))
    assert result.returncode == 2 and "not a regular file" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs on this platform")
def test_fifo_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "case.yaml"
    os.mkfifo(fifo)
    result = _actions("impact", str(fifo), "-o", str(tmp_path / "r"))
    assert result.returncode == 2 and "not a regular file" in result.stderr


def test_folder_given_as_a_case_file(tmp_path, cli):
    (tmp_path / "cases.yaml").mkdir()
    result = cli("impact", tmp_path / "cases.yaml", "-o", tmp_path / "r")
    assert result.exit_code == 2 and "is a folder" in result.stderr


def test_hangs_are_refused_quickly_in_a_fresh_process(tmp_path):
    """The audit's hangs, end to end: each refused (exit 2) within seconds."""
    for text in (mass("'10**10**10 kg'"), mass("'9**9**9 kg'"), mass("1" * 100_000 + " kg")):
        path = tmp_path / "hang.yaml"
        path.write_text(text)
        start = time.perf_counter()
        result = _actions("impact", str(path), "--format", "none")
        assert result.returncode == 2 and time.perf_counter() - start < 10


# --- the declared result units are the ones the sheets report


@pytest.mark.parametrize("module", [impact_cmd, seismic_cmd, pier_cmd], ids=lambda m: m.COMMAND)
def test_every_example_result_has_its_declared_unit(module):
    """RESULT_KEYS is the one declaration of each result's unit: every result of every
    example is declared, with the same dimension (and text/list form) as computed."""
    from conftest import EXAMPLES, computed

    from actions_cli import commands

    ureg = units.registry()
    declared = commands.result_units(commands.load(module.COMMAND))
    seen = set()
    for path in sorted((EXAMPLES / module.COMMAND).glob("*.yaml")):
        for sheet in computed(path)[1]:
            for key, result in sheet.results.items():
                unit = declared.unit(key)
                value = result.value
                seen.add(key.partition(":")[0] if ":" in key else key)
                if unit is None:
                    assert isinstance(value, str), key
                elif isinstance(unit, tuple):
                    assert isinstance(value, list), key
                    for item in value:
                        assert ureg.Unit(item.unit).dimensionality == ureg.Unit(unit[0]).dimensionality, key
                else:
                    assert not isinstance(value, (str, list)), key
                    assert ureg.Unit(value.unit).dimensionality == ureg.Unit(unit).dimensionality, (key, value.unit)
    assert seen, "the examples computed no results"


def test_expectations_are_parsed_in_the_declared_unit():
    units_ = expect.ResultUnits({"f": "kN", "r": "", "t": None, "l": ("kN",)}, {"p": "kN"})
    assert expect.parse("4080 N ± 1%", units_.unit("f")).value == 4080
    assert expect.parse("0.5", units_.unit("r")).value == 0.5 and expect.parse(0.5, units_.unit("r")).value == 0.5
    assert expect.parse("II", units_.unit("t")).exact == "II"
    assert [e.value for e in expect.parse(["1 kN", "2 kN"], units_.unit("l"))] == [1, 2]
    assert units_.unit("p:any-id") == "kN"
    with pytest.raises(KeyError):
        units_.unit("q")
    got = expect.parse("4.08 kN ± 0%", "kN")
    assert got.rel == 0 and got.compare(units_and_value(4.08))[0] and not got.compare(units_and_value(4.0801))[0]
    assert expect.parse("4.08 kN ± 10 N", "kN").abs_tol == pytest.approx(0.01)


def units_and_value(value: float):
    from actions_cli.sheet import Quantity

    return Quantity(value, "kN")


# --- actions check


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


GOOD = SECTION4 + "    expect: {reaction_force: 4.08 kN ± 1%}\n"


def test_check_reports_a_bad_file_and_checks_the_rest(tmp_path, cli):
    _write(tmp_path / "a-good.yaml", GOOD)
    bad = _write(tmp_path / "b-bad.yaml", mass("1 500 kg").replace("command: impact", "command: impact"))
    _write(tmp_path / "c-good.yaml", GOOD)
    result = cli("check", tmp_path)
    assert result.exit_code == 2
    assert f"{bad}:4: {MASS}: " in result.stderr
    assert "checked 3 files: 2 expectations met" in result.stdout


def test_check_skips_hidden_folders_and_environments(tmp_path, cli):
    _write(tmp_path / "case.yaml", GOOD)
    for folder in (".venv", ".git", "node_modules", "venv", "env-with-cfg"):
        _write(tmp_path / folder / "lib" / "bad.yaml", "not: [a case file")
    (tmp_path / "env-with-cfg" / "pyvenv.cfg").write_text("home = /usr\n")
    _write(tmp_path / ".hidden.yaml", "not: [a case file")
    result = cli("check", tmp_path)
    assert result.exit_code == 0, result.output
    assert "checked 1 files" in result.stdout
    named = cli("check", tmp_path / ".venv")  # named explicitly: searched
    assert named.exit_code == 2 and "bad.yaml" in named.stderr


def test_check_missing_path_is_reported_with_the_rest(tmp_path, cli):
    good = _write(tmp_path / "good.yaml", GOOD)
    result = cli("check", good, tmp_path / "nope.yaml")
    assert result.exit_code == 2 and "nope.yaml: no such file or folder" in result.stderr
    assert "1 expectations met" in result.stdout


def test_check_fails_a_file_without_expectations(tmp_path, cli):
    path = _write(tmp_path / "plain.yaml", SECTION4)
    result = cli("check", path)
    assert result.exit_code == 1 and f"{path}: no expect: block" in result.stderr
    allowed = cli("check", path, "--allow-empty")
    assert allowed.exit_code == 0, allowed.output


def test_check_quiet_prints_nothing_on_success(tmp_path, cli):
    path = _write(tmp_path / "good.yaml", GOOD)
    result = cli("check", path, "--quiet")
    assert result.exit_code == 0 and result.stdout == "" and result.stderr == ""
    failing = _write(tmp_path / "failing.yaml", SECTION4 + "    expect: {reaction_force: 5 kN}\n")
    result = cli("check", failing, "--quiet")
    assert result.exit_code == 1 and "1 not met" in result.stdout


# --- the --format help is generated from the accepted values


def test_format_help_and_parser_agree(tmp_path, cli, case_file):
    from actions_cli.cli import REPORT_FORMATS

    help_text = " ".join(cli("impact", "--help").stdout.split())
    assert "both" not in help_text
    assert f"a comma-separated list of {', '.join(REPORT_FORMATS)}; or none" in help_text
    path = case_file(SECTION4, "s4.yaml")
    for value in (*REPORT_FORMATS, ",".join(REPORT_FORMATS), "none"):
        assert cli("impact", path, "-o", tmp_path / value, "--format", value).exit_code == 0, value
    assert cli("impact", path, "-o", tmp_path / "x", "--format", "both").exit_code == 2


def test_limits_are_those_the_readme_states():
    """README's "Bad input" section states the limits: keep them in step."""
    from conftest import ROOT

    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Bad input") :]
    section = section[: section.index("\n## ", 4)]
    for stated in (
        f"{yamlio.MAX_BYTES / 1e6:g} MB",
        f"{yamlio.MAX_NODES:,}".replace(",", " "),
        f"{yamlio.MAX_DEPTH} levels",
        f"{MAX_CASES} cases",
        f"{units.MAX_QUANTITY_CHARS} characters",
        f"{yamlio.MAX_NUMBER_CHARS} characters",
    ):
        assert stated in section, stated
    for trap in ("`ton`", "`cwt`", "`mil`", "`kmph`", "`Mt`", "`ton_force`", "`kNm`", "`g`"):
        assert trap in section, trap
