"""Parsing quantities at the edge: dimensions, traps, display units."""

from __future__ import annotations

import pytest

from actions_cli import units


@pytest.mark.parametrize(
    "text, kind, si",
    [
        ("10 kg", "mass", 10.0),
        ("30 t", "mass", 30000.0),
        ("80000 lb", "mass", 36287.3896),  # 1 lb = 0.45359237 kg exactly
        ("36 km/h", "velocity", 10.0),
        ("50 mph", "velocity", 22.352),  # 1 mile = 1609.344 m
        ("25 kN/m", "stiffness", 25000.0),
        ("100 MN/m", "stiffness", 1e8),
        ("0.3 g0", "acceleration", 0.3 * 9.80665),
        ("3 m/s^2", "acceleration", 3.0),
        ("600 kip", "force", 600 * 4448.2216152605),
        ("5 ft", "length", 1.524),
        ("0.5 %", "ratio", 0.005),
        ("1/500", "ratio", 0.002),
        (0.77, "ratio", 0.77),
        ("32 GPa", "modulus", 32e9),
        ("2500 kg/m^3", "density", 2500.0),
        ("30 mm", "displacement", 0.03),
        ("126 ms", "period", 0.126),
    ],
)
def test_parse_to_si(text, kind, si):
    assert units.parse(text, kind) == pytest.approx(si, rel=1e-9)


@pytest.mark.parametrize(
    "value, kind, fragment",
    [
        ("10 m", "mass", "expected a mass"),
        (10, "mass", "bare number"),
        ("10", "mass", "with a unit"),
        ("0.3 g", "acceleration", "g0"),
        ("25 kNm", "force", "kN*m"),
        ("nan kg", "mass", "finite"),
        ("inf m/s", "velocity", "finite"),
        (float("nan"), "ratio", "finite"),
        (True, "ratio", "expected"),
        (None, "mass", "expected"),
        ([1, 2], "mass", "expected"),
        ("10 furlongz", "length", "unknown unit 'furlongz'"),
        ("5 kg", "ratio", "dimensionless"),
        ("3 m/", "length", "'m/' is not a unit expression"),
    ],
)
def test_parse_errors_are_clear(value, kind, fragment):
    with pytest.raises(units.QuantityError, match=None) as err:
        units.parse(value, kind)
    assert fragment in str(err.value)


def test_display_units_by_kind():
    assert units.display_unit("N") == "kN"
    assert units.display_unit("N/m") == "kN/m"
    assert units.convert(4080.0, "N", "kN") == pytest.approx(4.08)


def test_format_number():
    assert units.format_number(4.07999) == "4.080"
    assert units.format_number(81.0243) == "81.02"
    assert units.format_number(10.0, 6, trim=True) == "10"
    assert units.format_number(0.0) == "0"


# --- one number and one unit: traps refused, engineers' units accepted


@pytest.mark.parametrize(
    "text, kind, si",
    [
        ("1.2 t", "mass", 1200.0),
        ("1.2 tonne", "mass", 1200.0),
        ("1 short_ton", "mass", 907.18474),  # 2000 lb
        ("1 long_ton", "mass", 1016.0469088),  # 2240 lb
        ("1 long_hundredweight", "mass", 50.80234544),  # 112 lb
        ("2 kilotonne", "mass", 2e6),
        ("2000 lb", "mass", 907.18474),
        ("3 kips", "force", 3 * 4448.2216152605),
        ("10 lbf", "force", 44.482216152605),
        ("100 kgf", "force", 980.665),
        ("2 tf", "force", 2 * 9806.65),
        ("29000 ksi", "modulus", 29000 * 6894757.293168361),
        ("40 kph", "velocity", 40 / 3.6),
        ("10 knot", "velocity", 18520 / 3600),
        ("300 Gal", "acceleration", 3.0),
        ("40 thou", "displacement", 40 * 25.4e-6),
        ("1.5e3 kg", "mass", 1500.0),
        ("1.5E+3kg", "mass", 1500.0),
        (".5 kg", "mass", 0.5),
        ("+10 kg", "mass", 10.0),
        ("3 m/s²", "acceleration", 3.0),
        ("3 m/s**2", "acceleration", 3.0),
        ("2.5 t/m^3", "density", 2500.0),
        ("0 kg", "mass", 0.0),
        ("1e15 kg", "mass", 1e15),
        ("5 ‰", "ratio", 0.005),
    ],
)
def test_engineers_units_are_read(text, kind, si):
    assert units.parse(text, kind) == pytest.approx(si, rel=1e-9)


@pytest.mark.parametrize(
    "text, kind, fragment",
    [
        ("1 500 kg", "mass", "digit groups"),
        ("10,5 kg", "mass", "commas"),
        ("10 kg 5", "mass", "only one number"),
        ("10**10**10 kg", "mass", "powers of numbers"),
        ("9**9**9 kg", "mass", "powers of numbers"),
        ("1" * 65, "ratio", "longer than 64"),
        ("1 ton", "mass", "short ton"),
        ("1 tons", "mass", "short ton"),
        ("1 ton_force", "force", "short ton-force"),
        ("1 cwt", "mass", "hundredweight"),
        ("1 hundredweight", "mass", "hundredweight"),
        ("1 mil", "displacement", "milliradian"),
        ("1 kmph", "velocity", "'km/h'"),
        ("1 Mt", "mass", "megatonne"),
        ("5 rad", "ratio", "dimensionless number"),
        ("1e308 kg", "mass", "outside the range"),
        ("1e-13 m", "length", "outside the range"),
        (1e16, "ratio", "outside the range"),
        ("1/0", "ratio", "division by zero"),
    ],
)
def test_traps_and_malformed_quantities_are_refused(text, kind, fragment):
    with pytest.raises(units.QuantityError) as err:
        units.parse(text, kind)
    assert fragment in str(err.value)


def test_read_never_hands_numbers_to_pint():
    """A quantity is split before pint sees it: the magnitude is the written number."""
    magnitude, unit = units.read("1.5e3 kN*m/s^2")
    assert magnitude == 1500.0 and unit == units.registry().parse_units("kN*m/s^2")
    assert units.read("1/500") == (0.002, units.registry().dimensionless)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("10 kg**9**9**9", "a power of a power"),  # pint would compute 9**387420489 and never return
        ("10 kg^9^9", "a power of a power"),
        ("10 (kg**9)**9", "a power of a power"),
        ("10 m²^2", "a power of a power"),
        ("10 kg**99999", "powers of units beyond 6"),
        ("10 m⁹⁹⁹", "powers of units beyond 6"),
        ("10 m^-7", "powers of units beyond 6"),
    ],
)
def test_towers_and_large_powers_of_units_are_refused_before_pint(text, fragment):
    with pytest.raises(units.QuantityError, match=fragment):
        units.read(text)


def test_unit_powers_within_the_bound_are_read():
    assert units.parse("86.4e6 mm^4", "second moment of area") == pytest.approx(86.4e-6)
    assert units.parse("86.4e6 mm⁴", "second moment of area") == pytest.approx(86.4e-6)
    assert units.parse("3 m*s⁻²", "acceleration") == pytest.approx(3.0)
    # a record's unit (record.units) goes through the same reader
    with pytest.raises(units.QuantityError, match="a power of a power"):
        units.unit_factor("m/s**2**99", "acceleration")


# --- what pint said, kept between runs (units.Remembered) --------------------------------

REMEMBERED_TEXTS = [
    ("10 kg", "mass"),
    ("36 km/h", "velocity"),
    ("50 mph", "velocity"),
    ("25 kN/m", "stiffness"),
    ("0.3 g0", "acceleration"),
    ("600 kip", "force"),
    ("0.5 %", "ratio"),
    ("1/500", "ratio"),
    ("32 GPa", "modulus"),
    ("2500 kg/m^3", "density"),
    ("86.4e6 mm^4", "second moment of area"),
    ("126 ms", "period"),
    ("0 mm", "displacement"),
]


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    """An empty user cache and a process that has remembered nothing yet."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setattr(units, "REMEMBERED", units.Remembered())
    return tmp_path / "cache" / "actions-cli"


def _forget(monkeypatch) -> None:
    """A new process: the remembered answers are read from the file again."""
    monkeypatch.setattr(units, "REMEMBERED", units.Remembered())


def test_a_remembered_unit_gives_pints_number_to_the_last_bit(fresh_cache, monkeypatch):
    """Values read, converted and tolerances read in a later run, from the cache (pint not
    asked), are pint's to the last bit: each is compared with pint's own conversion here."""
    ureg = units.registry()
    first = [units.parse(text, kind) for text, kind in REMEMBERED_TEXTS]
    kinds = [units.KINDS[k] for _, k in REMEMBERED_TEXTS]
    shown = [units.convert(v, spec.si, spec.display) for v, spec in zip(first, kinds, strict=True)]
    tolerances = [units.tolerance("0.01 m", "mm"), units.tolerance("1 %", "kN"), units.tolerance("2 lbf", "kN")]
    units.remember()
    (stored,) = fresh_cache.glob("units-*.json")
    _forget(monkeypatch)
    monkeypatch.setattr(units, "registry", lambda: pytest.fail("pint asked for a remembered unit"))
    again = [units.parse(text, kind) for text, kind in REMEMBERED_TEXTS]
    assert again == first
    for value, (text, kind) in zip(again, REMEMBERED_TEXTS, strict=True):
        number, unit = text.split(" ") if " " in text else (text, "")
        spec = units.KINDS[kind]
        target = ureg.parse_units(spec.si) if spec.si else ureg.dimensionless
        expected = float(ureg.Quantity(float(eval(number)), unit or "dimensionless").to(target).magnitude)
        assert value.hex() == expected.hex(), text
    assert [units.convert(v, spec.si, spec.display) for v, spec in zip(again, kinds, strict=True)] == shown
    assert [units.tolerance("0.01 m", "mm"), units.tolerance("1 %", "kN"), units.tolerance("2 lbf", "kN")] == tolerances
    assert tolerances[0] == (0.01, ("abs", float(ureg.Quantity(0.01, "m").to("mm").magnitude)))
    assert tolerances[1] == (1.0, ("rel", 0.01))
    assert stored.exists()


def test_a_remembered_unit_is_checked_as_before(fresh_cache, monkeypatch):
    """A unit remembered for one kind is not taken for another, and a value that is out of
    range or not finite is refused as it is without the cache."""
    units.parse("10 kN", "force")
    units.remember()
    _forget(monkeypatch)
    with pytest.raises(units.QuantityError, match="expected a mass"):
        units.parse("10 kN", "mass")
    with pytest.raises(units.QuantityError, match="outside the range"):
        units.parse("1e30 kN", "force")
    with pytest.raises(units.QuantityError, match="unknown unit"):
        units.parse("10 kNN", "force")


def test_a_corrupt_or_foreign_cache_is_ignored(fresh_cache, monkeypatch):
    """A cache file that is not JSON, cut short, altered (its checksum does not match), or
    whose entries are of the wrong type is read as empty (or without those entries): the
    numbers are pint's."""
    import json

    units.parse("36 km/h", "velocity")
    units.remember()
    (stored,) = fresh_cache.glob("units-*.json")
    good = json.loads(stored.read_text())
    assert good["entries"]["si|km/h|m/s"] == 1 / 3.6
    wrong_types = {"si|km/h|m/s": "fast", "si|t|kg": -1e400, "si|m|m": 1.0}
    altered = {**good, "entries": {**good["entries"], "si|km/h|m/s": 3.0}}  # its checksum no longer matches
    texts = ["{not json", "[1, 2]", "", stored.read_text()[:-9], json.dumps(altered)]
    texts.append(json.dumps({"entries": wrong_types, "check": units._checksum(wrong_types)}))
    for text in texts:
        stored.write_text(text)
        _forget(monkeypatch)
        assert units.parse("36 km/h", "velocity") == 10.0
        assert units.parse("2 t", "mass") == 2000.0
        assert units.parse("3 m", "length") == 3.0


def test_the_cache_file_is_named_by_the_version_and_the_source(monkeypatch):
    import actions_cli

    name = units.Remembered.file_name()
    monkeypatch.setattr(actions_cli, "__version__", "0.0.0-other")
    assert units.Remembered.file_name() != name


def test_a_cache_that_cannot_be_written_only_costs_time(tmp_path, monkeypatch):
    (tmp_path / "file").write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "file"))
    _forget(monkeypatch)
    assert units.parse("36 km/h", "velocity") == 10.0
    units.remember()  # no error
    assert (tmp_path / "file").read_text() == ""


def test_a_run_with_remembered_units_imports_no_pint(tmp_path):
    """The second run of a case file (its units remembered by the first) gives the same JSON
    without importing pint, matplotlib, jinja2 or rich."""
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    example = Path(__file__).resolve().parents[1] / "examples" / "impact" / "nonlinear-target.yaml"
    script = (
        "import sys\nfrom actions_cli.cli import main\n"
        f"sys.argv = ['actions', 'impact', {str(example)!r}, '--json', '--format', 'none', '--jobs', '1']\n"
        "try:\n    main()\nexcept SystemExit:\n    pass\n"
        "heavy = [m for m in ('pint', 'matplotlib', 'jinja2', 'rich') if m in sys.modules]\n"
        "print('HEAVY:' + ','.join(heavy))\n"
    )
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path / "cache")}
    runs = [subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120)]
    runs.append(subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120))
    for run in runs:
        assert run.returncode == 0, run.stderr
    first, second = (r.stdout.rsplit("HEAVY:", 1) for r in runs)
    assert first[1].strip() == "pint"
    assert second[1].strip() == ""
    assert json.loads(first[0]) == json.loads(second[0]) and first[0] == second[0]


def test_without_its_source_the_cache_is_not_used(fresh_cache, monkeypatch):
    """Where the unit code's source cannot be read (so the cache file cannot be named by it),
    nothing is kept: every run asks pint."""
    monkeypatch.setattr(units, "__file__", str(fresh_cache / "missing" / "units.py"))
    assert units.Remembered.file_name() is None
    assert units.parse("36 km/h", "velocity") == 10.0
    units.remember()
    assert not fresh_cache.exists() or not list(fresh_cache.glob("units-*.json"))


def test_a_pint_cache_another_run_is_still_writing_is_not_read(tmp_path):
    """pint writes its registry cache in place, so a run that starts while another writes it reads
    half a pickle (two test workers starting at once did): the registry is then built without it."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path / "cache")}
    script = "from actions_cli import units\nprint(units.parse('36 km/h', 'velocity'))\n"
    runs = [subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120)]
    pickles = list((tmp_path / "cache" / "actions-cli" / "pint").glob("*.pickle"))
    assert pickles  # pint kept its registry there
    for path in pickles:
        path.write_bytes(b"")  # as another run leaves it between making the file and writing it
    for path in (tmp_path / "cache" / "actions-cli").glob("units-*.json"):
        path.unlink()  # so that pint is asked
    runs.append(subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120))
    assert [r.returncode for r in runs] == [0, 0], runs[-1].stderr
    assert [r.stdout.strip() for r in runs] == ["10.0", "10.0"]
