"""Validated case models: quantity field types, the case-file model, and error messages.

A case file is read by :mod:`actions_cli.yamlio` (safe loader, line of every key) and
validated here by pydantic models whose quantity fields parse text such as "10 kg" to SI
floats after checking the dimension and range. Every problem in a file is reported
together as ``FILE:LINE: key.path: message``.
"""

from __future__ import annotations

import difflib
import itertools
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Annotated, Any, ClassVar, Generic, Literal, TypeVar, get_args, get_origin

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, PrivateAttr, ValidationError, model_validator
from pydantic_core import PydanticCustomError

from actions_cli import expect, registry, units, yamlio
from actions_cli.errors import MAX_ECHO, InputError, Problem, ProvisionLookupError, shown

COMMANDS = registry.NAMES
"""The commands a case file may name (``command:``), from :data:`actions_cli.registry.ENTRIES`."""

MAX_CASES = yamlio.MAX_CASES


@dataclass(frozen=True)
class OneOf:
    """An either/or rule between fields: at most one of ``names``; with ``required``, exactly
    one (unless a field of ``unless`` is given). ``hint`` is added to the message.

    Declared on a model as ``RULES``, checked on the validated model and, when other fields
    are invalid, on the raw mapping too, so that every problem of a case is reported at once.
    """

    names: tuple[str, ...]
    required: bool = False
    unless: str | tuple[str, ...] | None = None
    hint: str = ""

    def problem(self, given: Callable[[str], bool]) -> str | None:
        present = [n for n in self.names if given(n)]
        quoted = " or ".join(f"'{n}'" for n in self.names)
        if len(present) > 1:
            return f"give either {quoted}, not both{self.hint}"
        unless = (self.unless,) if isinstance(self.unless, str) else (self.unless or ())
        if not present and self.required and not any(given(u) for u in unless):
            return f"give {quoted}{self.hint}"
        return None


class Strict(BaseModel):
    """Base of every case model: unknown keys are errors, values are not coerced silently."""

    # the fields' docstrings are their descriptions: read on demand by describe() (schema, starter), not at start
    model_config = ConfigDict(extra="forbid", frozen=True)
    RULES: ClassVar[tuple[OneOf, ...]] = ()

    def given(self, name: str) -> bool:
        """Whether the user wrote this field (as opposed to its default)."""
        return name in self.model_fields_set

    @model_validator(mode="after")
    def _either_or(self):
        for rule in self.RULES:
            message = rule.problem(lambda n: getattr(self, n) is not None)
            if message:
                raise ValueError(message)
        return self


def _attribute_docstrings(cls: type) -> dict[str, str]:
    """The docstring under each annotated attribute of a class's source, as pydantic's
    ``use_attribute_docstrings`` reads them (cleaned by ``inspect.cleandoc``)."""
    import ast
    import inspect
    import textwrap

    try:
        source = textwrap.dedent(inspect.getsource(cls))
    except (OSError, TypeError):  # a class made at run time (a parametrised generic): its origin has the source
        return {}
    body = ast.parse(source).body[0].body  # type: ignore[attr-defined]
    docs = {}
    for node, after in itertools.pairwise(body):
        if (
            isinstance(node, ast.AnnAssign)
            and isinstance(node.target, ast.Name)
            and isinstance(after, ast.Expr)
            and isinstance(after.value, ast.Constant)
            and isinstance(after.value.value, str)
        ):
            docs[node.target.id] = inspect.cleandoc(after.value.value)
    return docs


def _models_in(annotation: Any) -> Iterator[type[BaseModel]]:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        yield annotation
    for arg in get_args(annotation):
        yield from _models_in(arg)


_DESCRIBED: set[type] = set()


def describe(model: type[BaseModel]) -> None:
    """Give the fields of ``model`` and of every model inside it their attribute docstrings as
    descriptions (for `actions schema` and `actions new`). Reading the sources costs time, so it
    is done on demand, not when the case models are imported."""
    if model in _DESCRIBED:
        return
    _DESCRIBED.add(model)
    for field in model.model_fields.values():
        for sub in _models_in(field.annotation):
            describe(sub)
    docs: dict[str, str] = {}
    for cls in reversed(model.__mro__):
        if isinstance(cls, type) and issubclass(cls, BaseModel) and cls is not BaseModel:
            docs.update(_attribute_docstrings(cls))
    for name, field in model.model_fields.items():
        if field.description is None and name in docs:
            field.description = docs[name]
    # always rebuilt, after the models inside it: a model whose own fields were described
    # before still holds the schemas its sub-models had when it was first built
    model.model_rebuild(force=True)


def _limit_text(kind: str, x: float) -> str:
    """A range limit of a quantity of ``kind`` (SI) in its display unit: "0 kg", "1"."""
    spec = units.KINDS[kind]
    text = f"{units.convert(x, spec.si, spec.display):g}"
    return f"{text} {units.pretty_unit(spec.display)}" if spec.display else text


def _bounds_message(kind: str, value: float, given: Any, gt, ge, lt, le) -> str | None:
    def lim(x: float) -> str:
        return _limit_text(kind, x)

    got = f"got {shown(given)}"
    if kind == "ratio" and (lt == 1 or le == 1) and 1 < value <= 100 and _bare(given):
        got += f" (for {value:g} per cent write '{value:g} %')"
    if gt is not None and not value > gt:
        return f"must be greater than {lim(gt)}, {got}"
    if ge is not None and not value >= ge:
        return f"must be at least {lim(ge)}, {got}"
    if lt is not None and not value < lt:
        return f"must be less than {lim(lt)}, {got}"
    if le is not None and not value <= le:
        return f"must be at most {lim(le)}, {got}"
    return None


def _bare(given: Any) -> bool:
    """Whether a ratio was written as a bare number (0.5, "0.5"), not with % or as a fraction."""
    if isinstance(given, bool):
        return False
    if isinstance(given, (int, float)):
        return True
    return isinstance(given, str) and given.strip().replace(".", "", 1).isdigit()


@dataclass(frozen=True)
class UsualAtMost:
    """Field metadata: a bare ratio above ``limit`` is probably a per-cent slip ("0.5" for 0.5 %).

    The case is computed as written, with a warning on its sheet naming the key.
    """

    limit: float
    what: str

    def warning(self, key: str, given: Any) -> str | None:
        if not _bare(given):
            return None
        value = float(given)
        if not self.limit < value < 1:
            return None
        percent, limit = f"{value * 100:g} %", f"{self.limit * 100:g} %"
        return (
            f"{key}: the bare number {value:g} is read as a {self.what} of {percent}, which is unusually "
            f"high (above {limit}): if you meant {value:g} %, write '{value:g} %'; write "
            f"'{percent}' to keep {percent} and silence this warning"
        )


DAMPING_USUAL = UsualAtMost(0.2, "damping ratio")
"""Damping ratios of structures are a few per cent: a bare 0.5 is probably a slip for "0.5 %"."""


QUANTITY_PATTERN = r"^\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*[^\s\d].*$"
"""What a quantity string looks like to an editor: a number, then a unit (the tool reads it)."""


@dataclass(frozen=True)
class QuantitySchema:
    """Field metadata: the JSON Schema of a quantity of ``kind`` (:mod:`actions_cli.schema`):
    a string with a unit (or a number, for a ratio), its unit and range in the description,
    and examples."""

    kind: str
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    optional: bool = False

    def range_text(self) -> str:
        """The allowed range in display units, such as "> 0 kg" or "≥ 0 and ≤ 1"."""
        bounds = (("> ", self.gt), ("≥ ", self.ge), ("< ", self.lt), ("≤ ", self.le))
        return " and ".join(f"{sign}{_limit_text(self.kind, v)}" for sign, v in bounds if v is not None)

    def json_schema(self) -> dict[str, Any]:
        spec = units.KINDS[self.kind]
        limits = self.range_text()
        if not spec.display:  # a ratio: a bare number, a fraction or a percentage
            number: dict[str, Any] = {"type": "number"}
            for key, value in (
                ("exclusiveMinimum", self.gt),
                ("minimum", self.ge),
                ("exclusiveMaximum", self.lt),
                ("maximum", self.le),
            ):
                if value is not None:
                    number[key] = value
            schema: dict[str, Any] = {
                "anyOf": [
                    number,
                    {"type": "string", "pattern": r"^\s*[-+]?[\d.]+([eE][-+]?\d+)?\s*(/\s*[\d.]+|%)?\s*$"},
                ],
                "description": "a dimensionless number: 0.05, a fraction such as '1/500' or a percentage such "
                "as '5 %'" + (f"; {limits}" if limits else ""),
                "examples": [0.05, "5 %"],
            }
        else:
            schema = {
                "type": "string",
                "pattern": QUANTITY_PATTERN,
                "description": f"a {spec.name} with its unit, such as '{spec.example}' (any {spec.name} unit; "
                f"reported in {units.pretty_unit(spec.display)})" + (f"; {limits}" if limits else ""),
                "examples": [spec.example],
            }
        if self.optional:
            return {
                "anyOf": [schema, {"type": "null"}],
                "description": schema["description"],
                "examples": schema["examples"],
            }
        return schema

    def __get_pydantic_json_schema__(self, core_schema, handler) -> dict[str, Any]:
        return self.json_schema()


def quantity(
    kind: str,
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    optional: bool = False,
    usual: UsualAtMost | None = None,
):
    """An annotated float field holding a quantity of ``kind`` in SI, with range checks.

    ``usual`` flags a bare ratio that is probably a per-cent slip (a warning, not an error).
    """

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
    schema = QuantitySchema(kind, gt, ge, lt, le, optional)
    if usual is not None:
        return Annotated[base, BeforeValidator(parse), schema, usual]
    return Annotated[base, BeforeValidator(parse), schema]


def _quantity_kind(annotation: Any) -> str | None:
    """The kind of the quantities an annotation holds (a quantity, or a list or pair of them), or None."""
    if get_origin(annotation) is Annotated:
        spec = next((m for m in annotation.__metadata__ if isinstance(m, QuantitySchema)), None)
        if spec is not None:
            return spec.kind
    for arg in get_args(annotation):
        kind = _quantity_kind(arg)
        if kind is not None:
            return kind
    return None


def _with_unit(value: Any, kind: str) -> Any:
    """A quantity value as a case file writes it: an SI number of a dimensional kind as text with
    its SI unit (the number's repr: exact), a pint Quantity as text in its unit; others as given."""
    spec = units.KINDS[kind]
    if isinstance(value, bool) or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        return f"{float(value)!r} {spec.si}" if spec.dimension else value
    if hasattr(value, "magnitude") and hasattr(value, "units"):  # a pint Quantity (of any registry)
        if value.dimensionless:
            return float(value.to("").magnitude)
        return f"{float(value.magnitude)!r} {value.units:~C}"
    if isinstance(value, (list, tuple)):
        return [_with_unit(v, kind) for v in value]
    return value


def with_units(model: type[BaseModel], data: Any) -> Any:
    """``data`` for ``model`` with its quantities as a case file writes them (see :func:`_with_unit`):
    SI floats and pint Quantities become text with a unit, so that they are validated, with the
    same messages, as a case file is. A model instance is kept as it is (already validated)."""
    if not isinstance(data, dict):
        return data
    out = dict(data)
    for name, field in model.model_fields.items():
        key = field.alias or name
        if key not in out or out[key] is None:
            continue
        value, sub = out[key], _annotation_model(field.annotation)
        if sub is not None:
            out[key] = [with_units(sub, v) for v in value] if isinstance(value, list) else with_units(sub, value)
            continue
        spec = next((m for m in field.metadata if isinstance(m, QuantitySchema)), None)
        kind = spec.kind if spec is not None else _quantity_kind(field.annotation)
        if kind is not None:
            out[key] = _with_unit(value, kind)
    return out


def validate_si(model: type[BaseModel], data: dict[str, Any]) -> Any:
    """A ``model`` validated from values in SI (or text, pint Quantities, validated models), as a
    command builds another command's case from its own solved values."""
    return model.model_validate(with_units(model, data))


def lookup(call, *args):
    """Call a provisions look-up; its ProvisionLookupError becomes a ValueError, which the
    validation reports with the file, line and key path."""
    try:
        return call(*args)
    except ProvisionLookupError as exc:
        message = str(exc)
        for arg in args:  # the tables quote the value asked for: show at most MAX_ECHO characters of it
            if isinstance(arg, str) and len(arg) > MAX_ECHO:
                message = message.replace(repr(arg), shown(arg)).replace(arg, shown(arg).strip("'"))
        raise ValueError(message) from None


MAX_TEXT = 200
"""Longest text field (a title, a name, a reference): what a line of the title block, the
running header on every page or a figure legend can lay out (a longer one makes every page's
header a page of its own)."""


def _text(value: Any) -> str:
    if isinstance(value, bool) or value is None or isinstance(value, (list, dict)):
        raise PydanticCustomError("text", f"expected text, got {shown(value)}")
    text = str(value)
    if len(text) > MAX_TEXT:
        raise PydanticCustomError(
            "text_length",
            f"{len(text)} characters: a text field holds at most {MAX_TEXT} (what a sheet's title block, "
            "running header and figure legends can lay out)",
        )
    problem = yamlio.text_problem(text)
    if problem:  # text from YAML was checked on reading; this keeps models built otherwise as safe
        raise PydanticCustomError("text", problem)
    return text


def _name(value: Any) -> str:
    text = _text(value)
    if not text.strip():
        raise PydanticCustomError("text", "a case name cannot be empty (it names the case's section and figures)")
    return text


def _filled(value: Any) -> str:
    text = _text(value)
    if not text.strip():
        raise PydanticCustomError("text", "cannot be empty")
    return text


Text = Annotated[str, BeforeValidator(_text)]
Name = Annotated[str, BeforeValidator(_name)]
Filled = Annotated[str, BeforeValidator(_filled)]


class Revision(Strict):
    """One row of the sheet's revision table (``project.revisions``)."""

    rev: Filled
    date: Text | None = None
    description: Filled
    by: Text | None = None


class Project(Strict):
    """Title block, sign-off and revision history of the calculation sheet (all optional).

    Sign-off: designed by ``engineer`` on ``date``, checked by ``checker`` on
    ``checked_date``, approved by ``approver`` on ``approved_date``. ``calc_number`` is the
    calculation number in the running header (default: the input file's name).
    """

    title: Text | None = None
    """Title of the calculation sheet."""
    job: Text | None = None
    """Job number."""
    calc_number: Text | None = None
    """Calculation number in the running header (default: the input file's name)."""
    client: Text | None = None
    """Client."""
    engineer: Text | None = None
    """Engineer who prepared the calculation."""
    checker: Text | None = None
    """Engineer who checked it."""
    approver: Text | None = None
    """Engineer who approved it."""
    date: Text | None = None  # a YAML date (2026-12-12) is kept as its ISO text
    """Date of the sheet, the designer's sign-off (a YAML date such as 2026-12-12 is kept as its ISO text)."""
    checked_date: Text | None = None
    """Date of the check."""
    approved_date: Text | None = None
    """Date of the approval."""
    revision: Text | None = None
    """Current revision of the sheet (in the header)."""
    revisions: list[Revision] = Field(default_factory=list, max_length=100)
    """Revision history: rev and description required, date and by optional."""


class PackageFile(Strict):
    """A ``package.yaml``: the cover of a bound calculation package (title block, sign-off,
    revisions), in the form of a case file's ``project:`` block."""

    project: Project = Field(default_factory=Project)


def validate_package(data: dict, lines: dict[tuple, int], file: str) -> Project:
    """The ``project:`` block of a package.yaml (raises InputError with every problem)."""
    try:
        return PackageFile.model_validate(data).project
    except ValidationError as exc:
        raise InputError(_in_order(problems_from(exc, PackageFile, file, lines))) from None


class CaseBase(Strict):
    """Fields every case has: a name and optional expected results for `actions check`.

    The ``expect:`` values are read by :mod:`actions_cli.expect` against the command's result
    units (see :func:`validate_file`). ``input_warnings`` are remarks on the inputs (a
    probable per-cent slip, say) that the runner puts on the case's sheet.
    """

    STARTER: ClassVar[dict[str, Any]] = {}
    """The fields of the case `actions new` writes (values as a user writes them): a case that
    runs as it is. Empty: the required fields are filled with examples."""

    name: Name
    """Name of the case: titles its section of the sheet and names its figures (unique in the file)."""
    expect: dict[str, Any] | None = None
    """Expected results, checked by `actions check`."""
    _input_warnings: tuple[str, ...] = PrivateAttr(default=())

    @property
    def input_warnings(self) -> tuple[str, ...]:
        return self._input_warnings


CaseT = TypeVar("CaseT", bound=CaseBase)


class CaseFile(Strict, Generic[CaseT]):
    """A whole case file: the command, the title block and one or more cases."""

    command: Literal[COMMANDS] | None = None  # type: ignore[valid-type]
    """The command the file is for (optional when given on the command line; required by `actions check`)."""
    project: Project = Field(default_factory=Project)
    """Title block of the calculation sheet (all optional)."""
    cases: list[CaseT] = Field(min_length=1, max_length=MAX_CASES)
    """One or more load cases."""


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


def _field_model(model: type[BaseModel], name: str, raw: Any) -> Any:
    """The model that validates field ``name`` of ``model``: the model's own choice from its raw
    mapping (``field_model(name, raw)``: a field whose model depends on another field, such as
    a seismic case's site on its code), else the one in the field's annotation."""
    chosen = getattr(model, "field_model", None)
    found = chosen(name, raw) if chosen is not None and isinstance(raw, dict) else None
    return found if found is not None else _annotation_model(model.model_fields[name].annotation)


def _model_at(model: type[BaseModel], loc: tuple, data: Any = None) -> type[BaseModel] | None:
    """The model class that validates the mapping at ``loc`` (for key suggestions)."""
    current: Any = model
    raw = data
    for part in loc:
        if isinstance(part, int):
            raw = raw[part] if isinstance(raw, list) and part < len(raw) else None
            continue
        if not (isinstance(current, type) and issubclass(current, BaseModel)):
            return None
        if current.model_fields.get(part) is None:
            return None
        current = _field_model(current, part, raw)
        raw = raw.get(part) if isinstance(raw, dict) else None
    return current if isinstance(current, type) and issubclass(current, BaseModel) else None


def _clean_loc(loc: tuple) -> tuple:
    """Drop pydantic's internal validator labels ("function-before[...]") from an error location."""
    return tuple(part for part in loc if not (isinstance(part, str) and "[" in part))


def _message(model: type[BaseModel], err: dict, loc: tuple, data: Any = None) -> tuple[tuple, str]:
    kind = err["type"]
    if kind == "extra_forbidden":
        key = loc[-1]
        parent = _model_at(model, loc[:-1], data)
        allowed = sorted(parent.model_fields) if parent else []
        close = difflib.get_close_matches(str(key), allowed, n=1, cutoff=0.6)
        hint = f" (did you mean '{close[0]}'?)" if close else (f" (allowed: {', '.join(allowed)})" if allowed else "")
        return loc, f"unknown key {shown(key)}{hint}"
    if kind == "missing":
        return loc, "required key is missing"
    if kind == "literal_error":
        expected = err.get("ctx", {}).get("expected", "")
        return loc, f"expected one of {expected}, got {shown(err.get('input'))}"
    if kind == "too_long":
        limit = err.get("ctx", {}).get("max_length")
        if loc == ("cases",):
            return (
                loc,
                f"{len(err.get('input') or ())} cases: a file holds at most {MAX_CASES} (split it into several files)",
            )
        return loc, f"expected at most {limit} entries"
    if kind in _SIMPLE:
        return loc, _SIMPLE[kind]
    if kind in _TYPED:
        return loc, f"expected {_TYPED[kind]}, got {shown(err.get('input'))}"
    msg = err["msg"]
    for prefix in ("Value error, ", "Assertion failed, "):
        msg = msg.removeprefix(prefix)
    return loc, msg


def _line(lines: dict[tuple, int], loc: tuple) -> int | None:
    """The line of ``loc``, or of its nearest parent that has one."""
    for depth in range(len(loc), -1, -1):
        line = lines.get(loc[:depth])
        if line is not None:
            return line
    return None


def problems_from(
    error: ValidationError, model: type[BaseModel], file: str, lines: dict[tuple, int], data: Any = None
) -> list[Problem]:
    """Turn a pydantic ValidationError into located problems (``data``: the raw mapping)."""
    out: list[Problem] = []
    for err in error.errors():
        loc, message = _message(model, err, _clean_loc(tuple(err["loc"])), data)
        out.append(Problem(file, _line(lines, loc), yamlio.format_path(loc), message))
    return out


# --- checks on the raw mapping (reported together with the field errors) ------------------


def _raw_models(model: type[BaseModel], data: Any, path: tuple = ()) -> Iterator[tuple[type[BaseModel], dict, tuple]]:
    """Every mapping of the raw data that ``model`` (or one of its sub-models) validates."""
    if not isinstance(data, dict):
        return
    yield model, data, path
    for name, field in model.model_fields.items():
        key = field.alias or name
        sub = _field_model(model, name, data)
        if sub is None or key not in data:
            continue
        value = data[key]
        if isinstance(value, list):
            for i, item in enumerate(value):
                yield from _raw_models(sub, item, path + (key, i))
        else:
            yield from _raw_models(sub, value, path + (key,))


def _raw_key(model: type[BaseModel], name: str) -> str:
    return model.model_fields[name].alias or name


def _rule_problems(model: type[BaseModel], data: Any, file: str, lines: dict[tuple, int]) -> list[Problem]:
    """The either/or rules (OneOf) of every mapping, judged by which keys are written."""
    out = []
    for cls, raw, path in _raw_models(model, data):
        for rule in getattr(cls, "RULES", ()):
            message = rule.problem(lambda n, cls=cls, raw=raw: raw.get(_raw_key(cls, n)) is not None)
            if message:
                out.append(Problem(file, _line(lines, path), yamlio.format_path(path), message))
    return out


def _input_warnings(model: type[BaseModel], data: Any) -> dict[int, list[str]]:
    """Warnings on probable slips (UsualAtMost), by case index, naming the key in the case."""
    out: dict[int, list[str]] = {}
    for cls, raw, path in _raw_models(model, data):
        if len(path) < 2 or path[0] != "cases":
            continue
        for name, field in cls.model_fields.items():
            key = _raw_key(cls, name)
            for meta in field.metadata:
                if isinstance(meta, UsualAtMost) and key in raw:
                    warning = meta.warning(yamlio.format_path(path[2:] + (key,)), raw[key])
                    if warning:
                        out.setdefault(path[1], []).append(warning)
    return out


def _name_problems(data: Any, file: str, lines: dict[tuple, int]) -> list[Problem]:
    """Case names must be unique: they title the sheet's sections and name the figure files."""
    cases = data.get("cases") if isinstance(data, dict) else None
    if not isinstance(cases, list):
        return []
    first: dict[str, int] = {}
    out = []
    for i, case in enumerate(cases):
        name = case.get("name") if isinstance(case, dict) else None
        if not isinstance(name, str) or not name.strip():
            continue
        folded = " ".join(name.split()).casefold()
        if folded in first:
            path = ("cases", i, "name")
            out.append(
                Problem(
                    file,
                    _line(lines, path),
                    yamlio.format_path(path),
                    f"the case name {shown(name)} is already used by cases[{first[folded]}]: "
                    "give every case its own name (it titles the case's section and names its figures)",
                )
            )
        else:
            first[folded] = i
    return out


def file_command(data: dict, lines: dict[tuple, int], file: str, command: str | None) -> str:
    """The command a file is for: the subcommand given and/or the file's ``command:``."""
    given = data.get("command")
    line = lines.get(("command",))
    expected = ", ".join(COMMANDS)
    if given is not None and given not in COMMANDS:
        raise InputError(
            [Problem(file, line, "command", f"unknown command {shown(given)}, expected one of {expected}")]
        )
    if command is not None and given is not None and given != command:
        raise InputError(
            [Problem(file, line, "command", f"this file is for 'actions {given}', not 'actions {command}'")]
        )
    name = command or given
    if name is None:
        raise InputError(
            [Problem(file, 1, "command", f"required key is missing: say which command the file is for ({expected})")]
        )
    return name


def _in_order(problems: list[Problem]) -> list[Problem]:
    """Problems by line (stable), each once."""
    unique = list(dict.fromkeys(problems))
    return sorted(unique, key=lambda p: p.line or 0)


def validate_file(
    data: dict,
    lines: dict[tuple, int],
    file: str,
    case_model: type[CaseT],
    results: expect.ResultUnits | None = None,
    records: dict | None = None,
) -> tuple[CaseFile[CaseT], dict[int, dict[str, expect.Expectation]]]:
    """Validate loaded YAML as a case file of ``case_model``, with its ``expect:`` blocks.

    Every problem of the file is reported together (raises InputError): field errors, the
    either/or rules of every mapping, duplicate case names, and ``expect:`` values that do
    not match their result (``results``: the command's result units). Returns the file and,
    per case index, its parsed expectations. ``records``: the record files read (filled in
    here, see :class:`~actions_cli.cases.spectrum.RecordSource`; given filled, they are not
    read again).
    """
    model = CaseFile[case_model]  # type: ignore[valid-type]
    problems: list[Problem] = []
    validated = None
    try:
        # the context tells validators where the case file is (record files are read relative to it)
        context = {"file": file, "records": {} if records is None else records}
        validated = model.model_validate(data, context=context)
    except ValidationError as exc:
        problems += problems_from(exc, model, file, lines, data)
        problems += _rule_problems(model, data, file, lines)
    problems += _name_problems(data, file, lines)
    expectations: dict[int, dict[str, expect.Expectation]] = {}
    if results is not None:
        expectations, expect_problems = expect.read_blocks(data, results, file, lines)
        problems += expect_problems
    if problems or validated is None:
        raise InputError(_in_order(problems))
    warnings = _input_warnings(model, data)
    for i, case in enumerate(validated.cases):
        case._input_warnings = tuple(warnings.get(i, ()))
    return validated, expectations
