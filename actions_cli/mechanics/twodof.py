"""Exact two-degree-of-freedom (2DOF) impact model: paper Section 5, Figures 9-15.

Model (Figure 9). A projectile of mass ``m`` moving at ``v0`` meets a target of mass ``M``
through a contact spring ``k`` that acts in compression only: it carries the contact force
``k·(x_projectile − x_target)`` while that is positive, the bodies separate when the force
would become tensile, and they may touch again later. The target sits on a support spring
``K`` with a dashpot ``c = 2ζ√(KM)`` in parallel; the support reaction is the force of both,
``R = K·x_target + c·ẋ_target``. At
``t = 0`` both bodies are at ``x = 0``, the target at rest, the projectile moving at ``v0``
and the contact closed with zero force.

Solution. Each phase is a linear system with constant coefficients and is solved exactly,
not by time stepping. In contact, the 4×4 state matrix (non-proportional damping) is
diagonalised and the response is the complex modal sum ``y(τ) = Re Σ Φⱼ exp(λⱼ τ)``; a
target without support (``K = 0``) adds the rigid-body motion ``p₀ + p₁ τ``. Apart, the
projectile moves at constant velocity and the target is a damped single-degree-of-freedom
oscillator in closed form. Separation, re-contact and response peaks are bracketed on a
grid of the closed-form solution (12 points per period of the fastest mode) and refined by
a safeguarded Newton iteration to about 1e-13 relative in time; a contact or separation
too brief to show on the grid is caught from the gap's extremum inside the cell. Without
``duration`` the run ends at the target's first displacement peak after the last
separation, once the projectile provably cannot catch the target again (energy and decay
envelopes bound the target's motion); a target with no further peak that matters
(overdamped, or unable to exceed the displacement reached) ends the run at the separation.

Accuracy is that of the eigen-solution, about 1e-11 against tight numerical integration; it
degrades (to about 1e-6 in the worst corner found) only where the contact-phase matrix is
nearly defective: a critically damped target almost uncoupled from a very soft projectile.

Every function is vectorised: the parameters broadcast against each other and all cases
advance together in batched numpy; the only Python loop is over search windows.

The contact spring here is elastic (restitution ν = 1). Contact that honours ν — the
rigid-contact limit k → ∞ of a hard projectile and the bilinear hysteretic contact of a soft
one — is :mod:`actions_cli.mechanics.contact`, one case at a time; :func:`contact.soft_peaks`
dispatches a batch to this vectorised engine when every case is elastic.

Pure module: numpy only, no I/O, SI units (kg, m, s, N).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actions_cli.citations import PAPER, Ref
from actions_cli.errors import CalculationError
from actions_cli.formula import formula

__all__ = ["TwoDofPeaks", "dashpot_coefficient", "default_duration", "peaks", "time_history"]

TWO_PI = 2.0 * np.pi
_PER_PERIOD = 12  # grid points per period of the fastest mode while bracketing
_CELLS = 32  # grid cells per search window
_MAX_WINDOWS = 20_000
_NEWTON_ITERS = 60
_STEP_RTOL = 1e-8  # Newton step (relative to the grid step) after which the iterate is final
# Root codes: the gap δ = x_p − x_t (contact opens/closes), its rate δ̇ (peak contact
# force), the target velocity v_t (target displacement peak) and the rate of the support
# reaction R = K x_t + c v_t (peak reaction).
_GAP, _GAP_RATE, _TARGET_VEL, _REACTION_RATE = 0, 1, 2, 3
_CONTACT, _APART, _DONE = 0, 1, 2


@formula(
    ref=Ref(PAPER, "Section 5, Figure 9 (2DOF model)", name=""),
    latex=r"c = 2\zeta\sqrt{KM}",
    subst=r"2 \cdot <zeta> \sqrt{<K> \cdot <M>}",
    units={"zeta": "", "K": "N/m", "M": "kg"},
    result_unit="N*s/m",
)
def dashpot_coefficient(zeta, K, M):
    """Target dashpot of damping ratio ζ on the support spring (Section 5, Figure 9)."""
    return 2.0 * zeta * np.sqrt(K * M)


@dataclass(frozen=True)
class TwoDofPeaks:
    """Peak response of the 2DOF impact model (Section 5, Figures 10-15).

    Every field is an ndarray of the broadcast shape of the inputs (0-d for scalars).
    ``reaction_force`` is the support reaction R = K·x_target + c·v_target (spring and
    dashpot), which peaks before the displacement; K·displacement is the spring's share.
    """

    reaction_force: np.ndarray  # max K·x_target + c·v_target over the run [N]
    time_of_peak_reaction: np.ndarray  # [s]
    time_of_peak_displacement: np.ndarray  # [s]
    contact_force: np.ndarray  # max contact force [N]
    time_of_peak_contact: np.ndarray  # [s]
    displacement: np.ndarray  # max target displacement [m]
    separation_time: np.ndarray  # first separation [s]; NaN if still in contact at the end
    contacts: np.ndarray  # number of contact phases (int)
    end_time: np.ndarray  # where the run stopped: duration, or the first target peak after
    #                       the last separation (the separation itself if no peak matters) [s]
    projectile_velocity: np.ndarray  # projectile velocity at end_time [m/s] (< 0: rebound)
    target_velocity: np.ndarray  # target velocity at the first separation [m/s]
    complete: np.ndarray  # False where the run stopped at its window limit before its end
    #                       condition: the other fields are then partial and must not be used


class _Params:
    """Flat parameter arrays of the cases and derived rates (Section 5, Figure 9)."""

    _BASE = ("m", "k", "M", "K", "zeta", "v0")

    def __init__(self, m, k, M, K, zeta, v0):
        self.m, self.k, self.M, self.K, self.zeta, self.v0 = m, k, M, K, zeta, v0
        self.n = m.size
        self.c = dashpot_coefficient(zeta, K, M)
        self.w = np.sqrt(K / M)  # target circular frequency [rad/s]
        self.km, self.kM, self.KM, self.cM = k / m, k / M, K / M, self.c / M
        self.sigma = zeta * self.w  # decay rate of the target alone
        self.wd = self.w * np.sqrt(np.maximum(1.0 - zeta**2, 0.0))  # its damped frequency

    def take(self, idx):
        """The parameters of the cases ``idx`` (sorted, unique indices)."""
        if idx.size == self.n:
            return self
        return _Params(*(getattr(self, name)[idx] for name in self._BASE))


def _broadcast(m, k, M, K, zeta, v0):
    """Broadcast and validate the inputs; return (shape, _Params of the flat cases)."""
    arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (m, k, M, K, zeta, v0)))
    stack = np.stack([a.ravel() for a in arrays])
    if not np.all(np.isfinite(stack)):
        raise ValueError("2DOF impact: m, k, M, K, zeta and v0 must be finite")
    if np.any(stack[[0, 1, 2, 5]] <= 0):
        raise ValueError("2DOF impact: m, k, M and v0 must be positive")
    if np.any(stack[[3, 4]] < 0):
        raise ValueError("2DOF impact: K and zeta must not be negative")
    return arrays[0].shape, _Params(*stack)


# --- Phase solutions ------------------------------------------------------------------------

# Linear functionals of the state (x_p, x_t, v_p, v_t): gap δ, gap rate δ̇, target velocity.
_SIGNALS = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 1.0]])


class _ContactModes:
    """Modal basis of the in-contact 4×4 state matrix for every case (Section 5, Figure 9).

    A free target (K = 0) has a defective zero eigenvalue; its rigid-body motion is handled
    separately (see :func:`_free_contact`).
    """

    def __init__(self, p):
        self.free = p.K == 0
        support = np.where(self.free, p.kM, p.KM)  # stand-in for K = 0: keeps eig well posed
        A = np.zeros((p.n, 4, 4))
        A[:, 0, 2] = A[:, 1, 3] = 1.0
        A[:, 2, 0], A[:, 2, 1] = -p.km, p.km
        A[:, 3, 0], A[:, 3, 1], A[:, 3, 3] = p.kM, -(p.kM + support), -p.cM
        lam, self.vec = np.linalg.eig(A)
        self.inv = np.linalg.inv(self.vec)
        self.w_rel = np.sqrt(p.km + p.kM)  # two free bodies on the spring k
        lam = lam.astype(complex)
        lam[self.free] = 0.0
        lam[self.free, 0] = 1j * self.w_rel[self.free]
        self.lam = lam
        self.rate = np.abs(lam).max(axis=1)

    def phase(self, idx, y0, p):
        """The contact phase of cases ``idx`` starting (τ = 0) from state ``y0``."""
        q = (self.inv[idx] @ y0[:, :, None])[:, :, 0]
        phi = self.vec[idx].transpose(0, 2, 1) * q[:, :, None]  # phi[n, mode, component]
        free = self.free[idx]
        poly = None
        if free.any():
            p0, p1 = np.zeros_like(y0), np.zeros_like(y0)
            phi[free], p0[free], p1[free] = _free_contact(y0[free], p.m[free], p.M[free], self.w_rel[idx][free])
            poly = (p0, p1)
        return _ContactPhase(self.lam[idx], phi, poly, p.K, p.c)


def _free_contact(y0, m, M, w_rel):
    """Contact of two free bodies (K = 0): centre-of-mass drift plus relative oscillation."""
    xp, xt, vp, vt = y0.T
    total = m + M
    xc, vc = (m * xp + M * xt) / total, (m * vp + M * vt) / total
    amp = (xp - xt) - 1j * (vp - vt) / w_rel  # δ(τ) = Re[amp·exp(iωτ)]
    share = np.stack([M / total, -m / total], axis=1)
    phi = np.zeros((y0.shape[0], 4, 4), dtype=complex)
    phi[:, 0, :2] = amp[:, None] * share
    phi[:, 0, 2:] = (1j * w_rel * amp)[:, None] * share
    zero = np.zeros_like(xc)
    return phi, np.stack([xc, xc, vc, vc], axis=1), np.stack([vc, vc, zero, zero], axis=1)


class _ContactPhase:
    """Closed-form contact phase y(τ) = Re Σⱼ Φⱼ exp(λⱼ τ) [+ p₀ + p₁ τ] (Section 5).

    The modal coefficients of the state, of the signals (δ, δ̇, v_t), of their derivatives
    (δ̈, a_t) and of the reaction's rate Ṙ = K v_t + c a_t and its derivative are stacked so
    one product gives them all.
    """

    def __init__(self, lam, phi, poly, K, c):
        self.lam = lam
        sig = phi @ _SIGNALS  # (n, mode, 3)
        rates = lam[:, :, None] * sig[:, :, 1:]  # δ̈, a_t
        r_rate = (K[:, None] + c[:, None] * lam) * phi[:, :, 3]  # Ṙ = K v_t + c a_t
        r_rates = np.stack([r_rate, lam * r_rate], axis=2)
        self.coef = np.concatenate([phi, sig, rates, r_rates], axis=2)  # (n, 4 modes, 11)
        self.poly = None
        if poly is not None:  # a free target (K = 0, c = 0): no reaction
            p0, p1 = poly
            s0, s1 = p0 @ _SIGNALS, p1 @ _SIGNALS
            zero = np.zeros((p0.shape[0], 2))
            self.poly = (
                np.concatenate([p0, s0, s1[:, 1:], zero], axis=1),
                np.concatenate([p1, s1, 0 * s1[:, 1:], zero], axis=1),
            )

    def _eval(self, e, tau, cols):
        r = (e @ self.coef[:, :, cols]).real
        if self.poly is not None:
            r += self.poly[0][:, None, cols] + tau[:, :, None] * self.poly[1][:, None, cols]
        return r

    def state(self, tau):
        """State (n, C, 4) at local times ``tau`` (n, C)."""
        return self._eval(np.exp(tau[:, :, None] * self.lam[:, None, :]), tau, slice(0, 4))

    def signals(self, tau):
        """(δ, δ̇, v_t, Ṙ) and their derivatives (δ̇, δ̈, a_t, R̈), each (n, C, 4)."""
        r = self._eval(np.exp(tau[:, :, None] * self.lam[:, None, :]), tau, slice(4, 11))
        return r[..., [0, 1, 2, 5]], r[..., [1, 3, 4, 6]]

    def grid(self, tau0, h, tau):
        """State and signals on the uniform grid tau = tau0 + h·j, by powers of exp(λh)."""
        step = np.exp(self.lam * h[:, None])[:, None, :]
        e = np.empty(tau.shape + (4,), dtype=complex)
        e[:, 0] = np.exp(self.lam * tau0[:, None])
        np.cumprod(np.broadcast_to(step, (tau.shape[0], tau.shape[1] - 1, 4)), axis=1, out=e[:, 1:])
        e[:, 1:] *= e[:, :1]
        r = self._eval(e, tau, slice(0, 11))
        return r[..., :4], r[..., [4, 5, 6, 9]]


class _ApartPhase:
    """Bodies apart: projectile at constant velocity, target a damped SDOF in closed form."""

    def __init__(self, y0, p):
        self.xp0, self.x0, self.vp, self.v0 = (y0[:, j : j + 1] for j in range(4))
        self.sigma, self.wd, self.w, self.zeta = (a[:, None] for a in (p.sigma, p.wd, p.w, p.zeta))
        self.K, self.c_dash = p.K[:, None], p.c[:, None]
        self.b = self.v0 + self.sigma * self.x0
        self.c = self.w**2 * self.x0 + self.sigma * self.v0
        self.still = bool(np.any(p.wd == 0))
        self.over = bool(np.any(p.zeta >= 1))
        self.inv_wd = 1.0 / np.where(self.wd > 0, self.wd, 1.0)

    def _target(self, tau):
        """Target displacement and velocity: x = e^(−στ)[x₀ cos ω_d τ + (v₀+σx₀) sin ω_d τ / ω_d]."""
        decay = np.exp(-self.sigma * tau)
        arg = self.wd * tau
        cos_part = decay * np.cos(arg)
        sin_part = decay * np.sin(arg) * self.inv_wd
        if self.still or self.over:
            sin_part = np.where(self.wd > 0, sin_part, decay * tau)
        if self.over:
            cos_o, sin_o = overdamped_parts(self.w, self.zeta, self.sigma, tau)
            cos_part = np.where(self.zeta >= 1, cos_o, cos_part)
            sin_part = np.where(self.zeta >= 1, sin_o, sin_part)
        return self.x0 * cos_part + self.b * sin_part, self.v0 * cos_part - self.c * sin_part

    def state(self, tau):
        """State (n, C, 4) at local times ``tau`` (n, C)."""
        y = np.empty(tau.shape + (4,))
        y[..., 1], y[..., 3] = self._target(tau)
        y[..., 0] = self.xp0 + self.vp * tau
        y[..., 2] = self.vp
        return y

    def signals(self, tau):
        """(δ, δ̇, v_t, Ṙ) and their derivatives (δ̇, δ̈, a_t, R̈), each (n, C, 4)."""
        F, D = np.empty(tau.shape + (4,)), np.empty(tau.shape + (4,))
        x, F[..., 2] = self._target(tau)
        F[..., 0] = self.xp0 + self.vp * tau - x
        F[..., 1] = D[..., 0] = self.vp - F[..., 2]
        D[..., 2] = a = -(self.w**2) * x - 2.0 * self.sigma * F[..., 2]
        D[..., 1] = -D[..., 2]
        F[..., 3] = self.K * F[..., 2] + self.c_dash * a
        D[..., 3] = self.K * a + self.c_dash * (-(self.w**2) * F[..., 2] - 2.0 * self.sigma * a)
        return F, D

    def grid(self, tau0, h, tau):
        """State and signals on the grid ``tau``."""
        y = self.state(tau)
        F = np.empty(tau.shape + (4,))
        F[..., 0], F[..., 1], F[..., 2] = y[..., 0] - y[..., 1], y[..., 2] - y[..., 3], y[..., 3]
        a = -(self.w**2) * y[..., 1] - 2.0 * self.sigma * y[..., 3]
        F[..., 3] = self.K * y[..., 3] + self.c_dash * a
        return y, F


def overdamped_parts(w, zeta, sigma, tau):
    """e^(−στ)·cosh(aτ) and e^(−στ)·sinh(aτ)/a for ζ ≥ 1, a = ω√(ζ²−1), overflow-safe."""
    a = w * np.sqrt(np.maximum(zeta**2 - 1.0, 0.0))
    at = a * tau
    small = at < 1.0
    ats = np.where(small, at, 0.0)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        decay = np.exp(-sigma * tau)
        sinhc = np.where(ats > 0, np.sinh(ats) / np.where(ats > 0, ats, 1.0), 1.0)
        slow, fast = np.exp((a - sigma) * tau), np.exp(-(a + sigma) * tau)
        cos_part = np.where(small, decay * np.cosh(ats), 0.5 * (slow + fast))
        sin_part = np.where(small, decay * tau * sinhc, (slow - fast) / (2.0 * np.where(a > 0, a, 1.0)))
    return cos_part, sin_part


# --- Root bracketing and refinement ----------------------------------------------------------


def _gap_quotient(gap, gap_rate, tau, first):
    """δ/τ on the grid: the phase starts at a zero of δ, which the quotient does not have.

    At τ = 0 its value is the limit δ̇(0).
    """
    g = gap / np.where(tau > 0, tau, 1.0)
    g[:, 0] = np.where(first, gap_rate[:, 0], g[:, 0])
    return g


def _signal(phase, tau, code, at, is_gap):
    """Value and derivative of signal ``code`` (gap quotient δ/τ, δ̇ or v_t) at τ > 0."""
    F, D = phase.signals(tau)
    f, df = F[at + (code,)], D[at + (code,)]
    g = f / tau
    return np.where(is_gap, g, f), np.where(is_gap, (df - g) / tau, df)


def _refine(phase, a, b, fa, fb, code, valid, scale):
    """Safeguarded Newton from the secant point for roots bracketed in [a, b], vectorised.

    A Newton step below 1e-8 of the grid step ``scale`` means quadratic convergence has
    brought the error to about 1e-16 of it, so that iterate is final.
    """
    at = (np.arange(code.shape[0])[:, None], np.arange(code.shape[1])[None, :])
    is_gap, tol = code == _GAP, _STEP_RTOL * scale
    active = valid.copy()
    with np.errstate(all="ignore"):
        frac = fa / (fa - fb)
        x = a + np.where(np.isfinite(frac), np.clip(frac, 0.02, 0.98), 0.5) * (b - a)
        for _ in range(_NEWTON_ITERS):
            f, df = _signal(phase, x, code, at, is_gap)
            left = f * fa > 0
            a, b, fa = np.where(left, x, a), np.where(left, b, x), np.where(left, f, fa)
            step = f / df
            newton = x - step
            good = (newton >= a) & (newton <= b)
            x = np.where(active, np.where(good, newton, 0.5 * (a + b)), x)
            active &= ~(good & (np.abs(step) <= tol))
            if not active.any():
                break
    return x


def _falls(f):
    """Grid cells (n, cells) where f goes from positive to non-positive."""
    return (f[:, :-1] > 0) & (f[:, 1:] <= 0)


def _rises(f):
    """Grid cells (n, cells) where f goes from negative to non-negative."""
    return (f[:, :-1] < 0) & (f[:, 1:] >= 0)


def _first(mask):
    """(any, index of the first True cell) per row."""
    return mask.any(axis=1), mask.argmax(axis=1)


def _all_cells(mask):
    """Compact the True cells of each row to the left: (cells, valid), each (n, C)."""
    if not mask.any():
        return np.zeros((mask.shape[0], 0), dtype=int), np.zeros((mask.shape[0], 0), dtype=bool)
    count = mask.sum(axis=1)
    width = int(count.max())
    cells = np.argsort(~mask, axis=1, kind="stable")[:, :width]
    return cells, np.arange(width) < count[:, None]


def _gap_cells(g, gap_rate, sense):
    """Cells where the contact changes state within a window.

    ``g`` is the gap quotient (sign of the gap); ``sense`` is +1 in contact (looking for the
    gap to open) and −1 apart (to close). Returns whether and where the sign first changes,
    the cells that may hide a brief excursion (a gap extremum towards zero between two
    same-sign samples) and the mask of cells up to the first change.
    """
    u, du = sense * g, sense * gap_rate
    cross, first = _first(_falls(u))
    upto = np.arange(_CELLS) <= np.where(cross, first, _CELLS)[:, None]
    hidden = (u[:, :-1] > 0) & (u[:, 1:] > 0) & _rises(du) & upto
    return cross, first, hidden, upto


def _assemble(groups):
    """Join candidate groups [(cells, valid, code)] into (cells, code, valid), each (n, C)."""
    cells = np.concatenate([c for c, _, _ in groups], axis=1)
    valid = np.concatenate([v for _, v, _ in groups], axis=1)
    code = np.concatenate([np.full(c.shape, k) for c, _, k in groups], axis=1)
    return cells, code, valid


def _roots(phase, tau, F, cells, code, valid, h):
    """Refine the roots bracketed by the grid cells ``cells`` (n, C) of ``tau``."""
    rows = np.arange(tau.shape[0])[:, None]
    cells = np.where(valid, cells, 0)
    fa, fb = F[rows, cells, code], F[rows, cells + 1, code]
    return _refine(phase, tau[rows, cells], tau[rows, cells + 1], fa, fb, code, valid, h[:, None])


def _gap_event(phase, tau, g, h, sense, cross, root, hidden):
    """Time of the first change of contact state in the window (inf if none).

    A sign change on the grid gives ``root``. A gap extremum beyond zero inside a cell
    (``hidden`` = cells, refined extremum times, valid) is an earlier, brief excursion,
    refined between the cell's start and the extremum.
    """
    cells, t_ext, ok = hidden
    event = np.where(cross, root, np.inf)
    if not ok.any():
        return cross, event
    gap = phase.signals(t_ext)[0][..., 0]
    beyond = ok & (sense * gap <= 0)
    early = beyond.any(axis=1)
    if not early.any():
        return cross, event
    rows = np.arange(tau.shape[0])
    j = np.argmax(np.where(beyond, -t_ext, -np.inf), axis=1)
    left, b = cells[rows, j], t_ext[rows, j]
    args = (tau[rows, left], b, g[rows, left], gap[rows, j] / b)
    code = np.zeros((rows.size, 1), dtype=int)
    t_early = _refine(phase, *(v[:, None] for v in args), code, early[:, None], h[:, None])[:, 0]
    return cross | early, np.where(early, t_early, event)


def _candidates(grid_values, in_window, root_values, root_ok, tau, root, t_abs):
    """Candidate (values, absolute times) for a maximum: grid samples and refined peaks."""
    grid = np.where(in_window, grid_values, -np.inf)
    values = np.concatenate([grid, np.where(root_ok, root_values, -np.inf)], axis=1)
    times = np.concatenate([tau, root], axis=1) + t_abs
    return values, times


# --- The run ------------------------------------------------------------------------------


def _reach(y, p):
    """Largest |x_t| the target can reach apart from the projectile: √(x² + v²/ω²).

    The target's energy ½Mv² + ½Kx² does not increase while it is apart.
    """
    return np.sqrt(y[:, 1] ** 2 + (y[:, 3] / np.where(p.K == 0, 1.0, p.w)) ** 2)


def _apart_bounds(y, p):
    """Apart-phase bounds: (time after which no re-contact is possible, a peak lies ahead).

    Besides the energy bound (:func:`_reach`), |x_t| decays inside R_d·exp(−στ) (ζ < 1)
    and inside (|x₀| + 2|v₀ + σx₀|/(e·r))·exp(−rτ/2) for any ζ > 0, r the slowest decay rate.
    A receding projectile behind a bound can never catch the target again.
    """
    xp, xt, vp, vt = y.T
    free = p.K == 0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        by_energy = np.where(vp < 0, np.maximum((xp + _reach(y, p)) / -vp, 0.0), np.inf)
        behind = (p.zeta > 0) & (vp <= 0) & (xp < 0)
        b = vt + p.sigma * xt
        r_d = np.sqrt(xt**2 + (b / np.where(p.wd > 0, p.wd, 1.0)) ** 2)
        by_cycle = np.where(behind & (p.zeta < 1), np.log(r_d / -xp) / p.sigma, np.inf)
        rate = np.where(p.zeta < 1, p.sigma, p.w * (p.zeta - np.sqrt(np.maximum(p.zeta**2 - 1.0, 0.0))))
        amp = np.abs(xt) + 2.0 * np.abs(b) / (np.e * rate)
        by_creep = np.where(behind, 2.0 * np.log(amp / -xp) / rate, np.inf)
        by_decay = np.maximum(np.fmin(by_cycle, by_creep), 0.0)
    safe = np.where(free, 0.0, np.fmin(by_energy, by_decay))
    peak_ahead = ~free & ((p.zeta < 1) | (vt > 0))
    return safe, peak_ahead


class _Run:
    """Advance every case window by window through its contact and apart phases."""

    def __init__(self, p, t_stop, record=False):
        n = p.n
        self.p, self.t_stop = p, t_stop
        self.modes = _ContactModes(p)
        self.kind = np.full(n, _CONTACT, dtype=np.int8)
        self.t0 = np.zeros(n)  # phase start time
        self.y0 = np.zeros((n, 4))  # state at the phase start
        self.y0[:, 2] = p.v0
        self.tau = np.zeros(n)  # current window start, local to the phase
        self.safe = np.full(n, np.inf)
        self.peak_done = np.zeros(n, dtype=bool)
        self.t_peak = np.full(n, np.nan)
        self.best = {key: (np.zeros(n), np.zeros(n)) for key in ("x", "gap", "R")}
        self.t_sep = np.full(n, np.nan)
        self.v_target_sep = np.full(n, np.nan)
        self.contacts = np.ones(n, dtype=int)
        self.t_end = np.full(n, np.nan)
        self.v_end = np.full(n, np.nan)
        self.complete = np.ones(n, dtype=bool)
        self.log = [] if record else None
        self._record(np.arange(n), _CONTACT)

    def run(self):
        """Process windows until every case is done."""
        for _ in range(_MAX_WINDOWS):
            contact = np.flatnonzero(self.kind == _CONTACT)
            apart = np.flatnonzero(self.kind == _APART)
            if contact.size == 0 and apart.size == 0:
                return self
            if contact.size:
                self._contact_window(contact)
            if apart.size:
                self._apart_window(apart)
        left = np.flatnonzero(self.kind != _DONE)
        self.complete[left] = False
        self._finish(left, self.t0[left] + self.tau[left], self.y0[left, 2])
        return self

    def _record(self, idx, kind):
        if self.log is not None:
            self.log.append((idx.copy(), kind, self.t0[idx].copy(), self.y0[idx].copy()))

    def _grid(self, idx, rate):
        """Uniform grid of the next window, clipped to end exactly at ``t_stop``."""
        tau0 = self.tau[idx]
        room = self.t_stop[idx] - self.t0[idx] - tau0
        h = TWO_PI / (_PER_PERIOD * rate)
        clipped = room <= h * _CELLS
        h = np.where(clipped, np.maximum(room, 0.0) / _CELLS, h)
        return tau0, h, tau0[:, None] + h[:, None] * np.arange(_CELLS + 1), clipped

    def _raise(self, key, idx, values, times, rtol=0.0):
        """Keep the running maximum of ``key`` over candidate values/times (n, C); a later
        candidate must exceed it by more than ``rtol`` (a repeat of the peak, equal to rounding,
        keeps the first time)."""
        best, when = self.best[key]
        j = np.argmax(values, axis=1)
        rows = np.arange(values.shape[0])
        if rtol:  # of candidates equal to the window's largest within rtol, the earliest
            top = values >= (values[rows, j] - rtol * np.abs(values[rows, j]))[:, None]
            j = np.argmin(np.where(top, times, np.inf), axis=1)
        v, t = values[rows, j], times[rows, j]
        up = v > best[idx] * (1.0 + rtol)
        best[idx[up]], when[idx[up]] = v[up], t[up]

    def _finish(self, idx, t_end, v_projectile):
        stop = self.t_stop[idx]
        self.t_end[idx] = np.where(np.isfinite(stop), stop, t_end)
        self.v_end[idx] = v_projectile
        self.kind[idx] = _DONE

    def _contact_window(self, idx):
        """Search one window of the contact phase for separation and peaks."""
        phase = self.modes.phase(idx, self.y0[idx], self.p.take(idx))
        tau0, h, tau, clipped = self._grid(idx, self.modes.rate[idx])
        y, F = phase.grid(tau0, h, tau)
        F[..., 0] = g = _gap_quotient(F[..., 0], F[..., 1], tau, tau0 == 0)
        cross, g_cross, hidden, before = _gap_cells(g, F[..., 1], 1.0)
        groups = [
            (g_cross[:, None], cross[:, None], _GAP),
            (*_all_cells(_falls(F[..., 1]) & before), _GAP_RATE),
            (*_all_cells(_falls(F[..., 2]) & before), _TARGET_VEL),
            (*_all_cells(_falls(F[..., 3]) & before), _REACTION_RATE),
            (*_all_cells(hidden), _GAP_RATE),
        ]
        cells, code, valid = _assemble(groups)
        root = _roots(phase, tau, F, cells, code, valid, h)
        tail = slice(cells.shape[1] - groups[-1][0].shape[1], None)
        hidden = (cells[:, tail], root[:, tail], valid[:, tail])
        sep, tau_sep = _gap_event(phase, tau, g, h, 1.0, cross, root[:, 0], hidden)
        tau_end = np.where(sep, tau_sep, tau[:, -1])
        ys = phase.state(np.concatenate([root, tau_end[:, None]], axis=1))
        in_window = tau <= tau_end[:, None]
        found = valid & (root <= tau_end[:, None])
        t_abs = self.t0[idx][:, None]
        self._raise("x", idx, *_candidates(y[..., 1], in_window, ys[:, :-1, 1], found & (code == 2), tau, root, t_abs))
        gap = ys[:, :-1, 0] - ys[:, :-1, 1]
        self._raise("gap", idx, *_candidates(tau * g, in_window, gap, found & (code == 1), tau, root, t_abs))
        r_found = np.concatenate([found & (code == _REACTION_RATE), np.ones_like(found[:, :1])], axis=1)
        r_root = np.concatenate([root, tau_end[:, None]], axis=1)  # and the phase's end
        self._raise_reaction(idx, y, in_window, ys, r_found, tau, r_root, t_abs)
        self._after_contact(idx, sep, tau_end, ys[:, -1], clipped)

    def _after_contact(self, idx, sep, tau_end, y_end, clipped):
        """Switch separated cases to the apart phase; finish or advance the others."""
        if sep.any():
            self._enter_apart(idx[sep], self.t0[idx[sep]] + tau_end[sep], y_end[sep])
        stop = ~sep & clipped
        self._finish(idx[stop], self.t0[idx[stop]] + tau_end[stop], y_end[stop, 2])
        more = ~sep & ~clipped
        self.tau[idx[more]] = tau_end[more]

    def _enter_apart(self, idx, t, y):
        """Start the apart phase at separation (gap set exactly to zero)."""
        y = y.copy()
        y[:, 0] = y[:, 1]
        first = np.isnan(self.t_sep[idx])
        self.t_sep[idx[first]] = t[first]
        self.v_target_sep[idx[first]] = y[first, 3]
        self.kind[idx], self.t0[idx], self.y0[idx], self.tau[idx] = _APART, t, y, 0.0
        self.safe[idx], ahead = _apart_bounds(y, self.p.take(idx))
        self.peak_done[idx], self.t_peak[idx] = ~ahead, np.nan
        self._record(idx, _APART)
        over = (~ahead & (self.safe[idx] <= 0)) | self._at_stop(idx, t)  # or the stop time reached at separation
        self._finish(idx[over], t[over], y[over, 2])

    def _enter_contact(self, idx, t, y):
        """Start a new contact phase at re-contact (gap set exactly to zero)."""
        y = y.copy()
        y[:, 0] = y[:, 1]
        self.kind[idx], self.t0[idx], self.y0[idx], self.tau[idx] = _CONTACT, t, y, 0.0
        self.contacts[idx] += 1
        self._record(idx, _CONTACT)
        done = self._at_stop(idx, t)  # the stop time reached at the re-contact itself: no window is left
        self._finish(idx[done], t[done], y[done, 2])

    def _at_stop(self, idx, t):
        """Whether an event at ``t`` is at the run's stop time (within a few units in its last place:
        a window of no length is left, whose search would find the same event again and again)."""
        stop = self.t_stop[idx]
        with np.errstate(invalid="ignore"):  # no stop time (inf): never
            return t >= stop - 8.0 * np.spacing(stop)

    def _apart_window(self, idx):
        """Search one window of the apart phase for re-contact and the first target peak."""
        p = self.p.take(idx)
        phase = _ApartPhase(self.y0[idx], p)
        tau0, h, tau, clipped = self._grid(idx, p.w * (1.0 + p.zeta))
        y, F = phase.grid(tau0, h, tau)
        F[..., 0] = g = _gap_quotient(F[..., 0], F[..., 1], tau, tau0 == 0)
        cross, g_cross, hidden, before = _gap_cells(g, F[..., 1], -1.0)
        peak, g_peak = _first(_falls(F[..., 2]) & before & ~self.peak_done[idx][:, None])
        r_cells, r_valid = _all_cells(_falls(F[..., 3]) & before)
        h_cells, h_valid = _all_cells(hidden)
        groups = [
            (g_cross[:, None], cross[:, None], _GAP),
            (g_peak[:, None], peak[:, None], _TARGET_VEL),
            (h_cells, h_valid, _GAP_RATE),
            (r_cells, r_valid, _REACTION_RATE),
        ]
        cells, code, valid = _assemble(groups)
        root = _roots(phase, tau, F, cells, code, valid, h)
        hid = slice(2, 2 + h_cells.shape[1])
        hidden = (cells[:, hid], root[:, hid], valid[:, hid])
        hit, tau_hit = _gap_event(phase, tau, g, h, -1.0, cross, root[:, 0], hidden)
        tau_end = np.where(hit, tau_hit, tau[:, -1])
        peak &= root[:, 1] <= tau_end
        r_at = slice(2 + h_cells.shape[1], None)
        ys = phase.state(np.concatenate([root[:, 1:2], tau_end[:, None], root[:, r_at]], axis=1))
        in_window = tau <= tau_end[:, None]
        t_abs = self.t0[idx][:, None]
        self._raise("x", idx, *_candidates(y[..., 1], in_window, ys[:, :1, 1], peak[:, None], tau, root[:, 1:2], t_abs))
        r_found = np.concatenate(
            [np.ones_like(hit[:, None]), valid[:, r_at] & (root[:, r_at] <= tau_end[:, None])], axis=1
        )
        r_root = np.concatenate([tau_end[:, None], root[:, r_at]], axis=1)  # the window's end and the peaks
        self._raise_reaction(idx, y, in_window, ys[:, 1:], r_found, tau, r_root, t_abs)
        self._after_apart(idx, hit, tau_end, ys[:, 1], root[:, 1], peak, clipped)

    def _raise_reaction(self, idx, y, in_window, ys, found, tau, root, t_abs):
        """Keep the running maximum of the reaction K x_t + c v_t: grid samples and refined peaks."""
        p = self.p.take(idx)
        K, c = p.K[:, None], p.c[:, None]
        grid_r = K * y[..., 1] + c * y[..., 3]
        root_r = K * ys[..., 1] + c * ys[..., 3]
        self._raise("R", idx, *_candidates(grid_r, in_window, root_r, found, tau, root, t_abs), rtol=1e-12)

    def _after_apart(self, idx, hit, tau_end, y_end, tau_peak, peak, clipped):
        """Re-contact, finish (no re-contact possible and the peak has passed) or advance."""
        t0 = self.t0[idx]
        self.t_peak[idx[peak]] = t0[peak] + tau_peak[peak]
        # After a full undamped period without a peak (ζ near 1), stop looking once the
        # target's energy can no longer lift it above the largest displacement so far.
        p = self.p.take(idx)
        reach = _reach(y_end, p)  # |x| ≤ reach and |v| ≤ ω·reach: R ≤ (K + cω)·reach
        spent = (tau_end * p.w >= TWO_PI) & (reach <= self.best["x"][0][idx])
        spent &= (p.K + p.c * p.w) * reach <= self.best["R"][0][idx]
        self.peak_done[idx[peak | spent]] = True
        if hit.any():
            self._enter_contact(idx[hit], t0[hit] + tau_end[hit], y_end[hit])
        rest = ~hit
        stop = rest & (clipped | (self.peak_done[idx] & (tau_end >= self.safe[idx])))
        ended = idx[stop]
        self._finish(ended, np.where(np.isnan(self.t_peak[ended]), t0[stop], self.t_peak[ended]), self.y0[ended, 2])
        more = rest & ~stop
        self.tau[idx[more]] = tau_end[more]


# --- Public API ---------------------------------------------------------------------------


def peaks(m, k, M, K, zeta, v0, duration=None) -> TwoDofPeaks:
    """Peak reaction, contact force and target displacement of the 2DOF model (Section 5).

    ``m`` projectile mass [kg], ``k`` contact stiffness [N/m], ``M`` target mass [kg], ``K``
    support stiffness [N/m] (0: a free target), ``zeta`` damping ratio of the target on K,
    ``v0`` impact velocity [m/s]. The arguments broadcast against each other; every field of
    the result has the broadcast shape. ``duration`` [s] (optional, broadcast too) runs every
    case to that time instead of to the target's first displacement peak after the last
    separation. A case whose run hits the window limit before its end condition has
    ``complete`` False: its peaks are partial and must not be reported as the answer.
    """
    shape, p = _broadcast(m, k, M, K, zeta, v0)
    if duration is None:
        t_stop = np.full(p.n, np.inf)
    else:
        t_stop = np.broadcast_to(np.asarray(duration, dtype=float), shape).ravel().copy()
        if np.any(~(t_stop > 0)):
            raise ValueError("2DOF impact: duration must be positive")
    run = _Run(p, t_stop).run()
    x, t_x = run.best["x"]
    gap, t_gap = run.best["gap"]
    R, t_R = run.best["R"]
    undamped = p.c == 0  # R = K·x exactly: the displacement's refined peak
    fields = {
        "reaction_force": np.where(undamped, p.K * x, R),
        "time_of_peak_reaction": np.where(undamped, t_x, t_R),
        "time_of_peak_displacement": t_x,
        "contact_force": p.k * gap,
        "time_of_peak_contact": t_gap,
        "displacement": x,
        "separation_time": run.t_sep,
        "contacts": run.contacts,
        "end_time": run.t_end,
        "projectile_velocity": run.v_end,
        "target_velocity": run.v_target_sep,
        "complete": run.complete,
    }
    return TwoDofPeaks(**{name: np.asarray(v).reshape(shape) for name, v in fields.items()})


def time_history(m, k, M, K, zeta, v0, t) -> dict[str, np.ndarray]:
    """Exact 2DOF time history of one case at sample times ``t`` ≥ 0 (Section 5, Figs 10-11).

    Returns arrays shaped like ``t``: x_projectile, x_target, v_projectile, v_target [m, m/s],
    contact_force and reaction_force (K·x_target + c·v_target) [N].
    """
    if any(np.ndim(a) for a in (m, k, M, K, zeta, v0)):
        raise ValueError("2DOF time history: parameters must be scalars")
    t = np.asarray(t, dtype=float)
    if t.size == 0 or not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ValueError("2DOF time history: sample times must be finite and non-negative")
    _, p = _broadcast(m, k, M, K, zeta, v0)
    run = _Run(p, np.array([t.max()]), record=True).run()
    if not run.complete[0]:
        raise CalculationError(
            f"2DOF time history: the run reached its window limit ({_MAX_WINDOWS}) at t = {run.t_end[0]:.6g} s, "
            f"before the last sample time {t.max():.6g} s"
        )
    state, force = _replay(run, p, t.ravel())
    names = ("x_projectile", "x_target", "v_projectile", "v_target")
    out = {name: state[:, j].reshape(t.shape) for j, name in enumerate(names)}
    out["contact_force"] = force.reshape(t.shape)
    reaction = p.K[0] * state[:, 1] + p.c[0] * state[:, 3] if p.c[0] else p.K[0] * state[:, 1]
    out["reaction_force"] = reaction.reshape(t.shape)
    return out


def _replay(run, p, t):
    """State (n, 4) and contact force (n,) of a recorded one-case run at times ``t``."""
    state, force = np.empty((t.size, 4)), np.zeros(t.size)
    starts = [entry[2][0] for entry in run.log] + [np.inf]
    for i, (_, kind, t0, y0) in enumerate(run.log):
        sel = (t >= starts[i]) & (t < starts[i + 1])
        if not sel.any():
            continue
        phase = run.modes.phase(np.array([0]), y0, p) if kind == _CONTACT else _ApartPhase(y0, p)
        state[sel] = y = phase.state((t[sel] - t0[0])[None, :])[0]
        if kind == _CONTACT:
            force[sel] = p.k[0] * np.maximum(y[:, 0] - y[:, 1], 0.0)
    return state, force


def default_duration(m, k, M, K, zeta, v0):
    """A plot window for :func:`time_history`: 1.5 × the run's end time (Section 5, Fig. 10)."""
    return 1.5 * peaks(m, k, M, K, zeta, v0).end_time
