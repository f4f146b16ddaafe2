"""Static action effects of a point load F on a prismatic member: support reactions and the
largest bending moment, with its location, for each support case.

Pure functions on SI floats (no I/O, no pint). Closed forms of Roark's Formulas for Stress
and Strain, 8th ed. (Young, Budynas & Sadegh, 2012), Table 8.1, case 1 (concentrated
intermediate load): 1e (simply supported), 1a (cantilever), 1c (one end fixed, the other
simply supported: ``propped``), 1d (both ends fixed). The statically indeterminate cases follow
from compatibility of the deflections; the tests check them against equilibrium and an
independent finite-element model.

Coordinates: x from the first support (the fixed end of a cantilever or of a propped member);
the load F acts at x = a, b = L − a. Roark's cases 1a and 1c measure from the other end (the
free end of 1a, the simply supported end of 1c): here they are mirrored, and their steps say
"fixed at the first support". Reactions are the support forces opposing F (positive
when F is positive); moments are magnitudes, ``hogging`` at a fixed support, ``sagging``
under the load. Under a point load the bending moment is linear between the supports and the
load point, so its largest magnitude is at one of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from actions_cli.citations import ROARK, Ref
from actions_cli.formula import Formula, formula
from actions_cli.mechanics.members import check_impact_height

_TABLE = Ref(ROARK, "Table 8.1")
_MOMENT = {"result_unit": "N*m", "display": "kN*m"}
_FORCE = {"result_unit": "N", "display": "kN"}


# --------------------------------------------------------------------------- simply supported (1e)


@formula(
    ref=_TABLE.plus(", case 1e"),
    latex=r"R_1 = \frac{F\,(L - a)}{L}",
    subst=r"\frac{<F> \cdot (<L> - <a>)}{<L>}",
    units={"F": "N", "L": "m", "a": "m"},
    **_FORCE,
)
def simply_supported_first_reaction(F, L, a):
    """Reaction at the first support of a simply supported member: F b / L."""
    return F * (L - a) / L


@formula(
    ref=_TABLE.plus(", case 1e"),
    latex=r"R_2 = \frac{F\,a}{L}",
    subst=r"\frac{<F> \cdot <a>}{<L>}",
    units={"F": "N", "L": "m", "a": "m"},
    **_FORCE,
)
def simply_supported_second_reaction(F, L, a):
    """Reaction at the second support of a simply supported member: F a / L."""
    return F * a / L


@formula(
    ref=_TABLE.plus(", case 1e"),
    latex=r"M_a = \frac{F\,a\,(L - a)}{L}",
    subst=r"\frac{<F> \cdot <a> \cdot (<L> - <a>)}{<L>}",
    units={"F": "N", "L": "m", "a": "m"},
    **_MOMENT,
)
def simply_supported_load_moment(F, L, a):
    """Sagging moment under the load of a simply supported member: F a b / L."""
    return F * a * (L - a) / L


# --------------------------------------------------------------------------- cantilever (1a)


@formula(
    ref=_TABLE.plus(", case 1a (fixed at the first support)"),
    latex=r"R_1 = F",
    subst=r"<F>",
    units={"F": "N"},
    **_FORCE,
)
def cantilever_reaction(F):
    """Shear at the fixed end of a cantilever: F."""
    return F + 0.0 * F


@formula(
    ref=_TABLE.plus(", case 1a (fixed at the first support)"),
    latex=r"M_1 = F\,a",
    subst=r"<F> \cdot <a>",
    units={"F": "N", "a": "m"},
    **_MOMENT,
)
def cantilever_fixed_moment(F, a):
    """Moment at the fixed end of a cantilever (the base moment of a column): F a."""
    return F * a


# --------------------------------------------------------------------------- propped (1c)


@formula(
    ref=_TABLE.plus(", case 1c (fixed at the first support)"),
    latex=r"R_2 = \frac{F\,a^2\,(3L - a)}{2L^3}",
    subst=r"\frac{<F> \cdot <a>^2 \cdot (3 \cdot <L> - <a>)}{2 \cdot <L>^3}",
    units={"F": "N", "L": "m", "a": "m"},
    **_FORCE,
)
def propped_second_reaction(F, L, a):
    """Reaction at the pinned (second) support of a propped member: F a² (3L − a) / (2L³)."""
    return F * a**2 * (3 * L - a) / (2 * L**3)


@formula(
    ref=_TABLE.plus(", case 1c (fixed at the first support)"),
    latex=r"R_1 = \frac{F\,(L - a)\left[3L^2 - (L - a)^2\right]}{2L^3}",
    subst=r"\frac{<F> \cdot (<L> - <a>) \left[3 \cdot <L>^2 - (<L> - <a>)^2\right]}{2 \cdot <L>^3}",
    units={"F": "N", "L": "m", "a": "m"},
    **_FORCE,
)
def propped_first_reaction(F, L, a):
    """Reaction at the fixed (first) support of a propped member: F b (3L² − b²) / (2L³)."""
    return F * (L - a) * (3 * L**2 - (L - a) ** 2) / (2 * L**3)


@formula(
    ref=_TABLE.plus(", case 1c (fixed at the first support)"),
    latex=r"M_1 = \frac{F\,a\,(L - a)\,(2L - a)}{2L^2}",
    subst=r"\frac{<F> \cdot <a> \cdot (<L> - <a>) \cdot (2 \cdot <L> - <a>)}{2 \cdot <L>^2}",
    units={"F": "N", "L": "m", "a": "m"},
    **_MOMENT,
)
def propped_fixed_moment(F, L, a):
    """Hogging moment at the fixed support of a propped member: F a b (L + b) / (2L²)."""
    return F * a * (L - a) * (2 * L - a) / (2 * L**2)


@formula(
    ref=_TABLE.plus(", case 1c (fixed at the first support)"),
    latex=r"M_a = \frac{F\,a^2\,(L - a)\,(3L - a)}{2L^3}",
    subst=r"\frac{<F> \cdot <a>^2 \cdot (<L> - <a>) \cdot (3 \cdot <L> - <a>)}{2 \cdot <L>^3}",
    units={"F": "N", "L": "m", "a": "m"},
    **_MOMENT,
)
def propped_load_moment(F, L, a):
    """Sagging moment under the load of a propped member: R₂ b."""
    return F * a**2 * (L - a) * (3 * L - a) / (2 * L**3)


# --------------------------------------------------------------------------- fixed-fixed (1d)


@formula(
    ref=_TABLE.plus(", case 1d"),
    latex=r"R_1 = \frac{F\,(L - a)^2\,(L + 2a)}{L^3}",
    subst=r"\frac{<F> \cdot (<L> - <a>)^2 \cdot (<L> + 2 \cdot <a>)}{<L>^3}",
    units={"F": "N", "L": "m", "a": "m"},
    **_FORCE,
)
def fixed_first_reaction(F, L, a):
    """Reaction at the first support of a fixed-ended member: F b² (L + 2a) / L³."""
    return F * (L - a) ** 2 * (L + 2 * a) / L**3


@formula(
    ref=_TABLE.plus(", case 1d"),
    latex=r"R_2 = \frac{F\,a^2\,(3L - 2a)}{L^3}",
    subst=r"\frac{<F> \cdot <a>^2 \cdot (3 \cdot <L> - 2 \cdot <a>)}{<L>^3}",
    units={"F": "N", "L": "m", "a": "m"},
    **_FORCE,
)
def fixed_second_reaction(F, L, a):
    """Reaction at the second support of a fixed-ended member: F a² (L + 2b) / L³."""
    return F * a**2 * (3 * L - 2 * a) / L**3


@formula(
    ref=_TABLE.plus(", case 1d"),
    latex=r"M_1 = \frac{F\,a\,(L - a)^2}{L^2}",
    subst=r"\frac{<F> \cdot <a> \cdot (<L> - <a>)^2}{<L>^2}",
    units={"F": "N", "L": "m", "a": "m"},
    **_MOMENT,
)
def fixed_first_moment(F, L, a):
    """Hogging moment at the first support of a fixed-ended member: F a b² / L²."""
    return F * a * (L - a) ** 2 / L**2


@formula(
    ref=_TABLE.plus(", case 1d"),
    latex=r"M_2 = \frac{F\,a^2\,(L - a)}{L^2}",
    subst=r"\frac{<F> \cdot <a>^2 \cdot (<L> - <a>)}{<L>^2}",
    units={"F": "N", "L": "m", "a": "m"},
    **_MOMENT,
)
def fixed_second_moment(F, L, a):
    """Hogging moment at the second support of a fixed-ended member: F a² b / L²."""
    return F * a**2 * (L - a) / L**2


@formula(
    ref=_TABLE.plus(", case 1d"),
    latex=r"M_a = \frac{2F\,a^2\,(L - a)^2}{L^3}",
    subst=r"\frac{2 \cdot <F> \cdot <a>^2 \cdot (<L> - <a>)^2}{<L>^3}",
    units={"F": "N", "L": "m", "a": "m"},
    **_MOMENT,
)
def fixed_load_moment(F, L, a):
    """Sagging moment under the load of a fixed-ended member: 2 F a² b² / L³."""
    return 2 * F * a**2 * (L - a) ** 2 / L**3


# --------------------------------------------------------------------------- lumped target


@formula(
    ref="Statics: a force F at a lever arm h above the base",
    latex=r"M_{base} = F\,h",
    subst=r"<F> \cdot <h>",
    units={"F": "N", "h": "m"},
    **_MOMENT,
)
def base_moment(F, h):
    """Base moment of a lumped target struck at the lever arm h: F h."""
    return F * h


# --------------------------------------------------------------------------- by support


@dataclass(frozen=True)
class Effect:
    """One action effect of a support case: symbol, what it is, where (x, m) and its formula."""

    symbol: str
    what: str
    formula: Formula
    where: str  # "first", "second" (support) or "load"

    def at(self, L: float, a: float) -> float:
        return {"first": 0.0, "second": L, "load": a}[self.where]


REACTIONS: dict[str, tuple[Effect, ...]] = {
    "pinned-pinned": (
        Effect("R_1", "reaction at the first support", simply_supported_first_reaction, "first"),
        Effect("R_2", "reaction at the second support", simply_supported_second_reaction, "second"),
    ),
    "cantilever": (Effect("R_1", "shear at the fixed end", cantilever_reaction, "first"),),
    "propped": (
        Effect("R_1", "reaction at the fixed support", propped_first_reaction, "first"),
        Effect("R_2", "reaction at the pinned support", propped_second_reaction, "second"),
    ),
    "fixed-fixed": (
        Effect("R_1", "reaction at the first support", fixed_first_reaction, "first"),
        Effect("R_2", "reaction at the second support", fixed_second_reaction, "second"),
    ),
}
"""Support reactions of each support case, from the first support."""

MOMENTS: dict[str, tuple[Effect, ...]] = {
    "pinned-pinned": (Effect("M_a", "sagging moment under the load", simply_supported_load_moment, "load"),),
    "cantilever": (Effect("M_1", "hogging moment at the fixed end", cantilever_fixed_moment, "first"),),
    "propped": (
        Effect("M_1", "hogging moment at the fixed support", propped_fixed_moment, "first"),
        Effect("M_a", "sagging moment under the load", propped_load_moment, "load"),
    ),
    "fixed-fixed": (
        Effect("M_1", "hogging moment at the first support", fixed_first_moment, "first"),
        Effect("M_a", "sagging moment under the load", fixed_load_moment, "load"),
        Effect("M_2", "hogging moment at the second support", fixed_second_moment, "second"),
    ),
}
"""The moments at the points where the largest one can be (supports and load point)."""


@dataclass(frozen=True)
class PointLoadEffects:
    """Reactions (N, from the first support), the candidate moments (N·m) with their
    positions (m), and the largest moment with its position (the first of equal ones) and the
    positions of every moment equal to it within round-off (a fixed-ended member struck at
    midspan: both supports and the load point)."""

    reactions: tuple[float, ...]
    moments: tuple[tuple[str, float, float], ...]  # (symbol, value, x)
    max_moment: float
    max_moment_at: float
    max_moment_positions: tuple[float, ...] = field(default=())


def _evaluate(effect: Effect, F: float, L: float, a: float) -> float:
    return float(effect.formula(**effect.formula.arguments({"F": F, "L": L, "a": a})))


def point_load_effects(support: str, F: float, L: float, a: float) -> PointLoadEffects:
    """Static reactions and moments of the member under a point load F (N) at x = a (m)."""
    check_impact_height(support, L, a)
    reactions = tuple(_evaluate(e, F, L, a) for e in REACTIONS[support])
    moments = tuple((e.symbol, _evaluate(e, F, L, a), e.at(L, a)) for e in MOMENTS[support])
    _, largest, _ = max(moments, key=lambda m: abs(m[1]))
    tied = tuple(x for _, M, x in moments if math.isclose(abs(M), abs(largest)))
    return PointLoadEffects(reactions, moments, largest, tied[0], tied)
