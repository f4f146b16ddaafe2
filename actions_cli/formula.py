"""A code equation as data: the function that evaluates it, with its reference and LaTeX.

Pure module: no pint, numpy, I/O. The decorator keeps the equation's reference and its
symbolic form next to the code that evaluates it, so they cannot drift apart; the sheet
(``actions_cli.sheet``) uses them to record a numbered step.

Example::

    @formula(
        ref=Ref(PAPER, "Eq. (4a)"),
        latex=r"V = \\frac{m(1+\\nu)V_o}{m+M}",
        subst=r"\\frac{<m>(1+<nu>)<v0>}{<m>+<M>}",
        units={"m": "kg", "nu": "", "v0": "m/s", "M": "kg"},
        result_unit="m/s",
    )
    def target_velocity(m, nu, v0, M):
        return m * (1 + nu) * v0 / (m + M)

``ref`` is an :class:`actions_cli.citations.Ref` (the document and the locator, checked
when the module is imported), from which the sheet numbers its references.
``subst`` is the right-hand side with ``<name>`` placeholders that the sheet fills with the
argument values in display units. ``units`` gives each argument's SI unit as a pint-parsable
string ("" for dimensionless); ``result_unit`` the SI unit of the return value. The wrapped
function stays an ordinary callable on floats and numpy arrays.
"""

from __future__ import annotations

import functools
import inspect
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

_PLACEHOLDER = re.compile(r"<([A-Za-z_][A-Za-z0-9_]*)>")
_POWERED = re.compile(r"(<[A-Za-z_][A-Za-z0-9_]*>)\^")


@dataclass
class Formula:
    """An equation: evaluator, reference, symbolic LaTeX and substitution template."""

    func: Callable[..., Any]
    ref: str
    latex: str
    subst: str
    units: dict[str, str]
    result_unit: str
    display: str | None = None
    show: dict[str, str] = field(default_factory=dict)
    name: str = field(default="")
    #: An empirical formula (a code's fit, e.g. T1 = 1.25 kt hn^0.75): dimensionally
    #: inconsistent by nature, its numbers hold only in the stated units.
    empirical: bool = False

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self.func(*args, **kwargs)

    @property
    def placeholders(self) -> list[str]:
        """Argument names used in the substitution template, in order of appearance."""
        return _PLACEHOLDER.findall(self.subst)

    def substitute(self, rendered: dict[str, str]) -> str:
        """Fill the substitution template with already-rendered LaTeX values.

        A value raised to a power is bracketed: ``<h>^{0.75}`` gives ``(18.00\\,m)^{0.75}``,
        never ``18.00 m^{0.75}``, which reads as a power of the unit alone.
        """
        bracketed = _POWERED.sub(r"(\1)^", self.subst)
        return _PLACEHOLDER.sub(lambda m: rendered[m.group(1)], bracketed)

    def shown_unit(self, name: str) -> str | None:
        """The unit argument ``name`` is shown in: ``show``, else its SI unit written with '^'."""
        if name in self.show:
            return self.show[name]
        unit = self.units[name]
        return unit.replace("**", "^") if "**" in unit else None

    def arguments(self, values: dict[str, Any]) -> dict[str, Any]:
        """The entries of ``values`` that this formula's function takes."""
        return {name: values[name] for name in self.parameters if name in values}

    @property
    def parameters(self) -> tuple[str, ...]:
        return tuple(inspect.signature(self.func).parameters)


@dataclass(frozen=True)
class Branch:
    """One branch of a piecewise formula: where it applies and the formula that applies there."""

    when: str  # LaTeX of the condition, e.g. r"T \le T_m"
    test: Callable[..., Any]  # keyword arguments (SI) → bool, elementwise on arrays
    formula: Formula


@dataclass(frozen=True)
class Piecewise:
    """A formula with branches (a code table's ranges, a model's regimes), tried in order.

    Calling it evaluates elementwise on numpy arrays (the first branch whose test holds);
    :meth:`choose` gives the branch of scalar arguments, which the sheet records with its
    condition, so the branch rule is written once.
    """

    name: str
    ref: str
    branches: tuple[Branch, ...]

    @property
    def latex(self) -> str:
        """The whole rule as one LaTeX ``cases`` block: ``F = \\begin{cases} … & cond \\\\ … \\end{cases}``."""
        lhs = self.branches[0].formula.latex.split("=", 1)[0].strip()
        rows = [rf"{b.formula.latex.split('=', 1)[1].strip()} & {b.when}" for b in self.branches]
        return lhs + r" = \begin{cases} " + r" \\ ".join(rows) + r" \end{cases}"

    def choose(self, **values: Any) -> Branch:
        for branch in self.branches:
            if bool(branch.test(**values)):
                return branch
        raise ValueError(f"{self.name}: no branch applies to {values}")

    def __call__(self, **values: Any) -> Any:
        import numpy as np

        conditions = [np.asarray(b.test(**values), dtype=bool) for b in self.branches]
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # branches not taken may not exist
            results = [b.formula(**b.formula.arguments(values)) for b in self.branches]
        shape = np.broadcast_shapes(*(np.shape(x) for x in conditions + results))
        if not np.all(np.logical_or.reduce([np.broadcast_to(c, shape) for c in conditions])):
            raise ValueError(f"{self.name}: no branch applies to some of the values")
        out = np.select([np.broadcast_to(c, shape) for c in conditions], [np.broadcast_to(r, shape) for r in results])
        return float(out) if out.ndim == 0 else out


def formula(
    *,
    ref: str,
    latex: str,
    subst: str,
    units: dict[str, str],
    result_unit: str,
    display: str | None = None,
    show: dict[str, str] | None = None,
    empirical: bool = False,
) -> Callable[[Callable[..., Any]], Formula]:
    """Decorate a pure function as a referenced equation (see module docstring).

    ``display`` optionally names the unit the result is shown in on a sheet (for example
    "kN" for a force); without it the sheet picks the display unit for the dimension.
    ``show`` does the same for arguments, e.g. ``{"D": "mm"}`` for a displacement.
    ``empirical=True`` marks an empirical formula, dimensionally inconsistent by nature
    (its numbers hold only in the units of ``units``).
    """

    def wrap(func: Callable[..., Any]) -> Formula:
        unknown = set(_PLACEHOLDER.findall(subst)) - set(units)
        if unknown:
            raise TypeError(f"{func.__name__}: placeholders without units: {sorted(unknown)}")
        f = Formula(
            func=func,
            ref=ref,
            latex=latex,
            subst=subst,
            units=dict(units),
            result_unit=result_unit,
            display=display,
            show=dict(show or {}),
            name=func.__name__,
            empirical=empirical,
        )
        functools.update_wrapper(f, func)  # type: ignore[arg-type]
        return f

    return wrap
