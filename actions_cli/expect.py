"""`expect:` blocks: read expected results with tolerances, and compare them with a sheet.

Forms (README, "Case files"): ``"4.08 kN ± 1%"`` (relative), ``"1.818 m/s ± 0.01 m/s"`` (absolute),
``"4.08 kN"`` (default tolerance 0.1 %), a bare number for a dimensionless result, text for
a text result (``II``), and a list of these for list results (``level_forces``). ``+/-``
may be written for ``±``.

Each value is read when the file is loaded, with the same quantity reader as the case
fields (:func:`actions_cli.units.read`), and checked against the unit its result is
declared in (:class:`ResultUnits`, from the command's ``RESULT_KEYS``): a value of the
wrong dimension, an unknown key, a non-finite or unreadable tolerance is bad input (exit 2,
with its line), never a FAIL row at check time.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Union

from actions_cli import units, yamlio
from actions_cli.errors import Problem, shown

DEFAULT_RELATIVE = 1e-3
MAX_RELATIVE = 1.0  # a tolerance above 100 % accepts any value of either sign: it checks nothing
_PM = re.compile(r"\s*(?:±|\+/-|\+-)\s*")
_STARTS_WITH_NUMBER = re.compile(r"^[-+]?(?:\d|\.\d)")

ResultUnit = Union[str, None, tuple[str]]  # noqa: UP007 - a type alias evaluated at runtime
"""How a result is declared: the unit it is reported in (``"kN"``; ``""`` if dimensionless),
``None`` for a text result, or a one-element tuple ``("kN",)`` for a list of quantities."""


class ExpectError(ValueError):
    """An expectation that cannot be read (user-facing message)."""


@dataclass(frozen=True)
class ResultUnits:
    """The results of one command: key → unit, and key prefixes → unit.

    A prefix of identifier characters (``code_load``) names the keys ``code_load:<id>``; a
    prefix that ends in another character is written with its separator and names every key
    that continues it (``spectral_acceleration@`` names ``spectral_acceleration@0.2s``).
    """

    keys: Mapping[str, ResultUnit]
    prefixes: Mapping[str, ResultUnit] = field(default_factory=dict)

    def unit(self, key: str) -> ResultUnit:
        """The declared unit of result ``key`` (KeyError if the command has no such result)."""
        if key in self.keys:
            return self.keys[key]
        prefix, _, rest = key.partition(":")
        if rest and prefix in self.prefixes:
            return self.prefixes[prefix]
        for declared, unit in self.prefixes.items():
            if _has_separator(declared) and key.startswith(declared) and len(key) > len(declared):
                return unit
        raise KeyError(key)

    def suggestion(self, key: str) -> str:
        close = difflib.get_close_matches(key, list(self.keys), n=1, cutoff=0.6)
        return f" (did you mean '{close[0]}'?)" if close else ""


def _has_separator(prefix: str) -> bool:
    """Whether a declared prefix ends in its own separator (``name@``), not in a name character."""
    return bool(prefix) and not (prefix[-1].isalnum() or prefix[-1] == "_")


@dataclass(frozen=True)
class Expected:
    """One expected value: a number in a unit with a tolerance, or an exact text."""

    text: str
    value: float | None = None
    unit: str = ""
    rel: float | None = None
    abs_tol: float | None = None  # in ``unit``
    exact: str | None = None

    def compare(self, got: Any) -> tuple[bool, str]:
        """Whether ``got`` satisfies this expectation, and what was got (as text)."""
        if got is None:
            return False, "not computed for this case"
        if self.exact is not None:
            shown_got = got if isinstance(got, str) else str(got)
            return shown_got.strip().lower() == self.exact.strip().lower(), shown_got
        if isinstance(got, (str, list)):  # a sheet's value (actions_cli.sheet.Value) that is not a Quantity
            return False, f"{got} (not a quantity)"
        try:
            value = units.convert(got.value, got.unit, self.unit) if self.unit != got.unit else got.value
        except Exception as exc:
            import pint  # imported already: the conversion failed in it

            if not isinstance(exc, pint.errors.PintError):
                raise
            return False, f"{got.text()} (not comparable with {self.unit})"
        tol = (
            self.abs_tol
            if self.abs_tol is not None
            else abs(self.value) * (self.rel if self.rel is not None else DEFAULT_RELATIVE)
        )
        ok = math.isfinite(value) and abs(value - self.value) <= tol * (1 + 1e-12)
        return ok, f"{units.format_number(value, 6)} {units.pretty_unit(self.unit)}".strip()


Expectation = Expected | list[Expected]


def _kind(unit: str) -> tuple[str, str]:
    """(what, example) naming a result unit in messages: ("a force", "'4.08 kN ± 1%'")."""
    name = units.dimension_name_of(unit) if unit else "dimensionless number"
    article = "an" if name[0] in "aeiou" else "a"
    return f"{article} {name}", f"'4.08 {unit} ± 1%'" if unit else "'0.25 ± 1%'"


def _number(text: str, unit: str, whole: str) -> tuple[float, str]:
    """Read ``text`` as one number and unit and check it against the result's ``unit``: the
    number and its unit expression."""
    what, example = _kind(unit)
    if not _STARTS_WITH_NUMBER.match(text) and not text.lower().lstrip("+-").startswith(("inf", "nan")):
        raise ExpectError(f"expected {what} such as {example}, got {shown(whole)}")
    try:
        units.si_value(text, unit, what, example, whole)
        return units.split(text)
    except units.QuantityError as exc:
        raise ExpectError(str(exc)) from None


def parse_one(raw: Any, unit: str) -> Expected:
    """Read one expected value of a quantity result reported in ``unit`` ("" dimensionless)."""
    what, example = _kind(unit)
    if isinstance(raw, bool) or raw is None or isinstance(raw, (dict, list)):
        raise ExpectError(f"expected {what} such as {example}, got {shown(raw)}")
    if isinstance(raw, (int, float)):
        if unit:
            raise ExpectError(f"expected {what} with a unit, such as {example}; got the bare number {raw}")
        if not math.isfinite(raw):
            raise ExpectError(f"expected a finite value, got {raw}")
        return Expected(str(raw), float(raw), "", DEFAULT_RELATIVE)
    text = str(raw).strip()
    parts = _PM.split(text)
    if len(parts) > 2:
        raise ExpectError(f"{shown(text)}: give one tolerance after '±'")
    value, written = _number(parts[0], unit, text)
    unit_text = _unit_text(parts[0])
    if len(parts) == 1:
        return Expected(text, value, unit_text, DEFAULT_RELATIVE)
    return _with_tolerance(text, value, written, unit_text, parts[1])


def _unit_text(head: str) -> str:
    """The unit expression as written after the number ("4.08 kN" → "kN")."""
    m = re.match(rf"^\s*{units.NUMBER}\s*", head)
    return head[m.end() :].strip() if m else ""


def _with_tolerance(text: str, value: float, written: str, unit_text: str, tol_text: str) -> Expected:
    try:
        tol, reading = units.tolerance(tol_text, written)
    except units.QuantityError as exc:
        raise ExpectError(f"{shown(text)}: cannot read the tolerance: {exc}") from None
    if not tol >= 0:
        raise ExpectError(f"{shown(text)}: a tolerance cannot be negative")
    if reading is None:
        example = f"'± 0.01 {unit_text}'" if unit_text else "'± 0.01'"
        raise ExpectError(
            f"{shown(text)}: the tolerance must be a percentage or in a unit of the value (such as '± 1%' or {example})"
        )
    how, amount = reading
    if how == "rel":
        if amount > MAX_RELATIVE:
            raise ExpectError(f"{shown(text)}: a tolerance above {MAX_RELATIVE:.0%} checks nothing")
        return Expected(text, value, unit_text, rel=amount)
    return Expected(text, value, unit_text, abs_tol=amount)


def parse(raw: Any, unit: ResultUnit) -> Expectation:
    """Read an expected value for a result declared with ``unit`` (see :data:`ResultUnit`)."""
    if unit is None:
        if not isinstance(raw, str) or not raw.strip():
            raise ExpectError(f"this result is text: expected its text (such as 'II'), got {shown(raw)}")
        return Expected(raw.strip(), exact=raw.strip())
    if isinstance(unit, tuple):
        if not isinstance(raw, list):
            raise ExpectError(f"this result is a list: give a list of expected values, got {shown(raw)}")
        if not raw:
            raise ExpectError("an expected list needs at least one value")
        return [parse_one(item, unit[0]) for item in raw]
    if isinstance(raw, list):
        raise ExpectError("this result is one value, not a list")
    return parse_one(raw, unit)


def read_blocks(
    data: Any, results: ResultUnits, file: str, lines: dict[tuple, int]
) -> tuple[dict[int, dict[str, Expectation]], list[Problem]]:
    """Every case's ``expect:`` block of raw case-file data: parsed values and problems."""
    out: dict[int, dict[str, Expectation]] = {}
    problems: list[Problem] = []
    cases = data.get("cases") if isinstance(data, dict) else None
    for i, case in enumerate(cases if isinstance(cases, list) else []):
        block = case.get("expect") if isinstance(case, dict) else None
        parsed: dict[str, Expectation] = {}
        for key, raw in (block if isinstance(block, dict) else {}).items():
            path = ("cases", i, "expect", key)
            where = (file, lines.get(path) or lines.get(path[:-1]), yamlio.format_path(path))
            try:
                unit = results.unit(key)
            except KeyError:
                problems.append(Problem(*where, f"unknown result key {shown(key)}{results.suggestion(key)}"))
                continue
            try:
                parsed[key] = parse(raw, unit)
            except ExpectError as exc:
                problems.append(Problem(*where, str(exc)))
        out[i] = parsed
    return out, problems


def compare(expected: Expectation, got: Any) -> tuple[bool, str]:
    """Compare an expectation (or a list of them) with a result value."""
    if isinstance(expected, list):
        if not isinstance(got, list):
            return False, "not a list result" if got is not None else "not computed for this case"
        if len(got) != len(expected):
            return False, f"{len(got)} values, expected {len(expected)}"
        outcomes = [e.compare(g) for e, g in zip(expected, got, strict=True)]
        return all(ok for ok, _ in outcomes), "; ".join(text for _, text in outcomes)
    if isinstance(got, list):
        return False, "a list result: give a list of expected values"
    return expected.compare(got)
