"""What a calculation sheet is made of: inputs, numbered steps, results, warnings, figures.

A command builds one :class:`CaseSheet` per case through :class:`CaseSheet.step`, which
evaluates a :class:`~actions_cli.formula.Formula`, records its reference, symbolic LaTeX,
the formula with values substituted and the result in display units, and returns the SI
value for the next step. Templates only lay these records out; they compute nothing.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from actions_cli import units
from actions_cli.citations import uncited_name
from actions_cli.formula import Formula, Piecewise


@dataclass(frozen=True)
class Quantity:
    """A value in a named (pint-parsable) unit, as shown on a sheet and in JSON."""

    value: float
    unit: str
    count: bool = False  # a whole number of things (modes, contacts): shown without decimals

    @classmethod
    def from_si(cls, value: float, si_unit: str, display: str | None = None) -> Quantity:
        shown = display if display is not None else units.display_unit(si_unit)
        return cls(units.convert(float(value), si_unit, shown), shown)

    def to_json(self) -> dict[str, Any]:
        return {"value": self.value, "unit": self.unit}

    def latex(self, sig: int = 4) -> str:
        """LaTeX of the value, e.g. ``4.080\\,\\mathrm{kN}``."""
        number = self._number(sig)
        if number.startswith("-"):
            number = "(" + number + ")"
        unit = units.latex_unit(self.unit)
        return f"{number}\\,{unit}" if unit else number

    def text(self, sig: int = 4, trim: bool = False) -> str:
        number = self._number(sig, trim)
        return f"{number} {units.pretty_unit(self.unit)}" if self.unit else number

    def _number(self, sig: int, trim: bool = False) -> str:
        if self.count:
            return str(round(self.value))
        return units.format_number(self.value, sig, trim)


Value = Quantity | str | list[Quantity]


def value_to_json(value: Value) -> Any:
    """JSON form of a result value (README, "JSON output": quantities as {value, unit}, text as text)."""
    if isinstance(value, Quantity):
        return value.to_json()
    if isinstance(value, list):
        return [v.to_json() for v in value]
    return value


def value_text(value: Value, sig: int = 4, trim: bool = False) -> str:
    """A result or input value as plain text with its unit."""
    if isinstance(value, Quantity):
        return value.text(sig, trim)
    if isinstance(value, list):
        return ", ".join(v.text(sig, trim) for v in value)
    return value


@dataclass(frozen=True)
class InputRow:
    """One line of the inputs table: symbol, description, value and where it came from."""

    symbol: str
    description: str
    value: Value
    source: str  # "given", "default", or the table/clause a looked-up value comes from


@dataclass(frozen=True)
class Step:
    """One numbered calculation step."""

    number: int
    title: str
    reference: str
    latex: str
    substituted: str
    result: Value
    note: str = ""
    symbol: str = ""  # LaTeX symbol of the result, for steps without a substituted formula

    def to_json(self) -> dict[str, Any]:
        return {
            "number": self.number,
            "title": self.title,
            "reference": self.reference,
            "latex": self.latex,
            "substituted": self.substituted,
            "result": value_to_json(self.result),
        }


@dataclass(frozen=True)
class Result:
    """A named result of the case (its stable key, as in the README) with its label; whether
    page 1 lists it as a design action, and where it acts (see
    :class:`actions_cli.results.ResultSpec`)."""

    key: str
    label: str
    value: Value
    design_action: bool = False
    at: str = ""
    steps_before: int | None = None  # steps on the sheet when it was reported: its basis is among them


@dataclass(frozen=True)
class Table:
    """A small table on the sheet (for example storey forces), already formatted."""

    title: str
    reference: str
    header: list[str]
    rows: list[list[str]]

    def __post_init__(self) -> None:
        _check_reference(f"table {self.title!r}", self.reference)


@dataclass(frozen=True)
class FigureSpec:
    """A figure to draw (or a data file): its name (file stem), caption and a renderer.

    The renderer returns the file's text (SVG for ``kind="svg"``, CSV for ``kind="csv"``) and
    is called only when a report is written, so `--json` and `actions check` never import
    matplotlib.
    """

    name: str
    caption: str
    render: Callable[[], str]
    kind: str = "svg"


CHECK_STEPS = False
"""When set (the test suite sets it), a step recorded with a ``value`` computed by ``solve``
is checked against a fresh evaluation of its formula on the arguments it shows, and a
reference (a step's, an input's source, a table's) that names a document in plain text
instead of citing it with a Ref is refused."""


def _check_reference(where: str, reference: str) -> None:
    if CHECK_STEPS and (name := uncited_name(reference)) is not None:
        raise AssertionError(f"{where}: {reference!r} names {name!r} in plain text: cite it with a Ref")


def _check_step(title: str, f: Formula, kwargs: dict[str, Any], value: float) -> None:
    import math

    fresh = float(f(**kwargs))
    if not math.isclose(fresh, float(value), rel_tol=1e-12, abs_tol=1e-300):
        raise AssertionError(f"step {title!r}: solve gave {value!r}, its formula gives {fresh!r}")


@dataclass
class CaseSheet:
    """Everything the sheet says about one case."""

    name: str
    command: str
    model: str = ""
    inputs: list[InputRow] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)
    results: dict[str, Result] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    figures: list[FigureSpec] = field(default_factory=list)
    #: the statement of scope the sheet is under: its command's, or a variant of it
    #: (``"seismic:en1998-1"``, a seismic case under another code); see report.scope
    scope: str = ""
    solution: Any = None  # the command's typed result in SI (e.g. impact's ImpactResult)
    # a section of another sheet (see section()): the sheet its steps and warnings go to, and their prefix
    host: CaseSheet | None = field(default=None, repr=False, compare=False)
    prefix: str = ""

    def section(self, command: str, prefix: str) -> CaseSheet:
        """A sheet on which another command records its part of this case, as a section of this one.

        The steps recorded on it are numbered on this sheet, titled "<prefix>: <title>" (the
        title's first letter in lower case), and its warnings are this sheet's, "<prefix>:
        <warning>"; its inputs, results, notes, tables and figures stay on the section (this
        sheet reports what it uses of them from the solved values).
        """
        return CaseSheet(name=self.name, command=command, host=self, prefix=prefix)

    # -- recording -------------------------------------------------------------------
    def given(
        self,
        symbol: str,
        description: str,
        value: float,
        si_unit: str,
        source: str = "given",
        display: str | None = None,
    ) -> float:
        """Record an input value (SI) in the inputs table; return it unchanged."""
        _check_reference(f"input {description!r}", source)
        self.inputs.append(InputRow(symbol, description, Quantity.from_si(value, si_unit, display), source))
        return value

    def given_text(self, symbol: str, description: str, text: str, source: str = "given") -> str:
        _check_reference(f"input {description!r}", source)
        self.inputs.append(InputRow(symbol, description, text, source))
        return text

    def step(
        self,
        title: str,
        f: Formula | Piecewise,
        *,
        display: str | None = None,
        note: str = "",
        ref: str | None = None,
        value: float | None = None,
        **kwargs: float,
    ) -> float:
        """Evaluate formula ``f`` on SI keyword arguments and record the step; return SI.

        ``value`` is the result already computed by the command's ``solve`` from the same
        arguments: it is recorded as it is (with :data:`CHECK_STEPS` set, as the tests set it,
        it is compared with a fresh evaluation). A :class:`~actions_cli.formula.Piecewise`
        formula records the branch that applies, its condition written before it
        ("T ≤ T_m ⇒ F = …").
        """
        latex = None
        if isinstance(f, Piecewise):
            branch = f.choose(**kwargs)
            f, kwargs = branch.formula, branch.formula.arguments(kwargs)
            latex = rf"{branch.when} \;\Rightarrow\; {f.latex}"
        if value is None:
            value = f(**kwargs)
        elif CHECK_STEPS:
            _check_step(title, f, kwargs, value)
        result = Quantity.from_si(float(value), f.result_unit, display or f.display)
        self._append(title, ref or f.ref, latex or f.latex, self._substituted(f, kwargs), result, note)
        return float(value)

    def step_vector(
        self,
        title: str,
        f: Formula,
        *,
        display: str | None = None,
        note: str = "",
        substituted: str | None = None,
        values: Any = None,
        **kwargs: Any,
    ) -> list[float]:
        """Evaluate ``f`` elementwise (array arguments, e.g. one value per storey) and record one
        step whose result is the list; ``substituted`` replaces the substituted formula, which
        is otherwise written with the first element's values. ``values`` are the results
        already computed by ``solve`` (checked as :meth:`step` checks ``value``). Returns the SI
        values."""
        import numpy as np

        if values is None:
            values = np.atleast_1d(np.asarray(f(**kwargs), dtype=float))
        else:
            values = np.atleast_1d(np.asarray(values, dtype=float))
            if CHECK_STEPS and not np.allclose(np.asarray(f(**kwargs), dtype=float), values, rtol=1e-12, atol=0.0):
                raise AssertionError(f"step {title!r}: solve's values differ from its formula's")
        result = [Quantity.from_si(float(v), f.result_unit, display or f.display) for v in values]
        if substituted is None:
            first = {k: np.atleast_1d(np.asarray(v, dtype=float))[0] for k, v in kwargs.items()}
            substituted = self._substituted(f, first)
        self._append(title, f.ref, f.latex, substituted, result, note)
        return [float(v) for v in values]

    @staticmethod
    def _substituted(f: Formula, kwargs: dict[str, Any]) -> str:
        rendered = {
            name: Quantity.from_si(float(kwargs[name]), f.units[name], f.shown_unit(name)).latex()
            for name in f.placeholders
        }
        return f.substitute(rendered)

    def record(
        self,
        title: str,
        reference: str,
        latex: str,
        result: Value,
        substituted: str = "",
        note: str = "",
        symbol: str = "",
    ) -> None:
        """Record a step that is not a formula evaluation (a table look-up, a rule).

        ``symbol`` names the result when the LaTeX does not end in it ("… ⇒ Δ = 116 mm").
        """
        self._append(title, reference, latex, substituted, result, note, symbol)

    def _append(self, title, reference, latex, substituted, result, note, symbol="") -> None:
        _check_reference(f"step {title!r}", reference)
        if self.host is not None:
            title = f"{self.prefix}: {title[0].lower()}{title[1:]}"
            self.host._append(title, reference, latex, substituted, result, note, symbol)
            return
        self.steps.append(Step(len(self.steps) + 1, title, reference, latex, substituted, result, note, symbol))

    def result(
        self, key: str, label: str, value: float | Value, si_unit: str | None = None, display: str | None = None
    ) -> None:
        """Record a named result; ``value`` in SI with ``si_unit``, or a ready Value."""
        if si_unit is not None:
            value = Quantity.from_si(float(value), si_unit, display)  # type: ignore[arg-type]
        self.results[key] = Result(key, label, value, len(self.steps))  # type: ignore[arg-type]

    def report(self, spec: Any, value: Any, label: str | None = None) -> None:
        """Record the result declared by ``spec`` (an :class:`actions_cli.results.ResultSpec`).

        ``value`` is in the spec's computed (SI) unit (a float, or a list for a list result),
        or text: a text result, or a statement where a quantity does not apply ("not
        required"), or a :class:`Quantity` (list) already in the reporting unit. ``label``
        overrides the declared label where the sheet qualifies it (e.g. "(EDC I, Cl 5.3)").
        """
        shown: Value
        if isinstance(value, str):
            shown = value
        elif isinstance(value, Quantity) or (isinstance(value, list) and value and isinstance(value[0], Quantity)):
            units_shown = {q.unit for q in (value if isinstance(value, list) else [value])}
            wanted = spec.unit[0] if isinstance(spec.unit, tuple) else spec.unit
            if units_shown != {wanted}:
                raise ValueError(f"result {spec.key!r} is declared in {wanted!r}, not {sorted(units_shown)}")
            shown = value
        elif spec.unit is None:
            raise ValueError(f"result {spec.key!r} is a text result, not {value!r}")
        elif isinstance(spec.unit, tuple):
            shown = [Quantity.from_si(float(v), spec.computed_unit, spec.unit[0]) for v in value]
        else:
            shown = Quantity.from_si(float(value), spec.computed_unit, spec.unit)
            if spec.count:
                shown = Quantity(shown.value, shown.unit, count=True)
        shown_label = label if label is not None else spec.label
        self.results[spec.key] = Result(
            spec.key,
            shown_label,
            shown,
            getattr(spec, "design_action", False),
            getattr(spec, "at", ""),
            len(self.steps),
        )

    def warn(self, message: str) -> None:
        if self.host is not None:
            self.host.warn(f"{self.prefix}: {message}")
            return
        if message not in self.warnings:
            self.warnings.append(message)

    # -- output ---------------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "results": {k: value_to_json(r.value) for k, r in self.results.items()},
            "steps": [s.to_json() for s in self.steps],
            "warnings": list(self.warnings),
        }
