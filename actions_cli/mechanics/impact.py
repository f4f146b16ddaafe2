"""Impact of a projectile on a target: the paper's Sections 4 and 5.

Pure functions on SI floats or numpy arrays (kg, m, s, N). Each equation carries its
reference and LaTeX through :func:`actions_cli.formula.formula`.

Section 4 (hard projectile): momentum transfer gives the target velocity V (Eq. 4a); the
demand is the hyperbola A·Δ = V² (Eq. 3 in SI); a linear target's capacity line
A = (2π/T)²·Δ meets it at A = 2πV/T, Δ = VT/2π.

Section 5 (generalised model): a soft projectile of period Tm = 2π√(m/k) (Eq. 5) caps the
acceleration where the radial line for Tm meets the hyperbola, A = 2πV/Tm, when T ≤ Tm.
"""

from __future__ import annotations

import numpy as np

from actions_cli.citations import PAPER, Ref, Refs
from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.formula import Branch, Piecewise, formula

TWO_PI = 2.0 * np.pi


@formula(
    ref="Free fall (energy conservation)",
    latex=r"V_o = \sqrt{2 g h}",
    subst=r"\sqrt{2 \times <g> \times <h>}",
    units={"g": "m/s^2", "h": "m"},
    result_unit="m/s",
)
def drop_velocity(h, g=STANDARD_GRAVITY):
    """Impact velocity of an object falling freely from height h."""
    return np.sqrt(2.0 * g * h)


@formula(
    ref=Ref(PAPER, "Eq. (4a)"),
    latex=r"V = \frac{m(1+\nu)V_o}{m+M}",
    subst=r"\frac{<m> \times (1+<nu>) \times <v0>}{<m> + <M>}",
    units={"m": "kg", "nu": "", "v0": "m/s", "M": "kg"},
    result_unit="m/s",
)
def target_velocity(m, nu, v0, M):
    """Velocity of the target just after impact, from conservation of momentum, Eq. (4a)."""
    return m * (1.0 + nu) * v0 / (m + M)


@formula(
    ref=Ref(PAPER, "Eq. (4b)"),
    latex=r"V = \frac{m}{M} V_o",
    subst=r"\frac{<m>}{<M>} \times <v0>",
    units={"m": "kg", "M": "kg", "v0": "m/s"},
    result_unit="m/s",
)
def target_velocity_light_projectile(m, M, v0):
    """Eq. (4b): Eq. (4a) for m ≪ M and no rebound (ν = 0)."""
    return m / M * v0


@formula(
    ref="SDOF natural period",
    latex=r"T = 2\pi\sqrt{M/K}",
    subst=r"2\pi\sqrt{<M> / <K>}",
    units={"M": "kg", "K": "N/m"},
    result_unit="s",
)
def natural_period(M, K):
    """Natural period of a mass M on a spring K."""
    return TWO_PI * np.sqrt(M / K)


@formula(
    ref="SDOF natural period",
    latex=r"K = M\left(\frac{2\pi}{T}\right)^2",
    subst=r"<M> \times \left(\frac{2\pi}{<T>}\right)^2",
    units={"M": "kg", "T": "s"},
    result_unit="N/m",
)
def stiffness_from_period(M, T):
    """Stiffness of a mass M on a spring with natural period T."""
    return M * (TWO_PI / T) ** 2


@formula(
    ref="Capacity backbone, first segment (initial slope)",
    latex=r"K = \frac{F_1}{\Delta_1}",
    subst=r"\frac{<F1>}{<D1>}",
    units={"F1": "N", "D1": "m"},
    result_unit="N/m",
    show={"D1": "mm"},
)
def initial_stiffness(F1, D1):
    """Stiffness of a target given by its backbone alone: the slope of the first segment."""
    return F1 / D1


@formula(
    ref=Ref(PAPER, "Eq. (5)"),
    latex=r"T_m = 2\pi\sqrt{m/k}",
    subst=r"2\pi\sqrt{<m> / <k>}",
    units={"m": "kg", "k": "N/m"},
    result_unit="s",
)
def projectile_period(m, k):
    """Natural period of the projectile on its contact spring, Eq. (5)."""
    return TWO_PI * np.sqrt(m / k)


@formula(
    ref=Ref(PAPER, "Section 4 (Eq. 3 meets the capacity line)"),
    latex=r"A = \frac{2\pi}{T} V",
    subst=r"\frac{2\pi}{<T>} \times <V>",
    units={"T": "s", "V": "m/s"},
    result_unit="m/s^2",
)
def hard_acceleration(V, T):
    """Acceleration where the capacity line A = (2π/T)²Δ meets the hyperbola A·Δ = V²."""
    return TWO_PI / T * V


@formula(
    ref=Ref(PAPER, "Section 4 (capacity line of a linear target, Figure 8a)"),
    latex=r"A = \left(\frac{2\pi}{T}\right)^2 \Delta",
    subst=r"\left(\frac{2\pi}{<T>}\right)^2 \times <displacement>",
    units={"T": "s", "displacement": "m"},
    result_unit="m/s^2",
)
def capacity_acceleration(T, displacement):
    """Acceleration on the capacity line A = (2π/T)²·Δ of a linear oscillator of period T
    (the radial line of the action diagram); with T = Tm, the soft projectile's radial line."""
    return (TWO_PI / T) ** 2 * displacement


@formula(
    ref=Refs(Ref(PAPER, "Section 4"), Ref(PAPER, "Section 5, Eq. (5) for Δ", name="")),
    latex=r"\Delta = V \frac{T}{2\pi}",
    subst=r"<V> \times \frac{<T>}{2\pi}",
    units={"V": "m/s", "T": "s"},
    result_unit="m",
    display="mm",
)
def hard_displacement(V, T):
    """Displacement where the capacity line meets the demand hyperbola (hard projectile)."""
    return V * T / TWO_PI


@formula(
    ref="Newton's second law on the effective mass",
    latex=r"F = M A",
    subst=r"<M> \times <A>",
    units={"M": "kg", "A": "m/s^2"},
    result_unit="N",
    display="kN",
)
def inertia_force(M, A):
    """Force on the target's support: its effective mass times its acceleration."""
    return M * A


@formula(
    ref="Newton's second law on the effective mass",
    latex=r"A = F / M",
    subst=r"\frac{<F>}{<M>}",
    units={"F": "N", "M": "kg"},
    result_unit="m/s^2",
)
def pseudo_acceleration(F, M):
    """The pseudo-acceleration F/M of a design force: the action diagram's ordinate, not the
    target's physical acceleration (which the time history gives)."""
    return F / M


@formula(
    ref="Weight of the projectile (standard gravity)",
    latex=r"W = m g",
    subst=r"<m> \times <g>",
    units={"m": "kg", "g": "m/s^2"},
    result_unit="N",
    display="kN",
)
def projectile_weight(m, g=STANDARD_GRAVITY):
    """Weight of a downward projectile, which acts on it throughout the time history."""
    return m * g


@formula(
    ref="Static deflection of a linear spring",
    latex=r"x_{st} = W / K",
    subst=r"\frac{<W>}{<K>}",
    units={"W": "N", "K": "N/m"},
    result_unit="m",
    display="mm",
)
def static_deflection(W, K):
    """Deflection of the target under the projectile resting on it (from its own static position)."""
    return W / K


@formula(
    ref=Ref(PAPER, "Section 5 (Figure 13: radial line for T_m meets Eq. 3)"),
    latex=r"F_{peak} = M \frac{2\pi}{T_m} V",
    subst=r"<M> \times \frac{2\pi}{<Tm>} \times <V>",
    units={"M": "kg", "Tm": "s", "V": "m/s"},
    result_unit="N",
    display="kN",
)
def peak_force_cap(M, V, Tm):
    """The generalised model's force cap for a soft projectile (T ≤ Tm)."""
    return M * TWO_PI / Tm * V


@formula(
    ref=Ref(PAPER, "Section 5 (flat segment meets the capacity line)"),
    latex=r"\Delta = \frac{F_{peak}/M}{(2\pi/T)^2}",
    subst=r"\frac{<F> / <M>}{(2\pi / <T>)^2}",
    units={"F": "N", "M": "kg", "T": "s"},
    result_unit="m",
    display="mm",
)
def capped_displacement(F, M, T):
    """Displacement of a linear target whose force is capped at F (T ≤ Tm)."""
    return F / M / (TWO_PI / T) ** 2


@formula(
    ref="Kinetic energy of the target after impact",
    latex=r"E = \tfrac{1}{2} M V^2",
    subst=r"\tfrac{1}{2} \times <M> \times (<V>)^2",
    units={"M": "kg", "V": "m/s"},
    result_unit="J",
    display="J",
)
def kinetic_energy(M, V):
    """½MV²: the area of the triangle under the capacity line at the design point (Section 3)."""
    return 0.5 * M * V**2


@formula(
    ref="Strain energy of a linear target (Section 3, Figure 7)",
    latex=r"U = \tfrac{1}{2} F \Delta",
    subst=r"\tfrac{1}{2} \times <F> \times <D>",
    units={"F": "N", "D": "m"},
    result_unit="J",
    display="J",
    show={"D": "mm"},
)
def strain_energy(F, D):
    """½FΔ of a linear target at its peak displacement."""
    return 0.5 * F * D


@formula(
    ref=Ref(PAPER, "Section 5, Figure 13 (hyperbolic segment: the hard-projectile values)"),
    latex=r"F_{gen} = M \frac{2\pi}{T} V",
    subst=r"<M> \times \frac{2\pi}{<T>} \times <V>",
    units={"M": "kg", "T": "s", "V": "m/s"},
    result_unit="N",
    display="kN",
)
def _hyperbola_branch(M, V, T):
    return M * TWO_PI / T * V


generalised_force = Piecewise(
    name="generalised_force",
    ref=Ref(PAPER, "Section 5, Figure 13"),
    branches=(
        Branch(r"T \le T_m", lambda T, Tm, **_: np.asarray(T) <= np.asarray(Tm), peak_force_cap),
        Branch(r"T > T_m", lambda T, Tm, **_: np.asarray(T) > np.asarray(Tm), _hyperbola_branch),
    ),
)
"""The generalised model's force (Section 5, Figure 13): capped at M·2πV/T_m where T ≤ T_m,
else the hard-projectile force M·2πV/T. Tm = 0 (a hard projectile) gives Section 4."""


def generalised_response(V, T, Tm=0.0):
    """Acceleration and displacement demand of the generalised model (Section 5, Figure 13).

    A = F_gen/M (:data:`generalised_force`, i.e. 2πV/max(T, Tm)) and Δ = A/(2π/T)². Tm = 0
    (a hard projectile) gives the Section 4 values A = 2πV/T, Δ = VT/2π. Elementwise on arrays.
    """
    T = np.asarray(T, dtype=float)
    A = np.asarray(generalised_force(M=1.0, V=np.asarray(V, dtype=float), T=T, Tm=np.asarray(Tm, dtype=float)))
    return A, A * (T / TWO_PI) ** 2


def _backbone_arrays(displacements, forces):
    d = np.asarray(displacements, dtype=float)
    f = np.asarray(forces, dtype=float)
    if d.ndim != 1 or d.shape != f.shape or d.size < 2:
        raise ValueError("a capacity curve needs two or more [displacement, force] points")
    if d[0] != 0.0 or f[0] != 0.0:
        raise ValueError("a capacity curve starts at [0, 0]")
    if np.any(np.diff(d) <= 0) or np.any(np.diff(f) < 0):
        raise ValueError("a capacity curve's displacements must increase and forces must not fall")
    return d, f


def _solve_on_segments(d, f, knots, demand, c2, c1, c0):
    """Solve c2·x² + c1·x + c0 = demand on the segment whose knot values bracket `demand`.

    ``knots`` is the monotonic quantity at the curve's points; c2, c1, c0 are per-segment
    coefficients in the local coordinate x = Δ − Δ_i. Returns Δ, NaN beyond the curve's end.
    """
    demand = np.asarray(demand, dtype=float)
    i = np.clip(np.searchsorted(knots, demand, side="left") - 1, 0, d.size - 2)
    a, b, c = c2[i], c1[i], c0[i] - demand
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = np.sqrt(np.maximum(b * b - 4.0 * a * c, 0.0))
        # Stable positive root of a·x² + b·x + c = 0 with a, b ≥ 0 and c ≤ 0 (a = 0 too).
        x = (2.0 * -c) / (b + disc)
    out = d[i] + x
    return np.where(demand > knots[-1], np.nan, out)


def backbone_demand_intersection(displacements, forces, M, V):
    """Where a force–displacement backbone meets the demand hyperbola A·Δ = V² (Figure 8b).

    The paper's linearisation: find Δ with F(Δ)·Δ = M·V² (the secant line through the point
    meets Eq. 3). ``displacements`` [m] and ``forces`` [N] are the backbone's points from
    [0, 0], piecewise linear. Returns (Δ, F(Δ)); NaN where the demand lies beyond the last
    point. Vectorised over V.
    """
    d, f = _backbone_arrays(displacements, forces)
    s = np.diff(f) / np.diff(d)
    # On segment i, F = f_i + s·x with x = Δ − d_i:  F·Δ = s x² + (f_i + s d_i) x + f_i d_i
    knots = f * d
    delta = _solve_on_segments(d, f, knots, M * np.asarray(V, float) ** 2, s, f[:-1] + s * d[:-1], f[:-1] * d[:-1])
    return delta, np.interp(delta, d, f, right=np.nan)


def backbone_energy_displacement(displacements, forces, M, V):
    """Displacement at which the area under the backbone equals ½MV² (energy balance).

    On segment i the area is W_i + f_i·x + ½·s·x². Returns Δ; NaN where the kinetic energy
    exceeds the area under the whole curve. Vectorised over V.
    """
    d, f = _backbone_arrays(displacements, forces)
    s = np.diff(f) / np.diff(d)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(d))])
    return _solve_on_segments(d, f, work, 0.5 * M * np.asarray(V, float) ** 2, 0.5 * s, f[:-1], work[:-1])
