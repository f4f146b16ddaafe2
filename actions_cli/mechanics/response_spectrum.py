"""Elastic response spectra of ground-acceleration records and pulses (unified model, Sec. 3).

Pure functions on SI floats and numpy arrays: no I/O, no pint. Units: time and periods in s,
accelerations in m/s², velocities in m/s, displacements in m; damping ζ as a fraction.

Contents:

* **SDOF response** of a linear oscillator ü + 2ζωu̇ + ω²u = −a_g(t) to a ground acceleration
  that is *piecewise linear* between its samples — exact at every sample (the recursion of
  Nigam & Jennings, "Calculation of response spectra from strong-motion earthquake records",
  Bull. Seism. Soc. Am. 59(2), 909–922, 1969, written as the exact state transition of a
  linear-in-time excitation), vectorised over periods. After the last sample the ground
  acceleration is zero (a record that does not end at zero steps to zero there; append a zero
  sample to ramp it down over one step instead) and the oscillator vibrates freely; the peak
  of that free vibration is included exactly (closed form, :func:`free_vibration_peak`), so
  no zero padding is needed.
* **Spectra** (unified model, Eq. (2b)–(2c), via :mod:`actions_cli.mechanics.spectrum`):
  SD = max|u|, PSV = ω·SD, PSA = ω²·SD (the paper's RSD, RSV, RSA); also the true relative
  velocity max|u̇| and absolute acceleration max|ü + a_g| spectra.
* **Ground motion** of the piecewise-linear record: velocity by the trapezoid rule and
  displacement by the matching cubic (both exact), PGA/PGV/PGD including extrema inside a
  step, terminal velocity, optional polynomial baseline correction.
* **Tri-linear A–V–D fit** (unified model, Sec. 2–3): Amax, Vmax, Dmax and the corner periods.
* **Pulses** of the paper's Section 3 (Figures 2 and 4) and a rectangular pulse, sampled as
  piecewise-linear records.

Exactness means: for the piecewise-linear interpolant of the samples, the response at each
sample is the exact solution of the differential equation up to rounding. Spectral peaks are
taken over the samples (as Nigam & Jennings and peer libraries do) unless ``steps_per_period``
asks for a finer, still exact, subdivision of the steps for short periods.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from actions_cli.citations import AS1170_4, Cite, PAPER, Ref
from actions_cli.formula import formula
from actions_cli.mechanics import spectrum

_2PI = 2.0 * math.pi

# ---------------------------------------------------------------------------------------
# One time step of the oscillator (Nigam & Jennings 1969, exact for a linear excitation)
# ---------------------------------------------------------------------------------------

#: Below ω·Δt = 1 the ramp integrals are summed from their Taylor series (closed forms lose
#: digits by cancellation there); above it the closed forms are used.
_TAYLOR_LIMIT = 1.0
#: Taylor terms: the k-th coefficient is at most 1/(k−1)! (characteristic roots of modulus 1),
#: so 26 terms leave a remainder below 1e-25 of the leading term for ω·Δt ≤ 1.
_TAYLOR_TERMS = 26


def _check_damping(zeta) -> float:
    zeta = float(zeta)
    if not 0.0 <= zeta < 1.0:
        raise ValueError(f"damping ratio must satisfy 0 <= zeta < 1, got {zeta:g}")
    return zeta


def transition(omega, zeta: float, t):
    """State-transition matrix Φ(t) of free vibration, as its four entries (Φ00, Φ01, Φ10, Φ11).

    [u(t), u̇(t)] = Φ(t)·[u(0), u̇(0)] for ü + 2ζωu̇ + ω²u = 0 (underdamped, 0 ≤ ζ < 1):
    with α = ζω, ω_d = ω√(1−ζ²), E = e^(−αt), s = sin(ω_d t)/ω_d (evaluated as t·sinc, stable
    as ω_d t → 0), c = cos(ω_d t):  Φ00 = E(c + αs), Φ01 = E s, Φ10 = −ω² E s, Φ11 = E(c − αs).
    Broadcasts ``omega`` (rad/s) against ``t`` (s).
    """
    omega = np.asarray(omega, dtype=float)
    t = np.asarray(t, dtype=float)
    alpha = zeta * omega
    omega_d = omega * math.sqrt(1.0 - zeta * zeta)
    e = np.exp(-alpha * t)
    c = np.cos(omega_d * t)
    s = t * np.sinc(omega_d * t / math.pi)
    return e * (c + alpha * s), e * s, -(omega * omega) * e * s, e * (c - alpha * s)


def _ramp_integrals(omega, zeta: float, dt: float, phi00, phi01):
    """I1 = ∫₀^Δt g and I2 = ∫₀^Δt ∫₀^τ g of the impulse response g(t) = Φ01(t).

    Closed forms I1 = (1 − Φ00)/ω², I2 = (Δt − Φ01 − 2ζω·I1)/ω² for ω·Δt > 1; below, the
    Taylor series in z = ωΔt of γ'' + 2ζγ' + γ = 0, γ(0) = 0, γ'(0) = 1 (coefficients
    c_{k+2} = −(2ζ(k+1)c_{k+1} + c_k)/((k+1)(k+2))): I1 = Δt² Σ c_k z^(k−1)/(k+1),
    I2 = Δt³ Σ c_k z^(k−1)/((k+1)(k+2)).
    """
    z = omega * dt
    c = [0.0, 1.0]
    for k in range(_TAYLOR_TERMS - 1):
        c.append(-(2.0 * zeta * (k + 1) * c[k + 1] + c[k]) / ((k + 1) * (k + 2)))
    zs = np.minimum(z, _TAYLOR_LIMIT)  # the series is used only there (a large z^25 overflows)
    s1 = np.zeros_like(z)
    s2 = np.zeros_like(z)
    for k in range(len(c) - 1, 0, -1):
        s1 = s1 * zs + c[k] / (k + 1)
        s2 = s2 * zs + c[k] / ((k + 1) * (k + 2))
    w2 = omega * omega
    i1_closed = (1.0 - phi00) / w2
    i2_closed = (dt - phi01 - 2.0 * zeta * omega * i1_closed) / w2
    small = z <= _TAYLOR_LIMIT
    return np.where(small, dt * dt * s1, i1_closed), np.where(small, dt**3 * s2, i2_closed)


def step_coefficients(omega, zeta: float, dt: float):
    """Exact one-step recursion for a ground acceleration linear over the step (Nigam & Jennings).

    x_{n+1} = Φ(Δt)·x_n + γ0·a_n + γ1·a_{n+1},  x = [u, u̇], for ü + 2ζωu̇ + ω²u = −a_g with
    a_g linear from a_n to a_{n+1}. With I1, I2 of :func:`_ramp_integrals`:
    γ0 = −(I1 − I2/Δt, Φ01 − I1/Δt), γ1 = −(I2/Δt, I1/Δt).
    Returns (Φ00, Φ01, Φ10, Φ11), (γ0u, γ0v), (γ1u, γ1v), each an array over ``omega``.
    Stable for any ω·Δt > 0: no term grows with ω·Δt and none cancels as ω·Δt → 0.
    """
    omega = np.asarray(omega, dtype=float)
    phi = transition(omega, zeta, dt)
    i1, i2 = _ramp_integrals(omega, zeta, dt, phi[0], phi[1])
    return phi, (-(i1 - i2 / dt), -(phi[1] - i1 / dt)), (-i2 / dt, -i1 / dt)


# ---------------------------------------------------------------------------------------
# Block evaluation: the recursion unrolled into matrix products (all periods, all samples)
# ---------------------------------------------------------------------------------------

#: Steps per block of the block recursion.
_BLOCK = 16
#: Response values per tile of the block evaluation (1 MB of output, reused).
_CHUNK = 1 << 17
#: Blocks per tile at most.
_SPAN = 256


def _kernels(omega, zeta: float, dt: float, n: int):
    """Matrices of the block recursion for blocks of ``n`` steps.

    Within a block starting at sample s with state X (modified to X̃ = X − γ1·a_s), the state
    at s + j is Φ^j X̃ + Σ_{m=0..j} H_{j−m} a_{s+m} with H_0 = γ1, H_i = Φ^(i−1)γ0 + Φ^i γ1
    (the recursion unrolled; Φ^i = Φ(iΔt) in closed form). The absolute acceleration
    −(2ζω u̇ + ω² u) is a third output row. Returns the per-period kernel (P, 3n, n + 2) whose
    columns multiply [X̃u, X̃v, a_s … a_{s+n−1}], and, for the block-to-block recursion in the
    modal coordinate q = ℓ·X̃ = X̃u/2 − i(ζωX̃u + X̃v)/(2ω_d) (ℓ: left eigenvector of Φ, ℓ·r = 1
    for r = (1, λ), λ = −ζω + iω_d), the real and imaginary parts (P, 2, n) of ℓ·H_{n−m} and
    q for the first block, ℓ·(−γ1) per unit a_0.
    """
    _, g0, g1 = step_coefficients(omega, zeta, dt)
    p = omega.size
    f = transition(omega[:, None], zeta, (np.arange(n + 1) * dt)[None, :])  # 4 × (P, n+1)
    h = np.empty((p, 2, n + 1))
    for row in range(2):
        fa, fb = f[2 * row], f[2 * row + 1]
        h[:, row, 0] = g1[row]
        h[:, row, 1:] = (
            fa[:, :-1] * g0[0][:, None]
            + fb[:, :-1] * g0[1][:, None]
            + fa[:, 1:] * g1[0][:, None]
            + fb[:, 1:] * g1[1][:, None]
        )
    w2 = (omega * omega)[:, None]
    a2 = (2.0 * zeta * omega)[:, None]
    h_abs = -(a2 * h[:, 1] + w2 * h[:, 0])
    rows = np.stack([h[:, 0], h[:, 1], h_abs], axis=1)  # (P, 3, n+1)
    col0 = np.stack([f[0], f[2], -(a2 * f[2] + w2 * f[0])], axis=1)[:, :, :n]
    col1 = np.stack([f[1], f[3], -(a2 * f[3] + w2 * f[1])], axis=1)[:, :, :n]
    lag = np.arange(n)[:, None] - np.arange(n)[None, :]  # [j, m]
    conv = np.where(lag >= 0, rows[:, :, lag.clip(0)], 0.0)  # (P, 3, n, n)
    kernel = np.concatenate([col0[..., None], col1[..., None], conv], axis=-1).reshape(p, 3 * n, n + 2)
    alpha = (zeta * omega)[:, None]
    omega_d = (omega * math.sqrt(1.0 - zeta * zeta))[:, None]
    hu, hv = h[:, 0, n:0:-1], h[:, 1, n:0:-1]  # H_{n−m}, m = 0 … n−1
    modal_input = np.ascontiguousarray(np.stack([0.5 * hu, -(alpha * hu + hv) / (2.0 * omega_d)], axis=1))
    q0 = -(0.5 * g1[0] - 1j * (alpha[:, 0] * g1[0] + g1[1]) / (2.0 * omega_d[:, 0]))
    return kernel, modal_input, q0


def _tiles(total: int, most: int) -> tuple[int, list[int]]:
    """Equal tiles of at most ``most`` covering range(total): (size, starts). The last tile may
    overlap its predecessor by fewer than the number of tiles (recomputed values are identical)."""
    count = -(-total // max(1, min(most, total)))
    size = -(-total // count)
    return size, [min(i * size, total - size) for i in range(count)]


def _chunks(acc, dt: float, omega, zeta: float):
    """Yield (p0, b0, out, valid) tiles of the response: out (g, 3, n, nb) holds u, u̇ and the
    absolute acceleration of periods p0 … p0+g−1 at samples (b0 + b)·n + j. In the tile that
    ends the record ``valid`` is the number of real samples in its last block (the record is
    padded with zeros to whole blocks; padded values are not part of the response and must be
    ignored); elsewhere it is None. Tiles may overlap (same values); the buffer ``out`` is
    reused by the next tile."""
    n = _BLOCK
    p = omega.size
    kernel, modal_input, q0 = _kernels(omega, zeta, dt, n)
    nblocks = -(-acc.size // n)
    padded = np.zeros(nblocks * n)
    padded[: acc.size] = acc
    blocks_t = np.ascontiguousarray(padded.reshape(nblocks, n).T)
    # block states: X̃_{b+1} = Φ^n X̃_b + Σ_m H_{n−m} a_{bn+m} from X̃_0 = −γ1·a_0, as the
    # scalar complex recursion q_{b+1} = μ q_b + ℓ·Σ_m H_{n−m} a_{bn+m}, μ = e^{λnΔt}
    w = np.matmul(modal_input, blocks_t)  # (P, 2, nblocks); batched: BLAS stays single-threaded
    wq = np.empty((nblocks, p), dtype=complex)
    wq.real[:] = w[:, 0].T
    wq.imag[:] = w[:, 1].T
    alpha = zeta * omega
    omega_d = omega * math.sqrt(1.0 - zeta * zeta)
    mu = np.exp((-alpha + 1j * omega_d) * (n * dt))
    q = np.empty((nblocks, p), dtype=complex)
    q[0] = q0 * acc[0]
    for b in range(1, nblocks):
        np.multiply(q[b - 1], mu, out=q[b])
        q[b] += wq[b - 1]
    xu = np.ascontiguousarray(2.0 * q.real.T)  # X̃u = 2 Re q, (P, nblocks)
    xv = np.ascontiguousarray(-2.0 * (alpha[:, None] * q.real.T + omega_d[:, None] * q.imag.T))  # 2 Re λq
    # tiles of at most _SPAN blocks (one matrix product per period stays below OpenBLAS's
    # threading threshold: threads only contend on a busy machine) and about _CHUNK outputs
    span, block_starts = _tiles(nblocks, _SPAN)
    group, period_starts = _tiles(p, max(1, _CHUNK // (3 * n * span)))
    inputs = np.empty((group, n + 2, span))
    outputs = np.empty((group, 3 * n, span))
    last_valid = acc.size - (nblocks - 1) * n
    for p0 in period_starts:
        rows = slice(p0, p0 + group)
        for b0 in block_starts:
            cols = slice(b0, b0 + span)
            inputs[:, 0] = xu[rows, cols]
            inputs[:, 1] = xv[rows, cols]
            inputs[:, 2:] = blocks_t[:, cols]
            np.matmul(kernel[rows], inputs, out=outputs)
            yield p0, b0, outputs.reshape(group, 3, n, span), (last_valid if b0 + span == nblocks else None)


def _record(acceleration, time_step):
    """The record as a float array and its time step, checked."""
    acc = np.asarray(acceleration, dtype=float)
    if acc.ndim != 1 or acc.size < 2:
        raise ValueError("the acceleration record must be a 1-D sequence of at least 2 samples")
    if not np.all(np.isfinite(acc)):
        raise ValueError("the acceleration record has non-finite samples")
    dt = float(time_step)
    if not (dt > 0.0 and math.isfinite(dt)):
        raise ValueError(f"time step must be > 0 s, got {time_step!r}")
    return acc, dt


def _validate(acceleration, time_step, periods):
    acc, dt = _record(acceleration, time_step)
    t = np.atleast_1d(np.asarray(periods, dtype=float))
    if t.ndim != 1 or t.size == 0 or not np.all((t > 0.0) & np.isfinite(t)):
        raise ValueError("periods must be a non-empty 1-D sequence of finite periods > 0 s")
    return acc, dt, t


@dataclass(frozen=True)
class ResponseHistory:
    """Response at every sample, arrays (P, N): relative displacement u (m), relative velocity
    u̇ (m/s) and absolute acceleration ü + a_g = −(2ζωu̇ + ω²u) (m/s²)."""

    displacement: np.ndarray
    velocity: np.ndarray
    absolute_acceleration: np.ndarray


def response_history(acceleration, time_step, periods, damping: float = 0.05) -> ResponseHistory:
    """Exact response of oscillators of ``periods`` (s) at every sample of the record.

    The oscillators start at rest at the first sample; the record is piecewise linear between
    samples (Nigam & Jennings 1969). Memory is 3 × P × N floats: for spectra use
    :func:`response_spectrum`, which keeps only the peaks.
    """
    acc, dt, t = _validate(acceleration, time_step, periods)
    zeta = _check_damping(damping)
    out = np.empty((t.size, 3, acc.size))
    for p0, b0, tile, _ in _chunks(acc, dt, _2PI / t, zeta):
        g, _, n, nb = tile.shape
        start = b0 * n
        stop = min(acc.size, start + n * nb)
        values = tile.transpose(0, 1, 3, 2).reshape(g, 3, n * nb)
        out[p0 : p0 + g, :, start:stop] = values[:, :, : stop - start]
    return ResponseHistory(out[:, 0], out[:, 1], out[:, 2])


def free_vibration_peak(y0, y0_rate, omega, zeta: float):
    """max_{t ≥ 0} |y(t)| of damped free vibration y'' + 2ζωy' + ω²y = 0, y(0) = y0, y'(0) = ẏ0.

    Exact: y = e^(−αt)(y0 cos ω_d t + B sin ω_d t), B = (ẏ0 + αy0)/ω_d. Its extrema (y' = 0)
    are at ω_d t = θ1 + kπ, where θ1 ∈ (0, π] solves ẏ0 cos θ = (αB + ω_d y0) sin θ, and their
    magnitudes decrease with k by e^(−απ/ω_d); so the maximum is max(|y0|, |y(θ1/ω_d)|).
    (Undamped: the amplitude √(y0² + (ẏ0/ω)²).) Vectorised.
    """
    y0 = np.asarray(y0, dtype=float)
    rate = np.asarray(y0_rate, dtype=float)
    omega = np.asarray(omega, dtype=float)
    alpha = zeta * omega
    omega_d = omega * math.sqrt(1.0 - zeta * zeta)
    b = (rate + alpha * y0) / omega_d
    theta = np.mod(np.arctan2(rate, alpha * b + omega_d * y0), math.pi)
    theta = np.where(theta == 0.0, math.pi, theta)
    first = np.exp(-alpha * theta / omega_d) * np.abs(y0 * np.cos(theta) + b * np.sin(theta))
    return np.maximum(np.abs(y0), first)


#: Largest subdivision of a step used by ``steps_per_period``.
MAX_SUBDIVISION = 64


def subdivide(acceleration, factor: int):
    """The same piecewise-linear record sampled ``factor`` times more finely (exact: linear
    interpolation of a piecewise-linear function reproduces it)."""
    acc = np.asarray(acceleration, dtype=float)
    if int(factor) != factor or factor < 1:
        raise ValueError(f"subdivision factor must be an integer >= 1, got {factor!r}")
    if factor == 1:
        return acc
    frac = np.arange(factor) / factor
    fine = (acc[:-1, None] + (acc[1:] - acc[:-1])[:, None] * frac[None, :]).ravel()
    return np.append(fine, acc[-1])


def subdivision_factors(time_step: float, periods, steps_per_period: float) -> np.ndarray:
    """The subdivision of the steps for each period with ``steps_per_period`` = k: the smallest
    power of two m ≤ :data:`MAX_SUBDIVISION` with Δt/m ≤ T/k (1 where T ≥ k·Δt)."""
    if not steps_per_period > 0:
        raise ValueError(f"steps_per_period must be > 0, got {steps_per_period!r}")
    with np.errstate(over="ignore"):  # an overflow to inf is bounded below like any large need
        need = np.maximum(1.0, steps_per_period * time_step / np.asarray(periods, dtype=float))
    # bounded before the power of two is taken in floats: 2**ceil(log2(need)) in int64 wraps
    # to 0 for need beyond 2**63 (a time step of 1e15 s with periods from 1e-6 s)
    return np.exp2(np.ceil(np.log2(np.minimum(need, MAX_SUBDIVISION)))).astype(int)


@dataclass(frozen=True)
class ResponseSpectrum:
    """Elastic response spectra over ``periods`` (s) at damping ratio ``damping``.

    sd = max|u| (m, the paper's RSD); psv = ω·SD (m/s, RSV, Eq. 2b); psa = ω²·SD (m/s², RSA,
    Eq. 2c); sv = max|u̇| (m/s, true relative velocity); sa = max|ü + a_g| (m/s², absolute
    acceleration). ``free_vibration_governs`` marks periods whose SD peak is reached after the
    record ends (False everywhere when free vibration was excluded).
    """

    periods: np.ndarray
    damping: float
    sd: np.ndarray
    psv: np.ndarray
    psa: np.ndarray
    sv: np.ndarray
    sa: np.ndarray
    free_vibration_governs: np.ndarray


def _peaks(acc, dt: float, omega, zeta: float, free_vibration: bool):
    """Peaks of |u|, |u̇|, |ü + a_g| (each (P,)) and whether the free vibration gave the |u| peak."""
    p = omega.size
    hi = np.zeros((p, 3))
    lo = np.zeros((p, 3))
    end = np.empty((p, 2))
    for p0, _, tile, valid in _chunks(acc, dt, omega, zeta):
        g = tile.shape[0]
        if valid is not None:
            end[p0 : p0 + g] = tile[:, :2, valid - 1, -1]
            tile[:, :, valid:, -1] = 0.0  # padding beyond the record (0 never raises a peak)
        flat = tile.reshape(g, 3, -1)
        np.maximum(hi[p0 : p0 + g], flat.max(axis=2), out=hi[p0 : p0 + g])
        np.minimum(lo[p0 : p0 + g], flat.min(axis=2), out=lo[p0 : p0 + g])
    peaks = np.maximum(hi, -lo)
    governs = np.zeros(p, dtype=bool)
    if free_vibration:
        u, v = end[:, 0], end[:, 1]
        a2, w2 = 2.0 * zeta * omega, omega * omega
        absolute = -(a2 * v + w2 * u)  # = u̇' after the end, where a_g = 0
        after = np.stack(
            [
                free_vibration_peak(u, v, omega, zeta),
                free_vibration_peak(v, absolute, omega, zeta),
                free_vibration_peak(absolute, -(a2 * absolute + w2 * v), omega, zeta),
            ],
            axis=1,
        )
        governs = after[:, 0] > peaks[:, 0]
        peaks = np.maximum(peaks, after)
    return peaks, governs


def response_spectrum(
    acceleration,
    time_step,
    periods,
    damping: float = 0.05,
    *,
    free_vibration: bool = True,
    steps_per_period: float | None = None,
) -> ResponseSpectrum:
    """Response spectra of a ground acceleration record (m/s², uniform ``time_step`` in s).

    The record is piecewise linear between its samples and zero after the last one; the
    oscillators start at rest. The response is exact at the samples (Nigam & Jennings 1969);
    with ``free_vibration`` (default) the exact peak of the free vibration after the record
    is included. Peaks are taken at the samples; with ``steps_per_period`` = k, each period
    T < k·Δt is evaluated on the record with its steps subdivided by the smallest power of
    two m (≤ :data:`MAX_SUBDIVISION`) with Δt/m ≤ T/k — the same input, so still exact, with
    peaks searched k times per period (sampled-peak error below about (π/k)²/2).

    Vectorised: the recursion is unrolled over blocks of 16 steps into matrix products
    (:func:`_kernels`), block-start states come from one complex scalar recursion over the
    blocks for all periods at once, and the response is evaluated in tiles of periods × blocks
    of about 10⁵ values; periods needing the same subdivision are evaluated together.
    """
    acc, dt, t = _validate(acceleration, time_step, periods)
    zeta = _check_damping(damping)
    omega = _2PI / t
    factor = np.ones(t.size, dtype=int)
    if steps_per_period is not None:
        factor = subdivision_factors(dt, t, steps_per_period)
    peaks = np.empty((t.size, 3))
    governs = np.empty(t.size, dtype=bool)
    for m in np.unique(factor):
        sel = factor == m
        peaks[sel], governs[sel] = _peaks(subdivide(acc, int(m)), dt / m, omega[sel], zeta, free_vibration)
    sd = peaks[:, 0]
    return ResponseSpectrum(
        periods=t,
        damping=zeta,
        sd=sd,
        psv=spectrum.rsv_from_rsd(sd, t),
        psa=spectrum.rsa_from_rsd(sd, t),
        sv=peaks[:, 1],
        sa=peaks[:, 2],
        free_vibration_governs=governs,
    )


# ---------------------------------------------------------------------------------------
# Period grids
# ---------------------------------------------------------------------------------------

SPACINGS = ("log", "linear")


def period_grid(start: float, stop: float, count: int, spacing: str = "log") -> np.ndarray:
    """Periods T_i, i = 0 … n−1: "log" T_i = from·(to/from)^(i/(n−1)); "linear"
    T_i = from + i·(to − from)/(n−1). Requires 0 < from < to and n ≥ 2."""
    if not (0.0 < start < stop and math.isfinite(stop)):
        raise ValueError(f"period grid needs 0 < from < to, got from = {start:g} s, to = {stop:g} s")
    if int(count) != count or count < 2:
        raise ValueError(f"period grid needs an integer count >= 2, got {count!r}")
    i = np.arange(int(count)) / (count - 1)
    if spacing == "log":
        grid = start * (stop / start) ** i
    elif spacing == "linear":
        grid = start + i * (stop - start)
    else:
        raise ValueError(f"period spacing must be one of {', '.join(SPACINGS)}, got {spacing!r}")
    grid[-1] = stop
    return grid


# ---------------------------------------------------------------------------------------
# Ground motion of the piecewise-linear record
# ---------------------------------------------------------------------------------------

BASELINES = ("none", "linear", "quadratic")


def baseline_correction(acceleration, time_step, method: str = "none"):
    """Acceleration with a polynomial velocity baseline removed; returns (corrected, coefficients).

    The ground velocity v(t_n) (trapezoid rule, v(0) = 0) is fitted by least squares over the
    samples t_n = nΔt with a polynomial through the origin, and its derivative is subtracted
    from the acceleration, so the corrected velocity is exactly v(t_n) − v_b(t_n):

    * ``none``: no change, coefficients ();
    * ``linear``: v_b = c1·t, i.e. a constant c1 subtracted from the acceleration;
    * ``quadratic``: v_b = c1·t + c2·t², i.e. c1 + 2·c2·t subtracted from the acceleration.
    """
    acc, dt = _record(acceleration, time_step)
    if method not in BASELINES:
        raise ValueError(f"baseline must be one of {', '.join(BASELINES)}, got {method!r}")
    if method == "none":
        return acc.copy(), ()
    t = np.arange(acc.size) * dt
    velocity = _velocity(acc, dt)
    powers = 1 if method == "linear" else 2
    basis = np.stack([t**k for k in range(1, powers + 1)], axis=1)
    coefficients, *_ = np.linalg.lstsq(basis, velocity, rcond=None)
    slope = sum(k * c * t ** (k - 1) for k, c in enumerate(coefficients, start=1))
    return acc - slope, tuple(float(c) for c in coefficients)


def _velocity(acc, dt: float):
    v = np.empty(acc.size)
    v[0] = 0.0
    np.cumsum(0.5 * dt * (acc[:-1] + acc[1:]), out=v[1:])
    return v


@dataclass(frozen=True)
class GroundMotion:
    """Ground velocity (m/s) and displacement (m) at the samples, and the peaks of the
    piecewise-linear record: PGA (m/s²), PGV (m/s), PGD (m) — the largest absolute values,
    extrema inside a step included — terminal velocity v(t_N) and final displacement d(t_N)."""

    velocity: np.ndarray
    displacement: np.ndarray
    pga: float
    pgv: float
    pgd: float
    terminal_velocity: float
    final_displacement: float


def ground_motion(acceleration, time_step) -> GroundMotion:
    """Exact integration of a piecewise-linear ground acceleration from rest (v = d = 0 at t0).

    Over a step of length Δt with a(s) = a_n + (a_{n+1} − a_n)s/Δt: v(s) = v_n + a_n s +
    (a_{n+1} − a_n)s²/(2Δt) (trapezoid rule at s = Δt) and d(s) = d_n + v_n s + a_n s²/2 +
    (a_{n+1} − a_n)s³/(6Δt) (at s = Δt: d_n + v_nΔt + Δt²(2a_n + a_{n+1})/6). Peaks of |v|
    inside a step are where a changes sign, those of |d| at the roots of v(s) in (0, Δt).

    The record is integrated divided by the power of two nearest above its peak (exact: the
    results are those of the record as given, to the last bit), so that the products and
    squares below neither underflow for a tiny record nor overflow for a huge one.
    """
    acc, dt = _record(acceleration, time_step)
    scale = math.ldexp(1.0, math.frexp(float(np.max(np.abs(acc))))[1])
    motion = _ground_motion(acc / scale, dt)
    return GroundMotion(
        velocity=motion.velocity * scale,
        displacement=motion.displacement * scale,
        pga=motion.pga * scale,
        pgv=motion.pgv * scale,
        pgd=motion.pgd * scale,
        terminal_velocity=motion.terminal_velocity * scale,
        final_displacement=motion.final_displacement * scale,
    )


def _ground_motion(acc: np.ndarray, dt: float) -> GroundMotion:
    a0, a1 = acc[:-1], acc[1:]
    v = _velocity(acc, dt)
    d = np.empty(acc.size)
    d[0] = 0.0
    np.cumsum(v[:-1] * dt + dt * dt * (2.0 * a0 + a1) / 6.0, out=d[1:])
    v0, d0 = v[:-1], d[:-1]
    slope = (a1 - a0) / dt
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # velocity extremum inside a step: a(s*) = 0 with a_n, a_{n+1} of opposite signs
        crossing = np.sign(a0) * np.sign(a1) < 0.0  # signs, not a0·a1 (which underflows to 0)
        s_v = np.where(crossing, -a0 / np.where(crossing, slope, 1.0), 0.0)
        v_inner = np.where(crossing, v0 + 0.5 * a0 * s_v, 0.0)
        # displacement extrema inside a step: roots of v0 + a0 s + slope s²/2 = 0 in (0, Δt)
        c2, c1, c0 = 0.5 * slope, a0, v0
        disc = c1 * c1 - 4.0 * c2 * c0
        root = np.sqrt(np.where(disc >= 0.0, disc, 0.0))
        q = -0.5 * (c1 + np.where(c1 >= 0.0, root, -root))
        quadratic = (c2 != 0.0) & (disc >= 0.0)
        r1 = np.where(quadratic, q / c2, np.where(c1 != 0.0, -c0 / c1, np.nan))
        r2 = np.where(quadratic & (q != 0.0), c0 / q, np.nan)
        d_inner = np.zeros_like(d0)
        for r in (r1, r2):
            inside = (r > 0.0) & (r < dt)
            s = np.where(inside, r, 0.0)
            value = d0 + v0 * s + 0.5 * a0 * s * s + slope * s**3 / 6.0
            d_inner = np.maximum(d_inner, np.where(inside, np.abs(value), 0.0))
    return GroundMotion(
        velocity=v,
        displacement=d,
        pga=float(np.max(np.abs(acc))),
        pgv=float(max(np.max(np.abs(v)), np.max(np.abs(v_inner)))),
        pgd=float(max(np.max(np.abs(d)), np.max(d_inner))),
        terminal_velocity=float(v[-1]),
        final_displacement=float(d[-1]),
    )


# ---------------------------------------------------------------------------------------
# Tri-linear A–V–D fit (unified model, Sec. 2 and 3)
# ---------------------------------------------------------------------------------------

#: Plateau rule: a displacement plateau exists in range when SD grows no faster than T^0.5
#: over the last octave of the grid (the paper's ground pulse: about T^0.15; its collision
#: pulse: about T^1.0).
PLATEAU_EXPONENT = 0.5


@formula(
    ref=Ref(PAPER, "Eq. (2b) at the second corner period"),
    latex=r"T_2 = \frac{2\pi\,D_{max}}{V_{max}}",
    subst=r"\frac{2\pi \times <dmax>}{<vmax>}",
    units={"dmax": "m", "vmax": "m/s"},
    result_unit="s",
)
def corner_period_2(dmax, vmax):
    """Second corner period T2 (s) where the velocity plateau Vmax (m/s) meets Dmax (m)."""
    return _2PI * dmax / vmax


@formula(
    ref=Ref(PAPER, "Sec. 3 (displacement plateau over the last octave)"),
    latex=r"p = \frac{\ln\left(SD(T_{max}) / SD(T_{max}/2)\right)}{\ln 2}",
    subst=r"\frac{\ln\left(<sd_end> / <sd_half>\right)}{\ln 2}",
    units={"sd_end": "m", "sd_half": "m"},
    result_unit="",
)
def octave_exponent(sd_end, sd_half):
    """Growth exponent p of SD ∝ T^p between T_max/2 and T_max."""
    return math.log(sd_end / sd_half) / math.log(2.0)


def last_octave(periods, sd) -> tuple[float, float, float]:
    """(T_max, SD(T_max), SD(T_max/2)) of a spectrum; SD(T_max/2) interpolated linearly in
    log T – log SD between the grid periods around it. The grid must reach down to T_max/2."""
    t, s = _sorted(periods, sd)
    t_max, t_half = t[-1], 0.5 * t[-1]
    if t[0] > t_half * (1.0 + 1e-12):
        raise ValueError(
            f"the period grid must span at least one octave to judge the displacement plateau "
            f"(from <= {t_half:g} s for to = {t_max:g} s)"
        )
    if np.any(s <= 0.0):
        raise ValueError("spectral displacements must be > 0 to judge the displacement plateau")
    half = float(np.exp(np.interp(math.log(t_half), np.log(t), np.log(s))))
    return float(t_max), float(s[-1]), half


def _sorted(periods, values):
    t = np.asarray(periods, dtype=float)
    order = np.argsort(t)
    return t[order], np.asarray(values, dtype=float)[order]


@dataclass(frozen=True)
class TrilinearFit:
    """Tri-linear A–V–D parameters of a computed spectrum (unified model, Sec. 2–3).

    amax (m/s²) = max PSA, vmax (m/s) = max PSV, dmax (m) = max SD over the grid, at periods
    period_amax, period_vmax, period_dmax; t1 = 2π·Vmax/Amax, t2 = 2π·Dmax/Vmax (s).
    ``displacement_plateau`` is False when SD grows faster than T^:data:`PLATEAU_EXPONENT`
    over the last octave (``octave_exponent``); then dmax, period_dmax and t2 are None
    (T2 beyond the period range).
    """

    amax: float
    vmax: float
    dmax: float | None
    t1: float
    t2: float | None
    period_amax: float
    period_vmax: float
    period_dmax: float | None
    octave_exponent: float
    displacement_plateau: bool

    def as_trilinear(self) -> spectrum.TrilinearSpectrum:
        """The fitted model as Eq. (1a)–(1c) coefficients (model "fit"; SI as in
        :class:`~actions_cli.mechanics.spectrum.TrilinearSpectrum`); without a displacement
        plateau T2, Dmax and C3 are infinite (the constant-velocity branch runs on)."""
        c1 = self.amax
        c2 = spectrum.coefficient_c2(c1, self.t1)
        t2 = math.inf if self.t2 is None else self.t2
        return spectrum.TrilinearSpectrum(
            model="fit",
            amax=c1,
            vmax=self.vmax,
            dmax=math.inf if self.dmax is None else self.dmax,
            t1=self.t1,
            t2=t2,
            c1=c1,
            c2=c2,
            c3=spectrum.coefficient_c3(c2, t2),
        )


def trilinear_fit(periods, sd, psv, psa) -> TrilinearFit:
    """Tri-linear fit of spectra on a period grid (unified model, Sec. 2 (i)–(iii) and Sec. 3).

    Amax = max PSA, Vmax = max PSV, Dmax = max SD; T1 = 2π·Vmax/Amax (Eq. 2a,
    :func:`~actions_cli.mechanics.spectrum.corner_period_1`), T2 = 2π·Dmax/Vmax (Eq. 2b,
    :func:`corner_period_2`). No displacement plateau in range — Dmax and T2 None — when
    SD(T_max)/SD(T_max/2) > 2^0.5 (:data:`PLATEAU_EXPONENT`, :func:`last_octave`).
    T1 ≤ T2 always holds, since PSV² = PSA·SD at every period.
    """
    t, s = _sorted(periods, sd)
    _, v = _sorted(periods, psv)
    _, a = _sorted(periods, psa)
    ia, iv, i_d = int(np.argmax(a)), int(np.argmax(v)), int(np.argmax(s))
    amax, vmax = float(a[ia]), float(v[iv])
    _, sd_end, sd_half = last_octave(t, s)
    p = float(octave_exponent(sd_end, sd_half))
    plateau = p <= PLATEAU_EXPONENT
    dmax = float(s[i_d]) if plateau else None
    return TrilinearFit(
        amax=amax,
        vmax=vmax,
        dmax=dmax,
        t1=float(spectrum.corner_period_1(vmax, amax)),
        t2=float(corner_period_2(dmax, vmax)) if plateau else None,
        period_amax=float(t[ia]),
        period_vmax=float(t[iv]),
        period_dmax=float(t[i_d]) if plateau else None,
        octave_exponent=p,
        displacement_plateau=plateau,
    )


# ---------------------------------------------------------------------------------------
# Pulses (unified model, Sec. 3, Figures 2 and 4)
# ---------------------------------------------------------------------------------------

#: Sampling rule of the smooth pulses: at least this many steps over the pulse …
PULSE_MIN_STEPS = 400
#: … and at least this many steps per shortest period of the spectrum.
PULSE_STEPS_PER_PERIOD = 20


def pulse_steps(duration: float, shortest_period: float) -> int:
    """Steps over a pulse: n = max(400, ⌈20·t_d/T_min⌉), so Δt = t_d/n ≤ t_d/400 and ≤ T_min/20.

    Linear interpolation of a sine-shaped acceleration with 400 steps per pulse departs from it
    by less than (π/400)²/2 ≈ 3e-5 of its peak (the spectra converge as 1/n², see the tests);
    20 steps per period bound the error of peaks read at samples by about (π/20)²/2 ≈ 1.2 %
    (less with ``steps_per_period`` in :func:`response_spectrum`)."""
    if not (duration > 0.0 and shortest_period > 0.0):
        raise ValueError("pulse duration and shortest period must be > 0 s")
    return max(PULSE_MIN_STEPS, math.ceil(PULSE_STEPS_PER_PERIOD * duration / shortest_period - 1e-9))


@dataclass(frozen=True)
class Pulse:
    """A pulse sampled as a piecewise-linear record: ``acceleration`` (m/s²) at t = nΔt,
    n = 0 … steps (the last sample at the pulse's end), zero after it."""

    acceleration: np.ndarray
    time_step: float
    duration: float


def _pulse_times(duration: float, steps: int):
    if not duration > 0.0:
        raise ValueError(f"pulse duration must be > 0 s, got {duration!r}")
    if int(steps) != steps or steps < 1:
        raise ValueError(f"pulse steps must be an integer >= 1, got {steps!r}")
    return np.arange(int(steps) + 1) * (duration / steps), duration / steps


@formula(
    ref=Ref(PAPER, "Sec. 3, Figure 2 (ground pulse d = D(t/t_d − sin(2πt/t_d)/2π))"),
    latex=r"PGA = \frac{2\pi D}{t_d^2}",
    subst=r"\frac{2\pi \times <displacement>}{<duration>^2}",
    units={"displacement": "m", "duration": "s"},
    result_unit="m/s^2",
)
def ground_pulse_peak_acceleration(displacement, duration):
    """Peak acceleration (m/s²) of the paper's ground pulse of translation D (m) in t_d (s)."""
    return _2PI * displacement / duration**2


@formula(
    ref=Ref(PAPER, "Sec. 3, Figure 2 (ground pulse d = D(t/t_d − sin(2πt/t_d)/2π))"),
    latex=r"PGV = \frac{2D}{t_d}",
    subst=r"\frac{2 \times <displacement>}{<duration>}",
    units={"displacement": "m", "duration": "s"},
    result_unit="m/s",
    display="mm/s",
)
def ground_pulse_peak_velocity(displacement, duration):
    """Peak velocity (m/s) of the paper's ground pulse (at t = t_d/2)."""
    return 2.0 * displacement / duration


def ground_displacement_pulse(displacement: float, duration: float, steps: int) -> Pulse:
    """The paper's ground pulse (Sec. 3, Figure 2): d = D(t/t_d − sin(2πt/t_d)/(2π)).

    v = (D/t_d)(1 − cos 2πt/t_d), a = (2πD/t_d²) sin(2πt/t_d) for 0 ≤ t ≤ t_d: one full sine of
    acceleration, zero terminal velocity, permanent translation D. Sampled at t_d/steps."""
    t, dt = _pulse_times(duration, steps)
    acc = ground_pulse_peak_acceleration(displacement, duration) * np.sin(_2PI * t / duration)
    acc[-1] = 0.0
    return Pulse(acc, dt, float(duration))


@formula(
    ref=Ref(PAPER, "Sec. 3, Figure 4 (collision pulse: half-sine acceleration)"),
    latex=r"V_T = \frac{2 A t_d}{\pi}",
    subst=r"\frac{2 \times <amplitude> \times <duration>}{\pi}",
    units={"amplitude": "m/s^2", "duration": "s"},
    result_unit="m/s",
    display="mm/s",
)
def half_sine_terminal_velocity(amplitude, duration):
    """Terminal velocity (m/s) of a half-sine acceleration pulse of amplitude A over t_d."""
    return 2.0 * amplitude * duration / math.pi


@formula(
    ref=Ref(PAPER, "Sec. 3, Figure 4 (collision pulse: half-sine acceleration)"),
    latex=r"A = \frac{\pi V_T}{2 t_d}",
    subst=r"\frac{\pi \times <terminal_velocity>}{2 \times <duration>}",
    units={"terminal_velocity": "m/s", "duration": "s"},
    result_unit="m/s^2",
)
def half_sine_amplitude(terminal_velocity, duration):
    """Amplitude (m/s²) of the half-sine pulse that ends at terminal velocity V_T (m/s)."""
    return math.pi * terminal_velocity / (2.0 * duration)


def half_sine_pulse(
    duration: float, steps: int, *, amplitude: float | None = None, terminal_velocity: float | None = None
) -> Pulse:
    """Half-sine acceleration a = A sin(πt/t_d), 0 ≤ t ≤ t_d (the paper's collision pulse,
    Figure 4), given A or its terminal velocity V_T = 2At_d/π (exactly one of them)."""
    if (amplitude is None) == (terminal_velocity is None):
        raise ValueError("give exactly one of amplitude and terminal_velocity")
    if amplitude is None:
        amplitude = half_sine_amplitude(terminal_velocity, duration)
    t, dt = _pulse_times(duration, steps)
    acc = amplitude * np.sin(math.pi * t / duration)
    acc[0] = acc[-1] = 0.0
    return Pulse(acc, dt, float(duration))


def rectangular_pulse(amplitude: float, duration: float, steps: int = 1) -> Pulse:
    """Constant acceleration A for 0 ≤ t ≤ t_d, zero after: represented exactly for any number
    of steps (constant between samples; the drop to zero at t_d is the end of the record,
    after which :func:`response_spectrum` continues with exact free vibration). More steps
    only refine where peaks are read during the pulse."""
    t, dt = _pulse_times(duration, steps)
    return Pulse(np.full(t.size, float(amplitude)), dt, float(duration))


# --- the ratios the paper discusses (Sec. 3), and a spectrum against the code's ----------------------


@formula(
    ref=Ref(PAPER, "Sec. 3 (ground pulse: Vmax about 1.3 PGV; 1.8 PGV in the code model)"),
    latex=r"\frac{V_{max}}{PGV}",
    subst=r"\frac{<vmax>}{<pgv>}",
    units={"vmax": "m/s", "pgv": "m/s"},
    result_unit="",
    show={"vmax": "mm/s", "pgv": "mm/s"},
)
def velocity_amplification(vmax, pgv):
    """Vmax/PGV: the velocity plateau over the peak ground velocity."""
    return vmax / pgv


@formula(
    ref=Ref(PAPER, "Sec. 3 (ground pulse: Dmax consistent with the ground translation)"),
    latex=r"\frac{D_{max}}{PGD}",
    subst=r"\frac{<dmax>}{<pgd>}",
    units={"dmax": "m", "pgd": "m"},
    result_unit="",
    show={"dmax": "mm", "pgd": "mm"},
)
def displacement_amplification(dmax, pgd):
    """Dmax/PGD: the displacement plateau over the peak ground displacement."""
    return dmax / pgd


@formula(
    ref=Ref(PAPER, "Sec. 3 (collision pulse: Vmax consistent with the terminal velocity)"),
    latex=r"\frac{V_{max}}{V_T}",
    subst=r"\frac{<vmax>}{<vt>}",
    units={"vmax": "m/s", "vt": "m/s"},
    result_unit="",
    show={"vmax": "mm/s", "vt": "mm/s"},
)
def terminal_velocity_ratio(vmax, vt):
    """Vmax/V_T: the velocity plateau over the pulse's terminal velocity."""
    return vmax / vt


@formula(
    ref=Ref(PAPER, "Sec. 3 (collision pulse: contact force normalised by the target mass)"),
    latex=r"a_{max} = \frac{P_{max}}{M}",
    subst=r"\frac{<pmax>}{<M>}",
    units={"pmax": "N", "M": "kg"},
    result_unit="m/s^2",
)
def collision_peak_acceleration(pmax, M):
    """Peak acceleration (m/s²) of the collision pulse: peak contact force over target mass."""
    return pmax / M


@formula(
    ref=Cite(
        "Ratio of the computed spectrum to ",
        Ref(AS1170_4, "Cl 6.4", numbered=False),
        " (both 5 % damping when ζ = 5 %)",
    ),
    latex=r"\frac{RSA}{RSA_{code}}",
    subst=r"\frac{<rsa>}{<rsa_code>}",
    units={"rsa": "m/s^2", "rsa_code": "m/s^2"},
    result_unit="",
    show={"rsa": "g0", "rsa_code": "g0"},
)
def code_ratio(rsa, rsa_code):
    """Record (or pulse) spectral ordinate over the code's at the same period."""
    return rsa / rsa_code
