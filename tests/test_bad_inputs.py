"""A corpus of bad input files: each exits 2 with one clear, located message, no traceback,
and writes no report files."""

from __future__ import annotations

import pytest
from conftest import assert_rejected

GOOD_PROJECTILE = "{mass: 10 kg, velocity: 10 m/s, restitution: 1}"
GOOD_TARGET = "{mass: 100 kg, period: 0.28 s}"


def case(projectile=GOOD_PROJECTILE, target=GOOD_TARGET, extra=""):
    return f"command: impact\ncases:\n  - name: c\n    projectile: {projectile}\n    target: {target}\n{extra}"


CORPUS = [
    # (id, file text or bytes, fragments the message must contain)
    (
        "wrong-dimension",
        case(projectile="{mass: 10 m, velocity: 10 m/s, restitution: 1}"),
        ["cases[0].projectile.mass", "expected a mass", "'10 m'"],
    ),
    (
        "bare-number",
        case(projectile="{mass: 10, velocity: 10 m/s, restitution: 1}"),
        ["cases[0].projectile.mass", "bare number"],
    ),
    (
        "negative-mass",
        case(projectile="{mass: -10 kg, velocity: 10 m/s, restitution: 1}"),
        ["cases[0].projectile.mass", "greater than 0"],
    ),
    ("zero-mass", case(target="{mass: 0 kg, period: 0.28 s}"), ["cases[0].target.mass", "greater than 0"]),
    (
        "nu-above-one",
        case(projectile="{mass: 10 kg, velocity: 10 m/s, restitution: 1.2}"),
        ["cases[0].projectile.restitution", "at most 1"],
    ),
    (
        "nu-below-zero",
        case(projectile="{mass: 10 kg, velocity: 10 m/s, restitution: -0.1}"),
        ["cases[0].projectile.restitution", "at least 0"],
    ),
    (
        "velocity-and-drop-height",
        case(projectile="{mass: 10 kg, velocity: 10 m/s, drop_height: 2 m, restitution: 1}"),
        ["cases[0].projectile", "'velocity' or 'drop_height', not both"],
    ),
    (
        "neither-velocity-nor-drop-height",
        case(projectile="{mass: 10 kg, restitution: 1}"),
        ["cases[0].projectile", "give 'velocity' or 'drop_height'"],
    ),
    (
        "unknown-key",
        case(projectile="{mass: 10 kg, velocty: 10 m/s, restitution: 1}"),
        ["cases[0].projectile.velocty", "unknown key", "did you mean 'velocity'"],
    ),
    ("malformed-yaml", "command: impact\ncases: [\n  - name: x\n", ["malformed YAML"]),
    ("empty-file", "", ["empty"]),
    ("non-mapping-top-level", "- 1\n- 2\n", ["top level must be a mapping"]),
    (
        "python-object-tag",
        case(extra="    expect: !!python/object/apply:os.system ['echo hacked']\n"),
        ["unsupported YAML tag"],
    ),
    ("nan", case(target="{mass: 100 kg, period: .nan}"), ["cases[0].target.period", "expected a period"]),
    ("nan-text", case(target="{mass: 100 kg, period: nan s}"), ["cases[0].target.period", "finite"]),
    (
        "inf",
        case(projectile="{mass: 10 kg, velocity: inf m/s, restitution: 1}"),
        ["cases[0].projectile.velocity", "finite"],
    ),
    (
        "huge-alias-expansion",
        "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
        + "".join(f"{chr(98 + i)}: &{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 10) + "]\n" for i in range(7))
        + "command: impact\ncases: []\n",
        ["alias expansion"],
    ),
    ("non-utf8", b"command: impact\ncases:\n  - name: \xff\xfe\n", ["not UTF-8"]),
    # the acceleration field of the package is pier-collision's approach.deceleration
    (
        "grams-for-acceleration",
        "command: pier-collision\ncases:\n  - name: c\n"
        "    vehicle: {mass: 30 t, speed: 90 km/h, stiffness: 300 kN/m}\n"
        "    approach: {distance: 5 m, deceleration: 0.3 g}\n"
        "    pier: {mass: 20 t, stiffness: 100 MN/m}\n",
        ["cases[0].approach.deceleration", "g0", "grams"],
    ),
    (
        "knm",
        case(projectile="{mass: 10 kg, velocity: 10 m/s, restitution: 1, stiffness: 25 kNm}"),
        ["cases[0].projectile.stiffness", "kN*m"],
    ),
    ("no-cases", "command: impact\ncases: []\n", ["cases", "at least one"]),
    (
        "missing-restitution",
        case(projectile="{mass: 10 kg, velocity: 10 m/s}"),
        ["cases[0].projectile.restitution", "required"],
    ),
    (
        "stiffness-and-period",
        case(target="{mass: 100 kg, period: 0.28 s, stiffness: 50 kN/m}"),
        ["cases[0].target", "not both"],
    ),
    ("wrong-command", case().replace("command: impact", "command: seismic"), ["command", "actions seismic"]),
    ("duplicate-key", "command: impact\ncommand: impact\ncases: []\n", ["given twice"]),
    (
        "unknown-expect-key",
        case(extra="    expect: {reaction_forse: 4 kN}\n"),
        ["cases[0].expect.reaction_forse", "did you mean 'reaction_force'"],
    ),
    (
        "bad-expect-tolerance",
        case(extra="    expect: {reaction_force: 4 kN ± lots}\n"),
        ["cases[0].expect.reaction_force"],
    ),
    (
        "capacity-not-from-origin",
        case(target="{mass: 100 kg, capacity: [[1 mm, 0 kN], [30 mm, 2 kN]]}"),
        ["cases[0].target", "start at"],
    ),
    ("unknown-top-level-key", case() + "projet: {title: x}\n", ["projet", "did you mean 'project'"]),
]


@pytest.mark.parametrize("name, text, fragments", CORPUS, ids=[c[0] for c in CORPUS])
def test_bad_input_exits_2_cleanly(tmp_path, cli, name, text, fragments):
    path = tmp_path / "bad.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    out = tmp_path / "reports"
    command = "pier-collision" if name == "grams-for-acceleration" else "impact"
    assert_rejected(cli(command, path, "-o", out), path, out, fragments)


def test_line_numbers_point_at_the_key(tmp_path, cli):
    path = tmp_path / "bad.yaml"
    path.write_text(
        "command: impact\ncases:\n  - name: c\n    projectile:\n      mass: 10 m\n"
        "      velocity: 10 m/s\n      restitution: 1\n    target: {mass: 100 kg, period: 0.28 s}\n"
    )
    result = cli("impact", path, "-o", tmp_path / "r")
    assert f"{path}:5: cases[0].projectile.mass" in result.stderr


def test_all_errors_of_a_file_reported_together(tmp_path, cli):
    path = tmp_path / "bad.yaml"
    path.write_text(case(projectile="{mass: -1 kg, velocity: 10 m, restitution: 3}"))
    result = cli("impact", path, "-o", tmp_path / "r")
    assert result.exit_code == 2
    for key in ("projectile.mass", "projectile.velocity", "projectile.restitution"):
        assert key in result.stderr


def test_one_bad_file_among_good_ones_writes_nothing(tmp_path, cli, case_file):
    from conftest import SECTION4

    good = case_file(SECTION4, "good.yaml")
    bad = case_file(case(projectile="{mass: -1 kg, velocity: 10 m/s, restitution: 1}"), "bad.yaml")
    out = tmp_path / "reports"
    result = cli("impact", good, bad, "-o", out)
    assert result.exit_code == 2
    assert not out.exists()


def test_missing_file(tmp_path, cli):
    result = cli("impact", tmp_path / "nope.yaml", "-o", tmp_path / "r")
    assert result.exit_code == 2 and "cannot read" in result.stderr
