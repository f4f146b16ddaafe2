"""The fundamental mode of a prismatic Euler–Bernoulli member with distributed, added and
lumped masses, and the member's effective mass and stiffness at the impact point in that mode.

Pure functions on SI floats (numpy, no I/O, no pint).

Method: Rayleigh–Ritz with cubic Hermite beam elements (the finite-element method of
Przemieniecki, *Theory of Matrix Structural Analysis*, 1968: the beam element stiffness
matrix and its consistent mass matrix), with nodes at the supports, the impact point and every
lumped mass, and about :data:`ELEMENTS` elements in all. The fundamental frequency of such a
model converges as h⁴ (h the element length): with 120 elements its error is below 10⁻⁸ of
the exact (transcendental) value, so the result is numerically exact for design.

Modal idealisation at the impact point a (Unified model, Section 6: "the effective modal mass
of the fundamental mode"): with φ the first mode,

    M = (∫ μ φ² dx + Σ mᵢ φ(xᵢ)²) / φ(a)²,    K = ω₁² M,

so that the single-degree-of-freedom system (M, K) has the first-mode period and the
kinetic energy of the mode for the velocity of the impact point. Lumped masses are point
masses (their rotary inertia is neglected); a mass on a support does not move.

Supports (x from the first support): ``cantilever`` fixed at x = 0, free at L; ``propped``
fixed at 0, pinned at L; ``fixed-fixed``; ``pinned-pinned`` (simply supported).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from actions_cli.citations import Cite, PAPER, Ref
from actions_cli.formula import formula
from actions_cli.mechanics.members import SUPPORTS, check_impact_height

ELEMENTS = 120
"""Number of beam elements (about; at least 2 between consecutive nodes of interest)."""

HIGHER_MODE_MASS_DIFFERENCE = 0.20
"""Rayleigh and modal effective masses differing by more than this fraction (of the modal
mass): the response is not well described by one shape, higher modes matter (Section 6)."""

NODE_FRACTION = 0.2
"""Impact point 'near a node of the first mode': the mode moves there less than this
fraction of its largest amplitude."""

# Degrees of freedom held at each end: (deflection, rotation) at x = 0 and at x = L.
_HELD = {
    "cantilever": ((True, True), (False, False)),
    "propped": ((True, True), (True, False)),
    "fixed-fixed": ((True, True), (True, True)),
    "pinned-pinned": ((True, False), (True, False)),
}


@dataclass(frozen=True)
class FundamentalMode:
    """The first mode of a member and its modal idealisation at the impact point.

    ``omega`` ω₁ (rad/s); ``x`` node positions (m) and ``shape`` φ at the nodes, normalised to
    φ(a) = 1; ``mass`` the modal effective mass at a (kg) and ``stiffness`` K = ω₁² M (N/m);
    ``impact_fraction`` |φ(a)| / max|φ| (1 where the mode moves most).
    """

    omega: float
    x: np.ndarray
    shape: np.ndarray
    mass: float
    stiffness: float
    impact_fraction: float

    @property
    def period(self) -> float:
        return 2.0 * np.pi / self.omega

    @property
    def generalised_mass(self) -> float:
        """∫ μ φ² dx + Σ mᵢ φ(xᵢ)² (kg) with φ normalised to its largest amplitude, max|φ| = 1;
        with ``impact_fraction`` φ(a), :func:`modal_effective_mass` gives ``mass``."""
        return self.mass * self.impact_fraction**2


SHORTEST_ELEMENT = 0.1
"""Shortest element, as a fraction of the mesh's regular length L/n: points of interest
closer together (an impact point 0.1 mm from a cantilever's free end) share a node, since an
element much shorter than its neighbours leaves the stiffness matrix too ill-conditioned to
factor (and its eigenvalue inaccurate well before that). A point that is not a node is taken
inside its element by the element's Hermite shape functions (:func:`_at`): no approximation
beyond the mesh's."""


def _mesh(L: float, points, n: int) -> np.ndarray:
    """Node positions on [0, L] including ``points``, about n elements, at least 2 per interval;
    points within :data:`SHORTEST_ELEMENT` of an element length of the previous node (or of an
    end) are not nodes of their own."""
    raw = np.unique(np.clip(np.concatenate([[0.0, L], np.asarray(points, dtype=float)]), 0.0, L))
    tol = SHORTEST_ELEMENT * L / n
    keep = [raw[0]]
    for x in raw[1:-1]:
        if x - keep[-1] > tol and L - x > tol:
            keep.append(x)
    keep.append(L)
    breaks = np.asarray(keep)
    nodes = [breaks[:1]]
    for lo, hi in itertools.pairwise(breaks):
        k = max(2, int(np.ceil(n * (hi - lo) / L)))
        nodes.append(np.linspace(lo, hi, k + 1)[1:])
    return np.concatenate(nodes)


def _at(xi: np.ndarray, x: float) -> tuple[slice, np.ndarray]:
    """The degrees of freedom and weights that give the deflection at ``x``: a node's own
    deflection where ``x`` is (within 1e-9 of) a node, else the Hermite shape functions of the
    element holding ``x`` (deflection and rotation at both its ends)."""
    node = int(np.argmin(np.abs(xi - x)))
    if abs(xi[node] - x) <= 1e-9:
        return slice(2 * node, 2 * node + 1), np.ones(1)
    e = min(int(np.searchsorted(xi, x)) - 1, len(xi) - 2)
    h = xi[e + 1] - xi[e]
    s = (x - xi[e]) / h
    weights = np.array([1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3, h * (s**3 - s**2)])
    return slice(2 * e, 2 * e + 4), weights


def _element_matrices(h: float) -> tuple[np.ndarray, np.ndarray]:
    """Stiffness (EI = 1) and consistent mass (μ = 1) matrices of a Hermite beam element of length h."""
    k = (
        np.array(
            [
                [12.0, 6 * h, -12.0, 6 * h],
                [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                [-12.0, -6 * h, 12.0, -6 * h],
                [6 * h, 2 * h * h, -6 * h, 4 * h * h],
            ]
        )
        / h**3
    )
    m = (
        h
        / 420.0
        * np.array(
            [
                [156.0, 22 * h, 54.0, -13 * h],
                [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                [54.0, 13 * h, 156.0, -22 * h],
                [-13 * h, -3 * h * h, -22 * h, 4 * h * h],
            ]
        )
    )
    return k, m


def fundamental_mode(support: str, EI: float, mu: float, L: float, a: float, lumped=(), elements: int = ELEMENTS):
    """The first mode of the member and its modal mass and stiffness at the impact point a.

    ``EI`` in N·m², ``mu`` the mass per length (kg/m, own plus added, > 0), ``L`` and ``a`` in
    m, ``lumped`` pairs (xᵢ, mᵢ) in m and kg with 0 ≤ xᵢ ≤ L. Returns :class:`FundamentalMode`.
    """
    check_impact_height(support, L, a)
    if not (EI > 0 and mu > 0):
        raise ValueError("EI and the mass per length must be positive")
    lumped = [(float(x), float(m)) for x, m in lumped]
    if any(not 0.0 <= x <= L for x, _ in lumped) or any(m < 0 for _, m in lumped):
        raise ValueError(f"lumped masses must lie on the member (0 <= x <= L = {L:g} m) and not be negative")
    # Non-dimensional model: x/L, EI = 1, μ = 1; ω² = λ EI / (μ L⁴), masses in units of μL.
    xi = _mesh(1.0, [a / L] + [x / L for x, _ in lumped], elements)
    ndof = 2 * len(xi)
    K = np.zeros((ndof, ndof))
    M = np.zeros((ndof, ndof))
    for e, h in enumerate(np.diff(xi)):
        k, m = _element_matrices(h)
        idx = slice(2 * e, 2 * e + 4)
        K[idx, idx] += k
        M[idx, idx] += m
    for x, m in lumped:  # a point mass: m N(x)ᵀ N(x), N the weights of the deflection at x
        idx, weights = _at(xi, x / L)
        M[idx, idx] += m / (mu * L) * np.outer(weights, weights)
    (w0, r0), (wL, rL) = _HELD[support]
    last = 2 * (len(xi) - 1)
    held = [d for d, h in ((0, w0), (1, r0), (last, wL), (last + 1, rL)) if h]
    free = np.setdiff1d(np.arange(ndof), held)
    Kf, Mf = K[np.ix_(free, free)], M[np.ix_(free, free)]
    # The largest eigenvalue 1/λ of M φ = (1/λ) K φ is computed to full relative precision,
    # unlike the smallest of K φ = λ M φ (whose error is about ε·λ_max, large for a fine mesh).
    C = np.linalg.cholesky(Kf)
    B = np.linalg.solve(C, np.linalg.solve(C, Mf).T)  # C⁻¹ M C⁻ᵀ (symmetric)
    values, vectors = np.linalg.eigh((B + B.T) / 2.0)
    y = np.linalg.solve(C.T, vectors[:, -1])
    phi = np.zeros(ndof)
    phi[free] = y / np.sqrt(y @ Mf @ y)  # normalised: φᵀ M φ = 1 (units of μL)
    lam = 1.0 / values[-1]
    w = phi[0::2]
    idx, weights = _at(xi, a / L)
    w_a = float(phi[idx] @ weights)
    if not abs(w_a) > 1e-12 * np.max(np.abs(w)):
        raise ValueError(f"the impact point a = {a:g} m does not move in the first mode (at a support)")
    omega = float(np.sqrt(lam * EI / (mu * L**4)))
    mass = float(mu * L / w_a**2)
    return FundamentalMode(
        omega=omega,
        x=xi * L,
        shape=w / w_a,
        mass=mass,
        stiffness=omega**2 * mass,
        impact_fraction=float(abs(w_a) / np.max(np.abs(w))),
    )


@formula(
    ref=Cite(
        "Effective modal mass of the fundamental mode, normalised at the impact point (", Ref(PAPER, "Section 6"), ")"
    ),
    latex=r"M_1 = \frac{\int_0^L \mu\,\phi_1^2\,dx + \sum_i m_i\,\phi_1(x_i)^2}{\phi_1(a)^2}",
    subst=r"\frac{<m_gen>}{(<phi_a>)^2}",
    units={"m_gen": "kg", "phi_a": ""},
    result_unit="kg",
)
def modal_effective_mass(m_gen, phi_a):
    """M₁ = (generalised mass of the mode) / φ(a)²."""
    return m_gen / phi_a**2


@formula(
    ref="Stiffness of the modal idealisation (first-mode period preserved)",
    latex=r"K_1 = \omega_1^2\,M_1",
    subst=r"(<omega>)^2 \cdot <M>",
    units={"omega": "rad/s", "M": "kg"},
    result_unit="N/m",
    display="kN/m",
)
def modal_stiffness(omega, M):
    """K₁ = ω₁² M₁."""
    return omega**2 * M


def higher_mode_reasons(rayleigh_mass: float, modal_mass: float, impact_fraction: float) -> list[str]:
    """Why one mode may not represent the impact (empty when it does), by this module's rules:
    the Rayleigh and modal effective masses differ by more than
    :data:`HIGHER_MODE_MASS_DIFFERENCE` of the modal mass, or the impact point is near a node
    of the first mode (it moves less than :data:`NODE_FRACTION` of the mode's largest
    amplitude)."""
    reasons = []
    difference = abs(rayleigh_mass - modal_mass) / modal_mass
    if difference > HIGHER_MODE_MASS_DIFFERENCE:
        reasons.append(
            f"the Rayleigh and modal effective masses differ by {difference:.0%} "
            f"(more than {HIGHER_MODE_MASS_DIFFERENCE:.0%})"
        )
    if impact_fraction < NODE_FRACTION:
        reasons.append(
            f"the impact point is near a node of the first mode (it moves {impact_fraction:.0%} of the mode's "
            f"largest amplitude, less than {NODE_FRACTION:.0%})"
        )
    return reasons


__all__ = ["SUPPORTS", "FundamentalMode", "fundamental_mode", "higher_mode_reasons"]
