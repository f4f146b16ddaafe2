"""Seismic codes behind one interface, chosen by a case's ``code:``.

A seismic code is one module here (``en1998_1``, ``ts1170_5``, ``nzs1170_5``) holding a :class:`SeismicCode`:
its name (the ``code:`` value), its title with edition, the document it cites, its own case
fields, and four functions —

* ``hazard(case, log)``: the site parameters and the probability (a :class:`Hazard`);
* ``spectrum(case, hazard, log)``: the elastic site spectrum with its A–V–D parameters
  (an :class:`ElasticSpectrum`);
* ``period(case, log)``: the structure's fundamental period T1 (given, or the code's rule);
* ``equivalent_static(case, spectrum, t1, log)``: the code's equivalent static method where it
  has one (a :class:`StaticActions`), else None.

Each function writes what it does to a :class:`Log` as numbered-step data (a formula
evaluated, or a table look-up, a given value or a rule), which the seismic command lays out on
its sheet without computing anything again; this layer knows no sheet. ``case`` is the
validated case model, read by attribute only (provisions import no case model).

A further code is one more module here (which declares its standard's document and
registers it, :func:`actions_cli.citations.register`, before its Refs are built), its name in
:data:`NAMES` and its module in ``_codes``, and its site model in :mod:`actions_cli.cases.seismic` (``SITE_MODELS``,
``SiteModel``). The default code, AS 1170.4 (:mod:`actions_cli.provisions.as1170_4`), keeps the
seismic command's own path, whose sheet records that standard's steps one by one (earthquake
design category, Table 2.1, the trilinear comparison), as before codes were pluggable.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from actions_cli.citations import PAPER, Cite, Document, Ref
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.errors import ProvisionLookupError
from actions_cli.formula import Formula, Piecewise, formula

_2PI = 2.0 * math.pi
_G_LATEX = rf"{STANDARD_GRAVITY:g}\ \mathrm{{m/s^2}}"


@dataclass(frozen=True)
class Step:
    """One numbered step as data: a formula evaluated (``formula`` with its SI ``arguments``)
    or, without a formula, a table look-up, a given value or a rule (``ref``, ``latex``, and
    ``value`` in the SI ``unit``, shown in ``display``; or text). ``key`` names the result it
    gives ("" for none)."""

    title: str
    value: Any
    formula: Formula | Piecewise | None = None
    arguments: Mapping[str, Any] = field(default_factory=dict)
    ref: str = Cite()
    latex: str = ""
    unit: str = ""
    display: str | None = None
    note: str = ""
    substituted: str = ""
    key: str = ""


@dataclass
class Log:
    """What a code's functions did, in order: steps, notes for the sheet, warnings."""

    steps: list[Step] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def formula(self, title: str, f: Formula | Piecewise, *, key: str = "", note: str = "", **arguments: Any):
        """Evaluate ``f`` on SI ``arguments``, keep the step, return the value."""
        value = f(**arguments)
        value = float(value) if np.ndim(value) == 0 else value
        self.steps.append(Step(title, value, f, dict(arguments), note=note, key=key))
        return value

    def rule(
        self,
        title: str,
        ref: str,
        latex: str,
        value: Any,
        unit: str = "",
        *,
        display: str | None = None,
        note: str = "",
        substituted: str = "",
        key: str = "",
    ):
        """Keep a step that is a look-up, a given value or a rule; return ``value``."""
        self.steps.append(
            Step(
                title,
                value,
                ref=ref,
                latex=latex,
                unit=unit,
                display=display,
                note=note,
                substituted=substituted,
                key=key,
            )
        )
        return value

    def note(self, text: str) -> None:
        if text not in self.notes:
            self.notes.append(text)

    def warn(self, text: str) -> None:
        if text not in self.warnings:
            self.warnings.append(text)


@dataclass(frozen=True)
class Hazard:
    """A code's site hazard: its parameters (SI; by name), the annual probability of
    exceedance (None: not used by the code) and the peak ground acceleration (m/s², or None
    where the code gives none)."""

    parameters: Mapping[str, Any]
    probability: float | None
    pga: float | None


@dataclass(frozen=True)
class ElasticSpectrum:
    """A code's elastic site spectrum (5 % damping unless the code says otherwise) in the
    unified model's A–V–D terms. SI: accelerations m/s², velocities m/s, displacements m,
    periods s.

    ``rsa(T)`` is the elastic spectral acceleration, vectorised. ``t1`` ends the plateau,
    ``t2`` starts the code's long-period (displacement) branch; ``dmax`` is None where that
    branch has no displacement plateau (the displacement keeps growing with T).
    ``construct`` says how the spectrum relates to the paper's tri-linear construct.
    """

    label: str
    rsa: Callable[[Any], Any]
    amax: float
    vmax: float
    dmax: float | None
    t1: float
    t2: float
    pga: float | None
    construct: str
    #: the damping ratio the spectrum is for (5 % unless the code corrects for the case's damping)
    damping: float = 0.05
    #: the spectrum as a piecewise formula and its arguments at a period (for the step at T1)
    piecewise: Piecewise | None = None
    arguments: Callable[[float], dict[str, Any]] | None = None
    #: the longest period the code defines its spectrum for (None: every period); figures end there
    max_period: float | None = None

    def rsv(self, period):
        return np.asarray(period) / _2PI * np.asarray(self.rsa(period))

    def rsd(self, period):
        return (np.asarray(period) / _2PI) ** 2 * np.asarray(self.rsa(period))


@dataclass(frozen=True)
class StaticActions:
    """The result of a code's equivalent static method: the design coefficient V/Wt, the
    base shear (N) and the level forces (N, bottom level first; None without levels)."""

    coefficient: float
    coefficient_label: str
    base_shear: float | None
    level_forces: np.ndarray | None
    method: str


@dataclass(frozen=True)
class SeismicCode:
    """One seismic code: its ``code:`` name, title (with edition), the documents it cites and
    its four functions (see the module docstring)."""

    name: str
    title: str
    hazard: Callable[[Any, Log], Hazard]
    spectrum: Callable[[Any, Hazard, Log], ElasticSpectrum]
    period: Callable[[Any, Log], float]
    equivalent_static: Callable[[Any, ElasticSpectrum, float, Log], StaticActions | None]
    scope: str = ""
    built_in: str = ""
    #: the document the code's steps cite (registered in actions_cli.citations)
    document: Document | None = None
    #: the case's own fields the code reads besides site and structure (listed as inputs)
    case_fields: tuple[str, ...] = ()


# ---------------------------------------------------------------------------------------
# formulas every code's A–V–D view uses
# ---------------------------------------------------------------------------------------


@formula(
    ref=Ref(PAPER, "Eq. (2a)"),
    latex=r"V_{max} = \frac{A_{max}\,T_{c1}}{2\pi}",
    subst=r"\frac{<amax> \times <t1>}{2\pi}",
    units={"amax": "m/s^2", "t1": "s"},
    result_unit="m/s",
    display="mm/s",
    show={"amax": "g0"},
)
def plateau_velocity(amax, t1):
    """Vmax (m/s) of a spectrum whose plateau Amax ends at T_c1 and whose next branch is
    constant velocity (RSA ∝ 1/T)."""
    return amax * t1 / _2PI


@formula(
    ref=Ref(PAPER, "Eq. (2b)"),
    latex=r"D_{max} = \frac{V_{max}\,T_{c2}}{2\pi}",
    subst=r"\frac{<vmax> \times <t2>}{2\pi}",
    units={"vmax": "m/s", "t2": "s"},
    result_unit="m",
    display="mm",
)
def plateau_displacement(vmax, t2):
    """Dmax (m) of a spectrum whose constant-velocity branch ends at T_c2 and whose next
    branch is constant displacement (RSA ∝ 1/T²)."""
    return vmax * t2 / _2PI


@formula(
    ref=Ref(PAPER, "Sec. 6 (F = M·RSA, elastic)"),
    latex=r"F_e = \frac{W_t}{g}\,RSA(T_1)",
    subst=rf"\frac{{<wt>}}{{{_G_LATEX}}} \times <rsa>",
    units={"wt": "N", "rsa": "m/s^2", "g": "m/s^2"},
    result_unit="N",
    display="kN",
    show={"rsa": "g0"},
)
def elastic_force(wt, rsa, g=STANDARD_GRAVITY):
    """The elastic (unreduced) seismic force on the structure's mass Wt/g at RSA(T1) (N)."""
    return wt / g * rsa


def listed(value: Any, names: tuple[str, ...], refusal: str) -> str:
    """``value`` as one of a code's listed names (a class, a type: written in capitals, spaces
    ignored), or ProvisionLookupError with ``refusal`` (which says what is listed)."""
    text = str(value).strip().upper()
    if text not in names:
        raise ProvisionLookupError(refusal)
    return text


def listed_return_period(annual_probability: float, periods, rtol: float = 0.01) -> int | None:
    """The return period (years) of a code table's list that an annual probability of
    exceedance is, within ``rtol``; None if it is none of them."""
    rp = 1.0 / float(annual_probability)
    return next((p for p in periods if math.isclose(rp, p, rel_tol=rtol)), None)


def given_period(case, log: Log) -> float:
    """T1 as the case gives it (for a code whose period formulas are not built in)."""
    t = case.structure.period
    log.rule("Fundamental period: value given by user", "Value given by user", "T_1", t, "s", key="period")
    return t


# ---------------------------------------------------------------------------------------
# the registry
# ---------------------------------------------------------------------------------------


def _codes() -> dict[str, SeismicCode]:
    from actions_cli.provisions.seismic import en1998_1, nzs1170_5, ts1170_5

    return {c.name: c for c in (en1998_1.CODE, ts1170_5.CODE, nzs1170_5.CODE)}


#: ``code:`` values beside the default: the AS 1170.4 path of the seismic command is its own
#: (its sheet records the standard's steps one by one, as before codes were pluggable).
DEFAULT = "as1170.4"
NAMES: tuple[str, ...] = (DEFAULT, "ts1170.5", "nzs1170.5", "en1998-1")


def code(name: str) -> SeismicCode:
    """The seismic code of a ``code:`` value other than the default."""
    return _codes()[name]


def documents() -> tuple[Document, ...]:
    """The documents the pluggable codes cite, in the order of the registry above."""
    return tuple(c.document for c in _codes().values() if c.document is not None)
