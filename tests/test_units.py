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
