"""Acceleration–velocity–displacement (A–V–D) response spectrum model (unified model, Sec. 2).

Pure functions on SI floats or numpy arrays: no I/O, no pint. Every quantity is in SI:

* periods T in s;
* spectral accelerations RSA, Amax and the coefficient C1 in m/s²; C2 in m/s (g·s on a
  sheet) and C3 in m (g·s²); a formula's ``display="g0"`` (or ``show``) makes the sheet show
  an acceleration in g, the only place g is a unit;
* spectral velocities RSV, Vmax in m/s; spectral displacements RSD, Dmax in m.

Standard gravity is :data:`actions_cli.constants.STANDARD_GRAVITY` (9.80665 m/s²); the paper
rounds it to 9.81, so its printed numbers can differ in the third or fourth significant figure.

The ``latex`` and ``subst`` templates of the formulas are quantity equations: substituting
each argument *with its unit* (an acceleration shown as "0.235 g") gives the result; the
symbol g stands for standard gravity.

Two tri-linear constructs give the coefficients of Eq. (1a)–(1c):

* ``as1170_4.standard_spectrum``: exactly the branches of AS 1170.4–2007 Table 6.4 scaled by
  kpZ (no short-period ramp: the plateau runs down to T = 0), composed in the provisions layer
  from the formulas here;
* :func:`paper_spectrum`: the paper's construct Amax = 3·Z·Fa, Vmax = 1.8·(750·Z)·Fv mm/s,
  Dmax = Vmax·T2/(2π), T2 = 1.5 s (its Table 1).

A construct evaluates its formulas through a ``step(key, formula, **si_arguments)`` callable
(:func:`evaluate` by default); a calculation sheet passes one that records each step, so the
spectrum is computed once, step by step, and the sheet shows the very values it returns.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from actions_cli.citations import AS1170_4, PAPER, Ref, Refs
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.formula import Branch, Formula, Piecewise, formula

#: Standard gravity (m/s²): an alias of :data:`actions_cli.constants.STANDARD_GRAVITY`.
G = STANDARD_GRAVITY
#: Standard gravity as the LaTeX of a quantity, for templates that write its value.
G_LATEX = rf"{STANDARD_GRAVITY:g}\ \mathrm{{m/s^2}}"

_2PI = 2.0 * math.pi

#: The paper's peak ground velocity on rock per unit Z (m/s): PGV = 750·Z mm/s (Sec. 2 (ii)).
PAPER_PGV_PER_Z = 0.750


def _out(x):
    """A 0-d array as a float; other arrays unchanged."""
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


# ---------------------------------------------------------------------------------------
# Eq. (2a)–(2c): conversions at a period T (T > 0)
# ---------------------------------------------------------------------------------------


@formula(
    ref=Ref(PAPER, "Eq. (2a)"),
    latex=r"RSA = \frac{2\pi}{T}\,RSV",
    subst=r"\frac{2\pi}{<period>} \times <rsv>",
    units={"rsv": "m/s", "period": "s"},
    result_unit="m/s^2",
    display="g0",
)
def rsa_from_rsv(rsv, period):
    """Spectral acceleration (m/s²) from spectral velocity (m/s) at period T (s)."""
    return _2PI / period * rsv


@formula(
    ref=Ref(PAPER, "Eq. (2a)"),
    latex=r"RSV = \frac{T}{2\pi}\,RSA",
    subst=r"\frac{<period>}{2\pi} \times <rsa>",
    units={"rsa": "m/s^2", "period": "s"},
    result_unit="m/s",
    show={"rsa": "g0"},
)
def rsv_from_rsa(rsa, period):
    """Spectral velocity (m/s) from spectral acceleration (m/s²) at T (s)."""
    return period / _2PI * rsa


@formula(
    ref=Ref(PAPER, "Eq. (2b)"),
    latex=r"RSV = \frac{2\pi}{T}\,RSD",
    subst=r"\frac{2\pi}{<period>} \times <rsd>",
    units={"rsd": "m", "period": "s"},
    result_unit="m/s",
)
def rsv_from_rsd(rsd, period):
    """Spectral velocity (m/s) from spectral displacement (m) at T (s)."""
    return _2PI / period * rsd


@formula(
    ref=Ref(PAPER, "Eq. (2b)"),
    latex=r"RSD = \frac{T}{2\pi}\,RSV",
    subst=r"\frac{<period>}{2\pi} \times <rsv>",
    units={"rsv": "m/s", "period": "s"},
    result_unit="m",
)
def rsd_from_rsv(rsv, period):
    """Spectral displacement (m) from spectral velocity (m/s) at T (s)."""
    return period / _2PI * rsv


@formula(
    ref=Ref(PAPER, "Eq. (2c)"),
    latex=r"RSA = \left(\frac{2\pi}{T}\right)^2 RSD",
    subst=r"\left(\frac{2\pi}{<period>}\right)^2 \times <rsd>",
    units={"rsd": "m", "period": "s"},
    result_unit="m/s^2",
    display="g0",
)
def rsa_from_rsd(rsd, period):
    """Spectral acceleration (m/s²) from spectral displacement (m) at T (s)."""
    return (_2PI / period) ** 2 * rsd


@formula(
    ref=Ref(PAPER, "Eq. (2c)"),
    latex=r"RSD = \left(\frac{T}{2\pi}\right)^2 RSA",
    subst=r"\left(\frac{<period>}{2\pi}\right)^2 \times <rsa>",
    units={"rsa": "m/s^2", "period": "s"},
    result_unit="m",
    show={"rsa": "g0"},
)
def rsd_from_rsa(rsa, period):
    """Spectral displacement (m) from spectral acceleration (m/s²) at T (s)."""
    return (period / _2PI) ** 2 * rsa


# ---------------------------------------------------------------------------------------
# Eq. (3): demand hyperbola (constant-velocity segment of the action diagram)
# ---------------------------------------------------------------------------------------


@formula(
    ref=Ref(PAPER, "Eq. (3)"),
    latex=r"RSA = \frac{V_{max}^2}{RSD}",
    subst=r"\frac{<vmax>^2}{<rsd>}",
    units={"vmax": "m/s", "rsd": "m"},
    result_unit="m/s^2",
    display="g0",
)
def demand_hyperbola_rsa(vmax, rsd):
    """Spectral acceleration (m/s²) on the demand hyperbola at displacement RSD (m)."""
    return hyperbola_acceleration(vmax, rsd)


@formula(
    ref=Ref(PAPER, "Eq. (3) in SI form (A·Δ = V²)"),
    latex=r"A = \frac{V^2}{\Delta}",
    subst=r"\frac{<velocity>^2}{<displacement>}",
    units={"velocity": "m/s", "displacement": "m"},
    result_unit="m/s^2",
)
def hyperbola_acceleration(velocity, displacement):
    """Acceleration (m/s²) on the hyperbola A·Δ = V² at displacement Δ (m)."""
    return velocity**2 / displacement


@formula(
    ref=Ref(PAPER, "Eq. (3) in SI form (A·Δ = V²)"),
    latex=r"\Delta = \frac{V^2}{A}",
    subst=r"\frac{<velocity>^2}{<acceleration>}",
    units={"velocity": "m/s", "acceleration": "m/s^2"},
    result_unit="m",
    display="mm",
)
def hyperbola_displacement(velocity, acceleration):
    """Displacement (m) on the hyperbola A·Δ = V² at acceleration A (m/s²)."""
    return velocity**2 / acceleration


# ---------------------------------------------------------------------------------------
# A–V–D parameters and Eq. (1a)–(1c) coefficients
# ---------------------------------------------------------------------------------------


@formula(
    ref=Refs(Ref(AS1170_4, "Table 6.4 (plateau)"), Ref(PAPER, "Sec. 2")),
    latex=r"A_{max} = k_pZ\,C_{h,max}\,g",
    subst=r"<kpz> \times <cap> \times g",
    units={"kpz": "", "cap": "", "g": "m/s^2"},
    result_unit="m/s^2",
    display="g0",
)
def standard_max_acceleration(kpz, cap, g=G):
    """Amax (m/s²) of the Table 6.4 spectrum: kpZ times the plateau value ``cap``, times g."""
    return kpz * cap * g


@formula(
    ref=Refs(Ref(AS1170_4, "Table 6.4 (c2/T branch)"), Ref(PAPER, "Eq. (2a)")),
    latex=r"V_{max} = \frac{k_pZ\,c_2\,g}{2\pi}",
    subst=rf"\frac{{<kpz> \times <c2> \times {G_LATEX}}}{{2\pi}}",
    units={"kpz": "", "c2": "s", "g": "m/s^2"},
    result_unit="m/s",
    display="mm/s",
)
def standard_max_velocity(kpz, c2, g=G):
    """Vmax (m/s) of the Table 6.4 spectrum from the coefficient c2 (s) of its 1/T branch."""
    return kpz * c2 * g / _2PI


@formula(
    ref=Refs(Ref(AS1170_4, "Table 6.4 (c3/T² branch)"), Ref(PAPER, "Eq. (2c)")),
    latex=r"D_{max} = \frac{k_pZ\,c_3\,g}{4\pi^2}",
    subst=rf"\frac{{<kpz> \times <c3> \times {G_LATEX}}}{{4\pi^2}}",
    units={"kpz": "", "c3": "s^2", "g": "m/s^2"},
    result_unit="m",
    display="mm",
)
def standard_max_displacement(kpz, c3, g=G):
    """Dmax (m) of the Table 6.4 spectrum from the coefficient c3 (s²) of its 1/T² branch."""
    return kpz * c3 * g / _2PI**2


@formula(
    ref=Ref(PAPER, "Sec. 2 (i)"),
    latex=r"A_{max} = 3\,Z\,F_a\,g",
    subst=r"3 \times <z> \times <fa> \times g",
    units={"z": "", "fa": "", "g": "m/s^2"},
    result_unit="m/s^2",
    display="g0",
)
def paper_max_acceleration(z, fa, g=G):
    """The paper's Amax (m/s²) = 3·Z·Fa·g; pass kp·Z as ``z`` for P other than 1/500."""
    return 3.0 * z * fa * g


@formula(
    ref=Ref(PAPER, "Sec. 2 (ii)"),
    latex=r"V_{max} = 1.8\,(750\,Z\ \mathrm{mm/s})\,F_v",
    subst=r"1.8 \times 750 \times <z> \times <fv>\ \mathrm{mm/s}",
    units={"z": "", "fv": "", "pgv_per_z": "m/s"},
    result_unit="m/s",
    display="mm/s",
)
def paper_max_velocity(z, fv, pgv_per_z=PAPER_PGV_PER_Z):
    """The paper's Vmax (m/s) = 1.8 × PGV(rock) × Fv with PGV = 750·Z mm/s (``pgv_per_z``)."""
    return 1.8 * (pgv_per_z * z) * fv


@formula(
    ref=Ref(PAPER, "Sec. 2 (iii)"),
    latex=r"D_{max} = V_{max}\,\frac{T_2}{2\pi}",
    subst=r"<vmax> \times \frac{<t2>}{2\pi}",
    units={"vmax": "m/s", "t2": "s"},
    result_unit="m",
    display="mm",
)
def paper_max_displacement(vmax, t2):
    """The paper's Dmax (m) = Vmax·T2/(2π)."""
    return vmax * t2 / _2PI


@formula(
    ref=Ref(PAPER, "Eq. (2a) at the first corner period"),
    latex=r"T_1 = \frac{2\pi\,V_{max}}{A_{max}}",
    subst=r"\frac{2\pi \times <vmax>}{<amax>}",
    units={"vmax": "m/s", "amax": "m/s^2"},
    result_unit="s",
    show={"amax": "g0"},
)
def corner_period_1(vmax, amax):
    """First corner period T1 (s) where the plateau Amax (m/s²) meets Vmax (m/s)."""
    return _2PI * vmax / amax


@formula(
    ref=Ref(PAPER, "Eq. (1b)"),
    latex=r"C_2 = C_1\,T_1",
    subst=r"<c1> \times <t1>",
    units={"c1": "m/s^2", "t1": "s"},
    result_unit="m/s",
    display="g0*s",
    show={"c1": "g0"},
)
def coefficient_c2(c1, t1):
    """Coefficient C2 (m/s; g·s on a sheet) of Eq. (1b): continuity of C1 and C2/T at T1."""
    return c1 * t1


@formula(
    ref=Ref(PAPER, "Eq. (1c)"),
    latex=r"C_3 = C_2\,T_2",
    subst=r"<c2> \times <t2>",
    units={"c2": "m/s", "t2": "s"},
    result_unit="m",
    display="g0*s^2",
    show={"c2": "g0*s"},
)
def coefficient_c3(c2, t2):
    """Coefficient C3 (m; g·s² on a sheet) of Eq. (1c): continuity of C2/T and C3/T² at T2."""
    return c2 * t2


@formula(
    ref=Refs(Ref(AS1170_4, "Table 6.4 (c3/T² branch)"), Ref(PAPER, "Eq. (1c)")),
    latex=r"C_3 = k_pZ\,c_3\,g",
    subst=r"<kpz> \times <c3> \times g",
    units={"kpz": "", "c3": "s^2", "g": "m/s^2"},
    result_unit="m",
    display="g0*s^2",
)
def standard_coefficient_c3(kpz, c3, g=G):
    """C3 (m; g·s² on a sheet) of the Table 6.4 spectrum: kpZ·c3·g, c3 of its 1/T² branch.

    Equal to C2·T2 for classes Ae, Be, De, Ee; for Ce the table prints c3 = 1.874 where
    1.25 × 1.5 = 1.875, and the table value is kept so that the spectrum is exactly Table
    6.4 and RSD on the displacement branch equals Dmax.
    """
    return kpz * c3 * g


# ---------------------------------------------------------------------------------------
# Eq. (1a)–(1c): the tri-linear spectrum
# ---------------------------------------------------------------------------------------


@formula(
    ref=Ref(PAPER, "Eq. (1a)"),
    latex=r"RSA = C_1",
    subst=r"<c1>",
    units={"c1": "m/s^2"},
    result_unit="m/s^2",
    display="g0",
    show={"c1": "g0"},
)
def trilinear_plateau(c1):
    """RSA = C1 (m/s²) on the acceleration-controlled segment."""
    return c1


@formula(
    ref=Ref(PAPER, "Eq. (1b)"),
    latex=r"RSA = \frac{C_2}{T}",
    subst=r"\frac{<c2>}{<period>}",
    units={"c2": "m/s", "period": "s"},
    result_unit="m/s^2",
    display="g0",
    show={"c2": "g0*s"},
)
def trilinear_velocity(c2, period):
    """RSA = C2/T (m/s²) on the velocity-controlled segment."""
    return c2 / period


@formula(
    ref=Ref(PAPER, "Eq. (1c)"),
    latex=r"RSA = \frac{C_3}{T^2}",
    subst=r"\frac{<c3>}{<period>^2}",
    units={"c3": "m", "period": "s"},
    result_unit="m/s^2",
    display="g0",
    show={"c3": "g0*s^2"},
)
def trilinear_displacement(c3, period):
    """RSA = C3/T² (m/s²) on the displacement-controlled segment."""
    return c3 / period**2


#: Eq. (1a)–(1c) as a piecewise formula of (period, c1, c2, c3, t1, t2): T = T1 belongs to
#: Eq. (1a), T = T2 to Eq. (1b).
TRILINEAR_RSA = Piecewise(
    name="RSA(T)",
    ref=Ref(PAPER, "Eq. (1a)–(1c)"),
    branches=(
        Branch(r"T \le T_1", lambda period, t1, **_: np.asarray(period) <= t1, trilinear_plateau),
        Branch(r"T_1 < T \le T_2", lambda period, t2, **_: np.asarray(period) <= t2, trilinear_velocity),
        Branch(r"T > T_2", lambda period, t2, **_: np.asarray(period) > t2, trilinear_displacement),
    ),
)

#: Which segment controls on each branch of :data:`TRILINEAR_RSA`.
_REGIONS = {trilinear_plateau.name: "acceleration", trilinear_velocity.name: "velocity"}


def trilinear_rsa(period, c1, c2, c3, t1, t2):
    """Spectral acceleration (m/s²) of the tri-linear model, vectorised over ``period`` (s).

    Unified model, Eq. (1a) RSA = C1 for T ≤ T1; Eq. (1b) C2/T for T1 < T ≤ T2;
    Eq. (1c) C3/T² for T > T2 (:data:`TRILINEAR_RSA`). C1 in m/s², C2 in m/s, C3 in m,
    T1 ≤ T2 in s. Periods must be finite and ≥ 0 (ValueError otherwise).
    """
    t = np.asarray(period, dtype=float)
    if not np.all((t >= 0.0) & np.isfinite(t)):
        raise ValueError("Unified model, Eq. (1a)-(1c): periods must be finite and >= 0 s")
    if not t1 <= t2:
        raise ValueError(f"corner periods must satisfy T1 <= T2, got T1 = {t1} s, T2 = {t2} s")
    return TRILINEAR_RSA(period=t, c1=c1, c2=c2, c3=c3, t1=t1, t2=t2)


def trilinear_rsv(period, c1, c2, c3, t1, t2):
    """Spectral velocity (m/s) of the tri-linear model: Eq. (1a)–(1c) with Eq. (2a)."""
    t = np.asarray(period, dtype=float)
    return _out(rsv_from_rsa(np.asarray(trilinear_rsa(t, c1, c2, c3, t1, t2)), t))


def trilinear_rsd(period, c1, c2, c3, t1, t2):
    """Spectral displacement (m) of the tri-linear model: Eq. (1a)–(1c) with Eq. (2c)."""
    t = np.asarray(period, dtype=float)
    return _out(rsd_from_rsa(np.asarray(trilinear_rsa(t, c1, c2, c3, t1, t2)), t))


def trilinear_region(period: float, t1: float, t2: float) -> str:
    """Which segment controls at a scalar period: "acceleration" (T ≤ T1, Eq. 1a),
    "velocity" (T1 < T ≤ T2, Eq. 1b) or "displacement" (T > T2, Eq. 1c)."""
    branch = TRILINEAR_RSA.choose(period=period, t1=t1, t2=t2)
    return _REGIONS.get(branch.formula.name, "displacement")


@dataclass(frozen=True)
class TrilinearSpectrum:
    """A–V–D parameters of a tri-linear spectrum and its Eq. (1a)–(1c) coefficients.

    ``model`` is "as1170.4" (Table 6.4 branches) or "trilinear" (the paper's construct), so
    a sheet can say which one it used. SI throughout: amax and c1 in m/s², c2 in m/s, c3 in m,
    vmax in m/s, dmax in m, t1 and t2 in s.
    """

    model: str
    amax: float
    vmax: float
    dmax: float
    t1: float
    t2: float
    c1: float
    c2: float
    c3: float

    def rsa(self, period):
        """Spectral acceleration (m/s²) at ``period`` (s), vectorised."""
        return trilinear_rsa(period, self.c1, self.c2, self.c3, self.t1, self.t2)

    def rsv(self, period):
        """Spectral velocity (m/s) at ``period`` (s), vectorised."""
        return trilinear_rsv(period, self.c1, self.c2, self.c3, self.t1, self.t2)

    def rsd(self, period):
        """Spectral displacement (m) at ``period`` (s), vectorised."""
        return trilinear_rsd(period, self.c1, self.c2, self.c3, self.t1, self.t2)


#: A step of a composite construct: ``step(key, formula, **si_arguments) -> SI value``; ``key``
#: names the value computed (a :class:`TrilinearSpectrum` field).
Step = Callable[..., Any]


def evaluate(key: str, f: Callable[..., Any], **kwargs: Any) -> Any:
    """The default step of a construct: evaluate formula ``f`` (nothing recorded)."""
    return f(**kwargs)


@dataclass(frozen=True)
class TracedStep:
    """One value a construct computed: its key, the formula, its SI arguments and the value."""

    key: str
    formula: Callable[..., Any]
    arguments: dict[str, Any]
    value: float


class Trace:
    """A construct's ``step`` that evaluates each formula once and keeps what it did, in order,
    so that a sheet can lay the steps out afterwards without computing them again."""

    def __init__(self) -> None:
        self.steps: list[TracedStep] = []

    def __call__(self, key: str, f: Callable[..., Any], **kwargs: Any) -> Any:
        value = f(**kwargs)
        self.steps.append(TracedStep(key, f, dict(kwargs), float(value)))
        return value


#: The paper's site factors (Sec. 2): class → (Fa, Fv). Its "D" (Fv = 3.5) matches the
#: velocity branch of AS 1170.4 class Ee (3.08/0.88 = 3.5), not De (1.98/0.88 = 2.25).
PAPER_SITE_FACTORS: dict[str, tuple[float, float]] = {"B": (1.0, 1.0), "D": (1.25, 3.5)}

#: Second corner period of the paper's construct (s), all subsoil classes in Australia.
PAPER_T2 = 1.5


def paper_spectrum(z: float, fa: float, fv: float, t2: float = PAPER_T2, step: Step = evaluate) -> TrilinearSpectrum:
    """The paper's tri-linear construct (Unified model, Sec. 2; model "trilinear").

    Amax = 3·Z·Fa·g; Vmax = 1.8·(750·Z)·Fv mm/s; Dmax = Vmax·T2/(2π); T1 = 2π·Vmax/Amax;
    C1 = Amax, C2 = C1·T1, C3 = C2·T2. With Z = 0.08 it reproduces the paper's Table 1.
    Each value is computed by ``step`` (see the module docstring), in this order: amax,
    vmax, dmax, t1, c2, c3.
    ``z`` is the paper's Z (P = 1/500); pass kp·Z for other probabilities. Raises
    ValueError when the inputs are not positive or give T1 > T2 (Fv/Fa above about 5.2).
    """
    if not (z > 0 and fa > 0 and fv > 0 and t2 > 0):
        raise ValueError("Z, Fa, Fv and T2 must be > 0")
    amax = step("amax", paper_max_acceleration, z=z, fa=fa)
    vmax = step("vmax", paper_max_velocity, z=z, fv=fv)
    dmax = step("dmax", paper_max_displacement, vmax=vmax, t2=t2)
    t1 = step("t1", corner_period_1, vmax=vmax, amax=amax)
    if t1 > t2:
        raise ValueError(
            f"Unified model, Sec. 2: T1 = {t1:.3f} s exceeds T2 = {t2:g} s (Fv/Fa = {fv / fa:g} "
            "is too large for a tri-linear spectrum)"
        )
    c2 = step("c2", coefficient_c2, c1=amax, t1=t1)
    c3 = step("c3", coefficient_c3, c2=c2, t2=t2)
    return TrilinearSpectrum("trilinear", amax, vmax, dmax, t1, t2, amax, c2, c3)


@formula(
    ref="Seismic weight as mass (W = M g)",
    latex=r"M = \frac{W_t}{g}",
    subst=rf"\frac{{<wt>}}{{{G_LATEX}}}",
    units={"wt": "N", "g": "m/s^2"},
    result_unit="kg",
    display="t",
)
def mass_from_weight(wt, g=STANDARD_GRAVITY):
    """Effective mass (kg) of a structure of seismic weight Wt (N), g standard gravity."""
    return wt / g


# --- the corner periods' symbols on a sheet that also shows a structure's period T_1 ---------

#: The corner periods written T_c1 and T_c2 (the paper's T1 and T2), so that T_1 is only the
#: structure's fundamental period (the seismic codes' notation).
CORNER_SYMBOLS = {"T_1": "T_{c1}", "T_2": "T_{c2}"}
_CORNER = re.compile(r"T_([12])(?![0-9])")


def with_corner_symbols(f: Formula) -> Formula:
    """A unified-model formula whose T_1, T_2 are the corner periods, written T_{c1}, T_{c2}."""
    latex = _CORNER.sub(lambda m: CORNER_SYMBOLS[m.group(0)], f.latex)
    if latex == f.latex:  # pragma: no cover - guards against renaming a formula without corners
        raise ValueError(f"{f.name}: no corner period T_1 or T_2 in {f.latex!r}")
    return dataclasses.replace(f, latex=latex)


def piecewise_with_corner_symbols(p: Piecewise) -> Piecewise:
    """A unified-model piecewise formula whose conditions name the corner periods T_{c1}, T_{c2}."""
    branches = tuple(
        dataclasses.replace(b, when=_CORNER.sub(lambda m: CORNER_SYMBOLS[m.group(0)], b.when)) for b in p.branches
    )
    return dataclasses.replace(p, branches=branches)
