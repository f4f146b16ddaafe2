"""The one pint registry, parsing of quantities from case files, and display units.

Everything else in the package works on SI floats; this module is the edge where text such
as "36 km/h" becomes 10.0 (m/s) after its dimension is checked, and where SI results are
shown again in the units engineers read (kN, mm, t, ...).

pint is imported only when a unit is met for the first time: what pint says of each unit
expression a run reads or converts (its factor to the SI unit asked for, or a dimension's
name) is kept in the user's cache (:class:`Remembered`), so that a later run that reads the
same units gives the same numbers without importing pint (importing it and building its
registry is about a quarter of a second, a third of a run that writes no report).
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from actions_cli.errors import shown

if TYPE_CHECKING:
    import pint


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The package's single unit registry, built on first use.

    Building pint's registry from its definition file takes ~0.2 s; pint's own on-disk
    cache (in the tool's cache folder, :func:`actions_cli.cache.folder`) cuts that to
    ~0.02 s. When the cache cannot be used (a read-only home, a file another run is still
    writing, a damaged file) the registry is built without it.
    """
    import pint

    from actions_cli import cache

    try:
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True, cache_folder=str(cache.folder() / "pint"))
    except Exception:  # noqa: BLE001 - no cache to be had (a read-only home), one that another process is
        # writing (pint writes its cache in place: a run started at the same time reads half a pickle) or a
        # damaged one: unpickling raises whatever it met, and the registry is built without the cache
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.formatter.default_format = "~"
    return ureg


class Remembered:
    """pint's answers about unit expressions, kept between runs in the user's cache.

    Entries (key → value): ``si|EXPR|SI`` → the factor taking a number in EXPR to SI (the
    quantity text was accepted: the unit is known, not a trap, of SI's dimension); ``cv|A|B``
    → the factor from unit A to unit B; ``dim|U`` → the name of U's dimension; ``tol|T|V`` →
    how a tolerance in unit T reads for a value in unit V (``rel``, or its factor). pint
    converts a number by multiplying it by such a factor, so ``x * factor`` is its answer to
    the last bit; an entry is made only when that was checked on the number at hand, and only
    from an answer that was not an error (an error is always pint's own, with its message).

    The file is named by a digest of the package's version, this module's source and pint's
    version and unit definitions, so that a change to any of them starts a new file; a file
    that cannot be read, or an entry of the wrong type, is ignored.
    """

    def __init__(self) -> None:
        self._entries: dict[str, Any] | None = None
        self._new: dict[str, Any] = {}
        self._name: str | None = ""  # "": not yet found

    def _file(self) -> str | None:
        if self._name == "":
            self._name = self.file_name()
        return self._name

    @staticmethod
    def file_name() -> str | None:
        """The cache file's name, or None (no cache) where this module's source cannot be read."""
        import importlib.util
        from pathlib import Path

        from actions_cli import __version__, cache

        try:
            parts: list[str | bytes] = [__version__, Path(__file__).read_bytes()]
        except OSError:
            return None
        spec = importlib.util.find_spec("pint")
        if spec is not None and spec.origin:
            package = Path(spec.origin).parent
            parts += sorted(p.name for p in package.parent.glob("pint-*.dist-info"))
            for definitions in ("default_en.txt", "constants_en.txt"):
                try:
                    parts.append((package / definitions).read_bytes())
                except OSError:
                    parts.append(definitions)
        return f"units-{cache.digest(*parts)}.json"

    @staticmethod
    def _read(name: str | None) -> dict[str, Any]:
        """The entries of the cache file ``name``: none if it is unreadable or its checksum
        does not match (a file cut short or altered), without those of the wrong type."""
        from actions_cli import cache

        if name is None:
            return {}

        stored = cache.read_json(name)
        entries = stored.get("entries") if isinstance(stored, dict) else None
        if not isinstance(entries, dict) or stored.get("check") != _checksum(entries):
            return {}
        return {k: v for k, v in entries.items() if _valid(k, v)}

    def _load(self) -> dict[str, Any]:
        if self._entries is None:
            self._entries = self._read(self._file())
        return self._entries

    def get(self, key: str) -> Any:
        return self._load().get(key)

    def put(self, key: str, value: Any) -> None:
        if _valid(key, value):
            if not self._new:  # saved at exit too (a worker process saves after each file: it exits by os._exit)
                import atexit

                atexit.register(self.save)
            self._load()[key] = value
            self._new[key] = value

    def save(self) -> None:
        """Write the entries made in this process (merged with the file as it is now)."""
        if not self._new:
            return
        from actions_cli import cache

        name = self._file()
        if name is None:
            return
        merged = {**self._read(name), **self._new}
        cache.write_json(name, {"entries": merged, "check": _checksum(merged)})
        self._new = {}


def _checksum(entries: dict[str, Any]) -> str:
    import json

    from actions_cli import cache

    return cache.digest(json.dumps(entries, sort_keys=True, allow_nan=True))


def _valid(key: object, value: object) -> bool:
    """Whether a cache entry has the type its kind of key calls for."""
    if not isinstance(key, str):
        return False
    kind = key.split("|", 1)[0]
    if kind in ("si", "cv"):
        return _factor(value)
    if kind == "dim":
        return isinstance(value, str) and bool(value)
    if kind == "tol":
        return value == "rel" or _factor(value)
    return False


def _factor(value: object) -> bool:
    return isinstance(value, float) and math.isfinite(value) and value != 0


REMEMBERED = Remembered()
"""This process's view of the cache of pint's answers (saved by :func:`remember`)."""


def remember() -> None:
    """Keep what pint said in this process in the user's cache (call once the work is done)."""
    REMEMBERED.save()


def _key(*parts: str) -> str:
    return "|".join(parts)


def _learned(key: str, factor: float, x: float, answer: float) -> None:
    """Keep ``factor`` under ``key`` if multiplying by it gives pint's ``answer`` for ``x``."""
    if isinstance(answer, float) and x * factor == answer and math.copysign(1, x * factor) == math.copysign(1, answer):
        REMEMBERED.put(key, factor)


def _is_multiplicative(unit: Any) -> bool:
    return bool(registry().Quantity(1.0, unit)._is_multiplicative)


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
        Kind("section dimension", "[length]", "m", "mm", "300 mm"),
        Kind("mass per length", "[mass]/[length]", "kg/m", "kg/m", "120 kg/m"),
        Kind("area", "[length]**2", "m^2", "mm^2", "5210 mm^2"),
        Kind("second moment of area", "[length]**4", "m^4", "mm^4", "86.4e6 mm^4"),
        Kind("ratio", "", "", "", "0.5"),
    ]
}

# Display unit for each SI unit string used by the formulas (by kind: docs/architecture.md, "Units").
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
    "N*m": "kN*m",
    "": "",
}


class QuantityError(ValueError):
    """A field's text is not a quantity of the expected kind (message is user-facing)."""


# --- reading "one number, one unit" ---------------------------------------------------
#
# pint evaluates a quantity string as arithmetic: "1 500 kg" is 1 × 500 kg, "10,5 kg" is
# 105 kg, "10**10**10 kg" never returns. So the text is split here into ONE decimal
# number and ONE unit expression, and pint only ever sees the unit expression.

MAX_QUANTITY_CHARS = 64
"""Longest quantity string read (the longest in the examples is about 20 characters)."""

MAX_MAGNITUDE = 1e15
MIN_MAGNITUDE = 1e-12
"""Accepted range of a non-zero value in SI units: far beyond any structure, and far from
the limits of floating point (1e308), so that squares and products of inputs stay finite."""

ACCEPTED_FORM = "one number and one unit, such as '1500 kg', '10.5 kg', '1.5e3 kg' or '36 km/h'"

NUMBER = r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"
"""A decimal number as quantity strings write it: 10, 10.5, .5, 1.5e3 (no digit groups)."""
_SPLIT = re.compile(rf"^(?P<num>{NUMBER})(?:\s*/\s*(?P<den>{NUMBER})(?![\w.]))?\s*(?P<unit>.*)$", re.S)
_NONFINITE = re.compile(r"^[-+]?(?:inf(?:inity)?|nan)(?![A-Za-z])", re.I)
_DIGIT_GROUPS = re.compile(r"^[-+]?\d{1,3}(?:[ \u00a0\u202f']\d{3})+(?!\d)|^[-+]?\d+[_']\d")
_EXPONENT_ON_NUMBER = re.compile(rf"^{NUMBER}\s*(?:\*\*|\^)")
# a unit expression: names (g0 and g_0 included), powers, and the operators * / · . ( )
_UNIT_NAME = re.compile(r"[^\W\d]\w*|%|‰")
_UNIT_POWER = re.compile(r"(?:\*\*|\^)\s*\(?\s*[-+]?\d+(?:\.\d+)?\s*\)?|[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+")
_UNIT_OPERATORS = re.compile(r"^[\s*/·.()]*$")
_KNM = re.compile(r"(?<![A-Za-z])[kKM]?Nm(?![A-Za-z])")
#: Largest power of a unit read (the tool's kinds need at most m^4): pint evaluates a tower of
#: powers such as kg**9**9**9 as the integer 9**387420489 and never returns, so powers are
#: bounded, and a power of a power refused, before pint sees the expression.
MAX_UNIT_POWER = 6
_POWER_VALUE = re.compile(r"(?:\*\*|\^)\s*\(?\s*([-+]?\d+(?:\.\d+)?)|([⁻]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)")
_POWER_OF_POWER = re.compile(
    r"(?:\*\*|\^)\s*\(?\s*[-+]?\d+(?:\.\d+)?\s*\)?\s*(?:\*\*|\^|[⁻⁰¹²³⁴⁵⁶⁷⁸⁹])|[⁰¹²³⁴⁵⁶⁷⁸⁹]\s*(?:\*\*|\^)"
)


def _malformed(text: str, why: str) -> QuantityError:
    return QuantityError(f"{shown(text)}: {why}; write {ACCEPTED_FORM}")


def read(text: str) -> tuple[float, pint.Unit]:
    """Split quantity text into one finite number and one pint unit (dimensionless if none).

    Accepted: a decimal number (``10``, ``10.5``, ``.5``, ``1.5e3``), or a fraction of two
    (``1/500``) with no unit, then at most one unit expression (``kg``, ``km/h``, ``kN*m``,
    ``kg/m^3``, ``%``). Refused with a message naming the accepted form: digit groups
    (``1 500 kg``), commas (``10,5 kg``, ``1,500 kg``), a second number (``10 kg 5``),
    arithmetic or exponent operators on numbers (``2*5 kg``, ``10**3 kg``), text longer than
    MAX_QUANTITY_CHARS, infinity, NaN, and units that are traps (see :data:`TRAPS`).
    """
    magnitude, expression = split(text)
    return magnitude, _unit(expression, text.strip())


def split(text: str) -> tuple[float, str]:
    """Quantity text as its number and its unit expression (the checks of :func:`read` that
    need no unit registry)."""
    text = text.strip()
    if len(text) > MAX_QUANTITY_CHARS:
        raise QuantityError(f"{shown(text)} is longer than {MAX_QUANTITY_CHARS} characters; write {ACCEPTED_FORM}")
    if _NONFINITE.match(text):
        raise QuantityError(f"expected a finite number, got {shown(text)}")
    if "," in text:
        raise _malformed(text, "commas are not read (write the decimal point as '.' and no thousands separator)")
    if _DIGIT_GROUPS.match(text):
        raise _malformed(text, "digit groups are not read (write '1500', not '1 500' or '1_500')")
    if _EXPONENT_ON_NUMBER.match(text):
        raise _malformed(text, "powers of numbers are not read (write '1e10', not '10^10')")
    m = _SPLIT.match(text)
    if not m:
        raise _malformed(text, "it does not start with a number")
    magnitude = float(m["num"])
    if m["den"] is not None:
        if m["unit"]:
            raise _malformed(text, "a fraction such as '1/500' is read only without a unit")
        denominator = float(m["den"])
        if denominator == 0:
            raise QuantityError(f"{shown(text)}: division by zero")
        magnitude /= denominator
    if not math.isfinite(magnitude):
        raise QuantityError(f"expected a finite number, got {shown(text)}")
    return magnitude, m["unit"]


def si_value(text: str, si_unit: str, what: str, example: str, given: object) -> float:
    """Quantity text read (:func:`read`) and converted to ``si_unit`` (:func:`to_si`), with
    the same messages; a unit expression read before (:class:`Remembered`) needs no pint."""
    magnitude, expression = split(text)
    key = _key("si", expression, si_unit)
    factor = REMEMBERED.get(key)
    if factor is None:
        unit = _unit(expression, text.strip())
        si = to_si(magnitude, unit, si_unit, what, example, given)
        target = registry().parse_units(si_unit) if si_unit else registry().dimensionless
        if _is_multiplicative(unit) and _is_multiplicative(target):
            _learned(key, float(registry().Quantity(1.0, unit).to(target).magnitude), magnitude, si)
        return si
    si = magnitude * factor
    if not math.isfinite(si):
        raise QuantityError(f"expected a finite value, got {_describe(given)}")
    return si


def _unit(expression: str, text: str) -> pint.Unit:
    import pint

    ureg = registry()
    if not expression:
        return ureg.dimensionless
    if _KNM.search(expression):
        raise QuantityError(f"{shown(text)}: write 'kN*m' (or 'kN m') for kilonewton-metres; 'kNm' is not kN·m")
    if not _UNIT_NAME.match(expression) and not expression.startswith("("):
        raise _malformed(text, "only one number is read, followed by a unit")
    rest = _UNIT_POWER.sub(" ", _UNIT_NAME.sub(" ", expression))
    if any(c.isdigit() for c in rest):
        raise _malformed(text, "only one number is read, followed by a unit")
    if not _UNIT_OPERATORS.match(rest):
        bad = next(c for c in rest if not _UNIT_OPERATORS.match(c))
        raise _malformed(
            text, f"{bad!r} is not read in a unit (join units with '*' or a space, divide with '/', powers with '^')"
        )
    _check_powers(expression, text)
    for name in _UNIT_NAME.findall(expression):
        message = trap(name)
        if message:
            raise QuantityError(f"{shown(text)}: {message}")
    try:
        return ureg.parse_units(expression)
    except pint.errors.UndefinedUnitError as exc:
        names = exc.args[0] if exc.args else ""
        name = names if isinstance(names, str) else ", ".join(names)
        raise QuantityError(f"{shown(text)}: unknown unit {shown(name)}{_unknown_hint(name)}") from None
    except Exception:  # noqa: BLE001 - pint's unit parser raises assorted errors on malformed text
        raise _malformed(text, f"{shown(expression)} is not a unit expression") from None


def _check_powers(expression: str, text: str) -> None:
    """Refuse a power of a power (``kg**9**9``) and powers beyond ±MAX_UNIT_POWER."""
    if _POWER_OF_POWER.search(expression):
        raise _malformed(text, "a power of a power is not read in a unit (write one power, such as 'm^4')")
    for written, superscript in _POWER_VALUE.findall(expression):
        power = float(written or superscript.translate(_FROM_SUPERSCRIPTS))
        if abs(power) > MAX_UNIT_POWER:
            raise _malformed(text, f"powers of units beyond {MAX_UNIT_POWER} are not read")


_FROM_SUPERSCRIPTS = {ord(c): d for c, d in zip("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789", strict=True)}


@dataclass(frozen=True)
class Trap:
    """A unit pint knows but that an engineer probably does not mean: refused with a message.

    ``names`` are pint's canonical names (as ``parse_unit_name`` gives them); ``allowed`` are
    the explicit spellings that are accepted (the user said exactly which unit they mean);
    ``prefixed`` limits the trap to names written with an SI prefix.
    """

    names: frozenset[str]
    message: str
    allowed: frozenset[str] = frozenset()
    prefixed: bool = False


TRAPS: tuple[Trap, ...] = (
    Trap(
        frozenset({"ton"}),
        "'ton' is pint's US short ton (907.18 kg): write 't' or 'tonne' for the metric tonne "
        "(1000 kg), or 'short_ton' / 'long_ton' (1016.05 kg) if you mean those",
        frozenset({"short_ton", "short_tons"}),
    ),
    Trap(
        frozenset({"force_ton"}),
        "'ton_force' is the US short ton-force (8.896 kN): write 'tf' for the tonne-force "
        "(9.807 kN), 'kN', or 'short_ton_force' / 'long_ton_force' if you mean those",
        frozenset({"short_ton_force"}),
    ),
    Trap(
        frozenset({"hundredweight"}),
        "'cwt' is pint's US hundredweight (45.36 kg; the UK hundredweight is 50.80 kg): write "
        "'short_hundredweight' or 'long_hundredweight', or give the mass in kg",
        frozenset({"short_hundredweight", "short_hundredweights"}),
    ),
    Trap(
        frozenset({"mil"}),
        "'mil' is read by pint as a milliradian (elsewhere it is a thousandth of an inch): "
        "write 'mm', or 'thou' for 0.001 in",
    ),
    Trap(
        frozenset({"mile_per_hour"}),
        "a prefix on 'mph' multiplies miles per hour ('kmph' is 1000 mph): write 'km/h' or 'kph'",
        prefixed=True,
    ),
    Trap(
        frozenset({"metric_ton"}),
        "a prefixed tonne such as 'Mt' (megatonne, 10⁹ kg) is not a structural mass: write 't' for the tonne",
        frozenset({"kilotonne", "kilotonnes"}),
        prefixed=True,
    ),
)


def trap(name: str) -> str | None:
    """The message refusing unit name ``name``, if it is one of :data:`TRAPS`."""
    try:
        candidates = registry().parse_unit_name(name)
    except Exception:  # noqa: BLE001 - an unknown name is reported by the unit parser
        return None
    if not candidates:
        return None
    prefix, canonical, _ = candidates[0]
    for t in TRAPS:
        if canonical in t.names and name not in t.allowed and (bool(prefix) or not t.prefixed):
            return t.message
    return None


_COMMON_UNITS = (
    "kg", "t", "lb", "N", "kN", "MN", "kip", "lbf", "kgf", "tf", "m", "mm", "cm", "km", "ft", "in",
    "s", "ms", "min", "h", "km/h", "mph", "kph", "Pa", "kPa", "MPa", "GPa", "psi", "ksi", "g0", "year",
)  # fmt: skip
_UNKNOWN_HINTS = {"kmh": "km/h", "kmhr": "km/h", "tonf": "tf", "tonnef": "tf", "lbm": "lb", "sec": "s"}


def _known(name: str) -> bool:
    try:
        registry().parse_units(name)
    except Exception:  # noqa: BLE001
        return False
    return True


def _unknown_hint(name: str) -> str:
    if name in _UNKNOWN_HINTS:
        return f" (did you mean '{_UNKNOWN_HINTS[name]}'?)"
    if re.fullmatch(r"[^\W\d]+\d", name) and trap(name[:-1]) is None and _known(name[:-1]):
        return f" (write powers with '^', for example '{name[:-1]}^{name[-1]}')"
    folded = [u for u in _COMMON_UNITS if u.casefold() == name.casefold()]
    close = folded or difflib.get_close_matches(name, _COMMON_UNITS, n=1, cutoff=0.75)
    return f" (did you mean '{close[0]}'?)" if close else ""


# --- checking the dimension -------------------------------------------------------------


def _describe(value: object) -> str:
    return shown(value)


def parse(value: object, kind: str) -> float:
    """Parse a YAML value as a quantity of ``kind`` and return it in SI units.

    Dimensional kinds need a unit ("10 kg"); a bare number is accepted only for the
    dimensionless kind "ratio" (which also takes "0.5 %" or "1/500"). NaN, infinity and
    non-zero values outside MIN_MAGNITUDE..MAX_MAGNITUDE (in SI) are rejected. Raises
    :class:`QuantityError` with a message naming what was expected.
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
        if not math.isfinite(si):
            raise QuantityError(f"expected a finite {spec.name}, got {_describe(value)}")
    else:
        si = si_value(value, spec.si, f"{article} {spec.name}", f"'{spec.example}'", value)
    check_range(si, spec.si, value)
    return si


def unit_factor(value: object, kind: str) -> float:
    """The SI value of one unit written alone ("cm/s^2", "g0") for quantities of ``kind``.

    For the unit of a column of numbers (a record file's values): the text is a unit
    expression without a number, of the kind's dimension. Raises :class:`QuantityError`.
    """
    spec = KINDS[kind]
    article = "an" if spec.name[0] in "aeiou" else "a"
    unit_example = spec.example.split(" ", 1)[-1]
    if not isinstance(value, str) or not value.strip():
        raise QuantityError(f"expected {article} {spec.name} unit such as '{unit_example}', got {_describe(value)}")
    text = value.strip()
    if _STARTS_WITH_DIGIT.match(text):
        raise QuantityError(f"expected a unit alone, such as '{unit_example}', got {_describe(value)}")
    try:
        return si_value(f"1 {text}", spec.si, f"{article} {spec.name} unit", f"'{unit_example}'", value)
    except QuantityError as exc:  # the messages quote the text read: say it as written
        raise QuantityError(str(exc).replace(shown(f"1 {text}"), shown(text))) from None


_STARTS_WITH_DIGIT = re.compile(r"^[-+.\d]")


def check_range(si: float, si_unit: str, given: object) -> None:
    """Refuse a value outside the range the tool computes with (see MAX_MAGNITUDE)."""
    if si != 0 and not MIN_MAGNITUDE <= abs(si) <= MAX_MAGNITUDE:
        unit = f" {si_unit}" if si_unit else ""
        raise QuantityError(
            f"{_describe(given)} is outside the range this tool computes with: non-zero values "
            f"from {MIN_MAGNITUDE:g} to {MAX_MAGNITUDE:g}{unit} (in SI units)"
        )


_RATIO_UNITS = ("dimensionless", "percent", "permille", "ppm")


def to_si(magnitude: float, unit: pint.Unit, si_unit: str, what: str, example: str, given: object) -> float:
    """``magnitude`` in ``unit`` converted to ``si_unit``, after checking the dimension.

    ``what`` names the expected kind in messages ("a force"), ``example`` shows one ("'2.5 kN'").
    A dimensionless target takes a bare number or %, ‰, ppm (not angles such as 'rad').
    """
    ureg = registry()
    target = ureg.parse_units(si_unit) if si_unit else ureg.dimensionless
    if target.dimensionless:
        if not unit.dimensionless or not any(unit == ureg.Unit(u) for u in _RATIO_UNITS):
            raise QuantityError(
                f"expected {what}: a dimensionless number (plain, or with '%'), "
                f"got {_describe(given)}{_dimension_in(unit)}"
            )
    elif unit.dimensionless:
        raise QuantityError(f"expected {what} with a unit, such as {example}; got {_describe(given)}")
    elif unit.dimensionality != target.dimensionality:
        raise QuantityError(
            f"expected {what} such as {example}, got {_describe(given)}{_dimension_in(unit)}"
            f"{_dimension_hint(unit, target, given)}"
        )
    si = float(ureg.Quantity(magnitude, unit).to(target).magnitude)
    if not math.isfinite(si):
        raise QuantityError(f"expected a finite value, got {_describe(given)}")
    return si


def _dimension_in(unit: pint.Unit) -> str:
    return f" (a {dimension_name(unit)})" if not unit.dimensionless else ""


def _dimension_hint(unit: pint.Unit, target: pint.Unit, given: object) -> str:
    """A hint for the likely slips behind a wrong dimension (grams for g, lb for lbf, ...)."""
    got, want = dimension_name(unit), dimension_name(target)
    names = set(_UNIT_NAME.findall(str(given))) if isinstance(given, str) else set()
    if want == "acceleration" and got == "mass" and "g" in names:
        return "; 'g' is grams: write standard gravity as 'g0' (for example '0.3 g0')"
    if want == "acceleration" and "gal" in names:
        return "; 'gal' is the gallon: the galileo (1 cm/s²) is 'Gal'"
    if want == "acceleration" and "G" in names:
        return "; 'G' is the gauss: write standard gravity as 'g0'"
    if want == "force" and got == "mass":
        return "; give a force (kN), or the weight of a mass as 'kgf', 'tf' or 'lbf' ('lb' is pound-mass)"
    if want == "force" and "kn" in names:
        return "; 'kn' is the knot: the kilonewton is 'kN'"
    if want == "mass" and got == "force":
        return "; give a mass ('t', 'kg', 'lb'), not a weight"
    if want == "mass" and "T" in names:
        return "; 'T' is the tesla: the tonne is 't'"
    if want == "time" and got == "frequency":
        return "; give the period T = 1/f (for example '0.5 s' for 2 Hz)"
    return ""


_DIMENSION_NAMES = {
    "kg": "mass",
    "m": "length",
    "s": "time",
    "m/s": "velocity",
    "m/s^2": "acceleration",
    "N": "force",
    "N/m": "stiffness (force per length)",
    "Pa": "pressure",
    "J": "energy or moment",
    "kg/m^3": "density",
    "kg/m": "mass per length",
    "m^2": "area",
    "m^3": "volume",
    "m^4": "second moment of area",
    "Hz": "frequency",
    "K": "temperature",
    "N*s/m": "damping coefficient (force per velocity)",
    "T": "magnetic flux density",
}  # a representative unit of each dimension → its name in messages


@lru_cache(maxsize=1)
def _dimension_names() -> dict[object, str]:
    ureg = registry()
    return {ureg.parse_units(u).dimensionality: name for u, name in _DIMENSION_NAMES.items()}


def dimension_name(unit: pint.Unit) -> str:
    """A dimension in words for messages ("force", "velocity"), or pint's notation."""
    if unit.dimensionless:
        return "dimensionless number"
    return _dimension_names().get(unit.dimensionality, str(unit.dimensionality))


def dimension_name_of(unit: str) -> str:
    """:func:`dimension_name` of a unit written as text (remembered, :class:`Remembered`)."""
    key = _key("dim", unit)
    name = REMEMBERED.get(key)
    if name is None:
        name = dimension_name(registry().parse_units(unit))
        REMEMBERED.put(key, name)
    return name


def convert(value: float, from_unit: str, to_unit: str) -> float:
    """Convert a float between two pint unit strings (identity when they are equal)."""
    if from_unit == to_unit:
        return value
    key = _key("cv", from_unit, to_unit)
    factor = REMEMBERED.get(key)
    if factor is not None and type(value) in (float, int):
        return float(value * factor)
    ureg = registry()
    converted = float(ureg.Quantity(value, from_unit).to(to_unit).magnitude)
    if type(value) is float and factor is None and _is_multiplicative(from_unit) and _is_multiplicative(to_unit):
        _learned(key, float(ureg.Quantity(1.0, from_unit).to(to_unit).magnitude), value, converted)
    return converted


def tolerance(text: str, written: str) -> tuple[float, tuple[str, float] | None]:
    """A tolerance's text read (:func:`read`, with its messages) for a value written in the
    unit expression ``written`` (read already): its number, and ("rel", the fraction) for a
    percentage, ("abs", the tolerance in ``written``), or None for a unit of another dimension."""
    tol, expression = split(text)
    key = _key("tol", expression, written)
    known = REMEMBERED.get(key)
    if known == "rel":
        return tol, ("rel", tol / 100.0)
    if known is not None:
        return tol, ("abs", tol * known)
    tol, tol_unit = read(text)
    ureg = registry()
    value_unit = _unit(written, written)
    if tol_unit == ureg.percent:
        REMEMBERED.put(key, "rel")
        return tol, ("rel", tol / 100.0)
    other = tol_unit.dimensionality != value_unit.dimensionality
    if other or (value_unit.dimensionless and not tol_unit.dimensionless):
        return tol, None
    absolute = float(ureg.Quantity(tol, tol_unit).to(value_unit).magnitude)
    if _is_multiplicative(tol_unit) and _is_multiplicative(value_unit):
        _learned(key, float(ureg.Quantity(1.0, tol_unit).to(value_unit).magnitude), tol, absolute)
    return tol, ("abs", absolute)


def display_unit(si_unit: str) -> str:
    """The unit a sheet shows an SI quantity in (by kind: docs/architecture.md, "Units")."""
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
