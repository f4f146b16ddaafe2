"""Validated case models: quantity field types, the case-file model, and error messages.

A case file is read by :mod:`actions_cli.yamlio` (safe loader, line of every key) and
validated here by pydantic models whose quantity fields parse text such as "10 kg" to SI
floats after checking the dimension and range. Every problem in a file is reported
together as ``FILE:LINE: key.path: message``.
"""

from __future__ import annotations

import datetime as _dt
import difflib
from typing import Annotated, Any, Generic, Literal, TypeVar, get_args

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError
from pydantic_core import PydanticCustomError

from actions_cli import units, yamlio
from actions_cli.errors import InputError, Problem, ProvisionLookupError

COMMANDS = ("impact", "seismic", "pier-collision")


class Strict(BaseModel):
    """Base of every case model: unknown keys are errors, values are not coerced silently."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    def given(self, name: str) -> bool:
        """Whether the user wrote this field (as opposed to its default)."""
        return name in self.model_fields_set


def _bounds_message(kind: str, value: float, given: Any, gt, ge, lt, le) -> str | None:
    spec = units.KINDS[kind]

    def lim(x: float) -> str:
        shown = f"{units.convert(x, spec.si, spec.display):g}"
        return f"{shown} {units.pretty_unit(spec.display)}" if spec.display else shown

    got = f"got {given!r}" if isinstance(given, str) else f"got {given}"
    if gt is not None and not value > gt:
        return f"must be greater than {lim(gt)}, {got}"
    if ge is not None and not value >= ge:
        return f"must be at least {lim(ge)}, {got}"
    if lt is not None and not value < lt:
        return f"must be less than {lim(lt)}, {got}"
    if le is not None and not value <= le:
        return f"must be at most {lim(le)}, {got}"
    return None


def quantity(
    kind: str,
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    optional: bool = False,
):
    """An annotated float field holding a quantity of ``kind`` in SI, with range checks."""

    def parse(value: Any) -> float | None:
        if value is None and optional:
            return None
        try:
            si = units.parse(value, kind)
        except units.QuantityError as exc:
            raise PydanticCustomError("quantity", str(exc)) from None
        message = _bounds_message(kind, si, value, gt, ge, lt, le)
        if message:
            raise PydanticCustomError("quantity_range", message)
        return si

    base = float | None if optional else float
    return Annotated[base, BeforeValidator(parse)]


def lookup(call, *args):
    """Call a provisions look-up; its ProvisionLookupError becomes a ValueError, which the
    validation reports with the file, line and key path."""
    try:
        return call(*args)
    except ProvisionLookupError as exc:
        raise ValueError(str(exc)) from None


def _text(value: Any) -> str:
    if isinstance(value, bool) or value is None or isinstance(value, (list, dict)):
        raise PydanticCustomError("text", f"expected text, got {value!r}")
    return str(value)


Text = Annotated[str, BeforeValidator(_text)]


class Project(Strict):
    """Title block of the calculation sheet (all optional)."""

    title: Text | None = None
    job: Text | None = None
    client: Text | None = None
    engineer: Text | None = None
    checker: Text | None = None
    date: _dt.date | Text | None = None
    revision: Text | None = None


ExpectValue = str | float | int | list[str | float | int]


class CaseBase(Strict):
    """Fields every case has: a name and optional expected results for `actions check`."""

    name: Text
    expect: dict[str, ExpectValue] | None = None


CaseT = TypeVar("CaseT", bound=CaseBase)


class CaseFile(Strict, Generic[CaseT]):
    """A whole case file: the command, the title block and one or more cases."""

    command: Literal["impact", "seismic", "pier-collision"] | None = None
    project: Project = Field(default_factory=Project)
    cases: list[CaseT] = Field(min_length=1)


# --- error messages -------------------------------------------------------------------

_SIMPLE = {
    "missing": "required key is missing",
    "dict_type": "expected a mapping of keys",
    "model_type": "expected a mapping of keys",
    "model_attributes_type": "expected a mapping of keys",
    "list_type": "expected a list",
    "too_short": "expected at least one entry",
    "tuple_type": "expected a list of two values",
}
_TYPED = {
    "float_type": "a number",
    "float_parsing": "a number",
    "int_type": "a whole number",
    "int_parsing": "a whole number",
    "string_type": "text",
    "bool_type": "true or false",
}


def _annotation_model(annotation: Any) -> Any:
    """The BaseModel class inside an annotation (through Optional, list, Annotated)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in get_args(annotation):
        found = _annotation_model(arg)
        if found is not None:
            return found
    return None


def _model_at(model: type[BaseModel], loc: tuple) -> type[BaseModel] | None:
    """The model class that validates the mapping at ``loc`` (for key suggestions)."""
    current: Any = model
    for part in loc:
        if isinstance(part, int):
            continue
        if not (isinstance(current, type) and issubclass(current, BaseModel)):
            return None
        field = current.model_fields.get(part)
        if field is None:
            return None
        current = _annotation_model(field.annotation)
    return current if isinstance(current, type) and issubclass(current, BaseModel) else None


def _clean_loc(loc: tuple) -> tuple:
    """Drop pydantic's internal union/validator labels from an error location."""
    out = []
    for part in loc:
        if isinstance(part, str) and ("[" in part or part in {"str", "float", "int", "list", "date"}):
            continue
        out.append(part)
    return tuple(out)


def _message(model: type[BaseModel], err: dict, loc: tuple) -> tuple[tuple, str]:
    kind = err["type"]
    if kind == "extra_forbidden":
        key = loc[-1]
        parent = _model_at(model, loc[:-1])
        allowed = sorted(parent.model_fields) if parent else []
        close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.6)
        hint = f" (did you mean '{close[0]}'?)" if close else (f" (allowed: {', '.join(allowed)})" if allowed else "")
        return loc, f"unknown key '{key}'{hint}"
    if kind == "missing":
        return loc, "required key is missing"
    if kind == "literal_error":
        expected = err.get("ctx", {}).get("expected", "")
        return loc, f"expected one of {expected}, got {err.get('input')!r}"
    if kind in _SIMPLE:
        return loc, _SIMPLE[kind]
    if kind in _TYPED:
        return loc, f"expected {_TYPED[kind]}, got {err.get('input')!r}"
    msg = err["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        msg = msg.removeprefix(prefix)
    return loc, msg


def problems_from(error: ValidationError, model: type[BaseModel], file: str, lines: dict[tuple, int]) -> list[Problem]:
    """Turn a pydantic ValidationError into located, deduplicated problems."""
    seen: set[tuple[tuple, str]] = set()
    out: list[Problem] = []
    for err in error.errors():
        loc, message = _message(model, err, _clean_loc(tuple(err["loc"])))
        if (loc, message) in seen:
            continue
        seen.add((loc, message))
        line = None
        for depth in range(len(loc), -1, -1):
            line = lines.get(loc[:depth])
            if line is not None:
                break
        out.append(Problem(file, line, yamlio.format_path(loc), message))
    return out


def validate_file(
    data: dict, lines: dict[tuple, int], file: str, case_model: type[CaseT], command: str | None
) -> CaseFile[CaseT]:
    """Validate loaded YAML as a case file of ``case_model`` (raises InputError)."""
    given = data.get("command")
    if command is not None and given is not None and given != command:
        raise InputError(
            [
                Problem(
                    file,
                    lines.get(("command",)),
                    "command",
                    f"this file is for 'actions {given}', not 'actions {command}'",
                )
            ]
        )
    model = CaseFile[case_model]  # type: ignore[valid-type]
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise InputError(problems_from(exc, model, file, lines)) from None
