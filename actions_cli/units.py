"""The one pint registry, parsing of quantities from case files, and display units.

Everything else in the package works on SI floats; this module is the edge where text such
as "36 km/h" becomes 10.0 (m/s) after its dimension is checked, and where SI results are
shown again in the units engineers read (kN, mm, t, ...).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import lru_cache

import pint


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The package's single unit registry, built on first use.

    Building pint's registry from its definition file takes ~0.2 s; pint's own on-disk
    cache (``cache_folder=":auto:"``, the user's cache folder) cuts that to ~0.02 s. When
    the cache cannot be used (a read-only home, say) the registry is built without it.
    """
    try:
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True, cache_folder=":auto:")
    except OSError:
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.formatter.default_format = "~"
    return ureg


@dataclass(frozen=True)
class Kind:
    """What a field measures: its name in messages, pint dimension, SI and display units."""

    name: str
    dimension: str
    si: str
    display: str
    example: str


KINDS: dict[str, Kind] = {
    k.name: k
    for k in [
        Kind("mass", "[mass]", "kg", "kg", "10 kg"),
        Kind("length", "[length]", "m", "m", "5 m"),
        Kind("displacement", "[length]", "m", "mm", "30 mm"),
        Kind("velocity", "[length]/[time]", "m/s", "m/s", "10 m/s"),
        Kind("acceleration", "[length]/[time]**2", "m/s^2", "m/s^2", "3 m/s^2"),
        Kind("force", "[force]", "N", "kN", "2.5 kN"),
        Kind("stiffness", "[force]/[length]", "N/m", "kN/m", "25 kN/m"),
        Kind("period", "[time]", "s", "s", "0.28 s"),
        Kind("duration", "[time]", "s", "s", "0.5 s"),
        Kind("modulus", "[pressure]", "Pa", "GPa", "32 GPa"),
        Kind("density", "[mass]/[length]**3", "kg/m^3", "kg/m^3", "2500 kg/m^3"),
        Kind("ratio", "", "", "", "0.5"),
    ]
}

# Display unit for each SI unit string used by the formulas (by kind, DESIGN.md).
DISPLAY_FOR_SI = {
    "kg": "kg",
    "m": "m",
    "m/s": "m/s",
    "m/s^2": "m/s^2",
    "N": "kN",
    "N/m": "kN/m",
    "s": "s",
    "Pa": "GPa",
    "N*s/m": "kN*s/m",
    "m^4": "m^4",
    "m^2": "m^2",
    "kg/m": "kg/m",
    "": "",
}

_KNM = re.compile(r"(?<![A-Za-z])[kKM]?Nm(?![A-Za-z])")


class QuantityError(ValueError):
    """A field's text is not a quantity of the expected kind (message is user-facing)."""


def _describe(value: object) -> str:
    return repr(value) if isinstance(value, str) else str(value)


def parse(value: object, kind: str) -> float:
    """Parse a YAML value as a quantity of ``kind`` and return it in SI units.

    Dimensional kinds need a unit ("10 kg"); a bare number is accepted only for the
    dimensionless kind "ratio" (which also takes "0.5 %" or "1/500"). NaN and infinity are
    rejected. Raises :class:`QuantityError` with a message naming what was expected.
    """
    spec = KINDS[kind]
    article = "an" if spec.name[0] in "aeiou" else "a"
    if isinstance(value, bool) or value is None or not isinstance(value, (int, float, str)):
        raise QuantityError(f"expected {article} {spec.name} such as '{spec.example}', got {_describe(value)}")
    if isinstance(value, (int, float)):
        if spec.dimension:
            raise QuantityError(
                f"expected {article} {spec.name} with a unit, such as '{spec.example}'; got the bare number {value}"
            )
        si = float(value)
    else:
        si = _parse_text(value.strip(), spec, article)
    if not math.isfinite(si):
        raise QuantityError(f"expected a finite {spec.name}, got {_describe(value)}")
    return si


def _parse_text(text: str, spec: Kind, article: str) -> float:
    ureg = registry()
    if _KNM.search(text):
        raise QuantityError(f"'{text}': write 'kN*m' (or 'kN m') for kilonewton-metres; 'kNm' is not kN·m")
    try:
        q = ureg.Quantity(text)
    except (pint.errors.UndefinedUnitError, pint.errors.DefinitionSyntaxError) as exc:
        raise QuantityError(f"expected {article} {spec.name} such as '{spec.example}', got '{text}' ({exc})") from None
    except Exception:  # noqa: BLE001 - pint's parser raises assorted errors on malformed text
        raise QuantityError(f"expected {article} {spec.name} such as '{spec.example}', got '{text}'") from None
    if not isinstance(q, pint.Quantity):  # a bare number written as text
        q = ureg.Quantity(float(q))
    if spec.dimension == "":
        if not q.dimensionless:
            raise QuantityError(f"expected a dimensionless {spec.name}, got '{text}' ({q.dimensionality})")
        return float(q.to("").magnitude)
    if q.dimensionless and q.units == ureg.dimensionless:
        raise QuantityError(f"expected {article} {spec.name} with a unit, such as '{spec.example}'; got '{text}'")
    if not q.check(spec.dimension):
        hint = ""
        if spec.name == "acceleration" and q.check("[mass]"):
            hint = "; 'g' is grams: write standard gravity as 'g0' (for example '0.3 g0')"
        raise QuantityError(
            f"expected {article} {spec.name} such as '{spec.example}', got '{text}' (a {_dimension_name(q)}){hint}"
        )
    return float(q.to(spec.si).magnitude)


_DIMENSION_NAMES = {
    "[mass]": "mass",
    "[length]": "length",
    "[time]": "time",
    "[length] / [time]": "velocity",
    "[length] / [time] ** 2": "acceleration",
    "[length] * [mass] / [time] ** 2": "force",
    "[mass] / [time] ** 2": "stiffness (force per length)",
    "[mass] / [length] / [time] ** 2": "pressure",
    "[length] ** 2 * [mass] / [time] ** 2": "energy or moment",
}


def _dimension_name(q: pint.Quantity) -> str:
    dim = str(q.dimensionality)
    return _DIMENSION_NAMES.get(dim, dim)


def convert(value: float, from_unit: str, to_unit: str) -> float:
    """Convert a float between two pint unit strings (identity when they are equal)."""
    if from_unit == to_unit:
        return value
    ureg = registry()
    return float(ureg.Quantity(value, from_unit).to(to_unit).magnitude)


def display_unit(si_unit: str) -> str:
    """The unit a sheet shows an SI quantity in (DESIGN.md: display units by kind)."""
    return DISPLAY_FOR_SI.get(si_unit, si_unit)


_POWER = re.compile(r"(?:\*\*|\^)(-?\d+)")
_G0 = re.compile(r"\bg0\b")
_SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def latex_unit(unit: str) -> str:
    """A pint unit string as upright LaTeX: ``m/s**2`` → ``\\mathrm{m/s^{2}}``, g0 → g."""
    if not unit:
        return ""
    text = _G0.sub("g", unit).replace("%", r"\%")
    text = _POWER.sub(lambda m: "^{" + m.group(1) + "}", text).replace("*", r"\,")
    return r"\mathrm{" + text + "}"


def pretty_unit(unit: str) -> str:
    """A pint unit string for tables: ``g0*s**2`` → ``g·s²``."""
    text = _G0.sub("g", unit)
    return _POWER.sub(lambda m: m.group(1).translate(_SUPERSCRIPTS), text).replace("*", "·")


def format_number(value: float, sig: int = 4, trim: bool = False) -> str:
    """A number to ``sig`` significant figures, without exponent for everyday magnitudes.

    ``trim`` drops trailing zeros (for values as the user gave them: "10 kg", not "10.00 kg").
    """
    if value == 0 or not math.isfinite(value):
        return f"{value:g}" if value else "0"
    magnitude = math.floor(math.log10(abs(value)))
    if -4 <= magnitude < 9:
        decimals = max(sig - 1 - magnitude, 0)
        text = f"{value:.{decimals}f}"
        if trim and "." in text:
            text = text.rstrip("0").rstrip(".")
        return text
    return f"{value:.{sig - 1}e}"
