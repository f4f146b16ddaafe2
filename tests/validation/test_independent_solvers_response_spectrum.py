"""Response spectra of records and pulses, ground motion and the tri-linear fit (unified model, Sec. 3).

Independent numbers only: closed forms derived in the comments, scipy.signal.lsim (matrix
exponential with linear interpolation of the input), the peer library eqsig (Nigam & Jennings
recursion, `pseudo_response_spectra` / `true_response_spectra`), 80-bit long-double closed
forms, dense evaluation of the exact polynomials, and the observations of the paper's
Section 3 (Figures 2–6). g = 9.80665 m/s².
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from actions_cli.mechanics import response_spectrum as rs
from actions_cli.mechanics import spectrum as sp

G = 9.80665
DATA = Path(__file__).parents[1] / "data"
DT_RECORD = 0.01


def synthetic_record() -> np.ndarray:
    """tests/data/synthetic_record.txt (m/s², Δt = 0.01 s), read with numpy, not the reader."""
    t, a = np.loadtxt(DATA / "synthetic_record.txt").T
    assert np.allclose(np.diff(t), DT_RECORD)
    return a


def random_record(n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).standard_normal(n)


def damped_peak_factor(zeta: float) -> float:
    """Peak of (1/ω_d)e^(−ζωt) sin(ω_d t) times ω: first peak at tan(ω_d t) = √(1−ζ²)/ζ,
    value exp(−ζ/√(1−ζ²)·atan(√(1−ζ²)/ζ)) (1 for ζ = 0)."""
    if zeta == 0.0:
        return 1.0
    r = math.sqrt(1.0 - zeta * zeta)
    return math.exp(-zeta / r * math.atan2(r, zeta))


# ---------------------------------------------------------------------------------------
# The exact recursion against independent integrators
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.5])
def test_history_matches_lsim_first_order_hold(zeta):
    from scipy import signal

    acc = random_record(300, 1)
    dt = 0.01
    t = np.arange(acc.size) * dt
    periods = np.array([0.013, 0.03, 0.2, 1.0, 7.0])
    h = rs.response_history(acc, dt, periods, zeta)
    for i, period in enumerate(periods):
        w = 2 * math.pi / period
        system = signal.StateSpace(
            [[0.0, 1.0], [-w * w, -2 * zeta * w]],
            [[0.0], [-1.0]],
            [[1.0, 0.0], [0.0, 1.0], [-w * w, -2 * zeta * w]],
            np.zeros((3, 1)),
        )
        _, y, _ = signal.lsim(system, acc, t, interp=True)
        for k, got in enumerate((h.displacement[i], h.velocity[i], h.absolute_acceleration[i])):
            scale = np.max(np.abs(y[:, k]))
            np.testing.assert_allclose(got, y[:, k], rtol=0, atol=1e-9 * scale)


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.7])
@pytest.mark.parametrize("z", [0.9, 0.3, 0.05, 0.01])
def test_ramp_integrals_taylor_branch_against_long_double(zeta, z):
    # closed forms I1 = (1 − Φ00)/ω², I2 = (Δt − Φ01 − 2ζω I1)/ω² in 80-bit precision
    # (cancellation there costs ~1e-19/z³ ≤ 1e-13 relative at z = 0.01)
    dt = 0.01
    omega = z / dt
    ld = np.longdouble
    w, t, zt = ld(omega), ld(dt), ld(zeta)
    wd = w * np.sqrt(ld(1) - zt * zt)
    e = np.exp(-zt * w * t)
    s = np.sin(wd * t) / wd
    phi00 = e * (np.cos(wd * t) + zt * w * s)
    i1 = (ld(1) - phi00) / (w * w)
    i2 = (t - e * s - 2 * zt * w * i1) / (w * w)
    _, g0, g1 = rs.step_coefficients(np.array([omega]), zeta, dt)
    assert g1[0][0] == pytest.approx(float(-i2 / t), rel=1e-10)
    assert g1[1][0] == pytest.approx(float(-i1 / t), rel=1e-10)
    assert g0[0][0] == pytest.approx(float(-(i1 - i2 / t)), rel=1e-10)
    assert g0[1][0] == pytest.approx(float(-(e * s - i1 / t)), rel=1e-10)


def test_spectrum_is_the_peak_of_the_history():
    acc = random_record(1000, 2)
    periods = rs.period_grid(0.02, 5.0, 40)
    h = rs.response_history(acc, 0.005, periods, 0.05)
    s = rs.response_spectrum(acc, 0.005, periods, 0.05, free_vibration=False)
    np.testing.assert_allclose(s.sd, np.abs(h.displacement).max(axis=1), rtol=1e-14)
    np.testing.assert_allclose(s.sv, np.abs(h.velocity).max(axis=1), rtol=1e-14)
    np.testing.assert_allclose(s.sa, np.abs(h.absolute_acceleration).max(axis=1), rtol=1e-14)
    assert not s.free_vibration_governs.any()


# ---------------------------------------------------------------------------------------
# Closed forms
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("period", [0.2, 0.5, 1.0, 4.0, 8.0])
def test_rectangular_step_undamped(period):
    # u'' + ω²u = −A for 0 ≤ t ≤ τ from rest: u = −(A/ω²)(1 − cos ωt). For τ ≥ T/2 the peak
    # 2A/ω² is reached at t = T/2 (a sample here: Δt = 5e-4 s divides T/2 for T ≤ 1 s, and
    # T = 4 s has T/2 = τ, the last sample). For τ < T/2 the free vibration after τ has the
    # amplitude (A/ω²)·√((1 − cos ωτ)² + sin² ωτ) = (2A/ω²) sin(πτ/T).
    amplitude, tau = 0.5, 2.0
    pulse = rs.rectangular_pulse(amplitude, tau, steps=4000)
    s = rs.response_spectrum(pulse.acceleration, pulse.time_step, [period], 0.0)
    w2 = (2 * math.pi / period) ** 2
    expected = 2 * amplitude / w2 if tau >= period / 2 else 2 * amplitude / w2 * math.sin(math.pi * tau / period)
    assert s.sd[0] == pytest.approx(expected, rel=1e-10)
    assert s.psa[0] == pytest.approx(expected * w2, rel=1e-10)
    assert s.free_vibration_governs[0] == (tau < period / 2)


def half_sine_shock_sd(amplitude, tau, period):
    """Undamped SD of a half-sine a = A sin(πt/τ), 0 ≤ t ≤ τ (β = T/(2τ) ≠ 1):
    u = −A/(ω²(1 − β²))·(sin Ωt − β sin ωt), Ω = π/τ. Inside the pulse u' = 0 where
    cos Ωt = cos ωt: t = 2πk/(ω + Ω) and t = 2πk/(ω − Ω); after it the free vibration
    amplitude is (A/ω²)·2β|cos(π/(2β))|/|1 − β²|."""
    w = 2 * math.pi / period
    big = math.pi / tau
    beta = big / w
    scale = amplitude / (w * w * (1 - beta * beta))
    times = [2 * math.pi * k / (w + big) for k in range(1, 200)]
    if beta < 1:
        times += [2 * math.pi * k / (w - big) for k in range(1, 200)]
    inside = [abs(scale * (math.sin(big * t) - beta * math.sin(w * t))) for t in times if t <= tau]
    residual = amplitude / (w * w) * 2 * beta * abs(math.cos(math.pi / (2 * beta))) / abs(1 - beta * beta)
    return max([residual, *inside])


@pytest.mark.parametrize("period", [0.1, 0.3, 0.7, 1.5, 3.0, 10.0])
def test_half_sine_shock_spectrum_undamped(period):
    amplitude, tau = 0.2, 0.5
    pulse = rs.half_sine_pulse(tau, 20_000, amplitude=amplitude)
    s = rs.response_spectrum(pulse.acceleration, pulse.time_step, [period], 0.0)
    # 20 000 steps: interpolation error (π/20000)²/2 ≈ 1e-8, samples ≥ 4000 per period
    assert s.sd[0] == pytest.approx(half_sine_shock_sd(amplitude, tau, period), rel=2e-6)


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.2])
@pytest.mark.parametrize("period", [0.5, 2.0])
def test_impulse_limit(zeta, period):
    # a pulse much shorter than T delivers a velocity change I = Aτ: u = −(I/ω_d)e^(−ζωt)
    # sin ω_d t, so SD = (I/ω)·exp(−ζ/√(1−ζ²)·atan(√(1−ζ²)/ζ)). The finite duration τ = T/2000
    # changes this by about (πτ/T)²/6 ≈ 4e-7.
    impulse = 0.1
    tau = period / 2000
    pulse = rs.rectangular_pulse(impulse / tau, tau, steps=4)
    s = rs.response_spectrum(pulse.acceleration, pulse.time_step, [period], zeta)
    w = 2 * math.pi / period
    assert s.sd[0] == pytest.approx(impulse / w * damped_peak_factor(zeta), rel=2e-6)
    assert s.free_vibration_governs[0]


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.5, 0.95])
def test_free_vibration_peak_against_dense_evaluation(zeta):
    rng = np.random.default_rng(4)
    omega = rng.uniform(0.5, 50.0, 50)
    y0 = rng.standard_normal(50)
    rate = rng.standard_normal(50) * omega
    peak = rs.free_vibration_peak(y0, rate, omega, zeta)
    wd, a = omega * math.sqrt(1 - zeta * zeta), zeta * omega
    horizon = 12 * math.pi / wd if zeta < 0.9 else 12.0 / a
    t = np.linspace(0.0, 1.0, 100_001)[None, :] * horizon[:, None]
    y = np.exp(-a[:, None] * t) * (
        y0[:, None] * np.cos(wd[:, None] * t) + ((rate + a * y0) / wd)[:, None] * np.sin(wd[:, None] * t)
    )
    dense = np.abs(y).max(axis=1)
    assert np.all(peak >= dense * (1 - 1e-12))
    np.testing.assert_allclose(peak, dense, rtol=1e-6)


def test_free_vibration_undamped_is_the_amplitude():
    assert rs.free_vibration_peak(0.3, 0.4 * 2.0, 2.0, 0.0) == pytest.approx(0.5, rel=1e-14)


# ---------------------------------------------------------------------------------------
# Peer library: eqsig (Nigam & Jennings)
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("zeta", [0.02, 0.05, 0.10])
def test_against_eqsig_on_the_synthetic_record(zeta):
    eqsig_sdof = pytest.importorskip("eqsig.sdof")
    acc = synthetic_record()
    # from 6Δt up: eqsig replaces PSA by the PGA below 6Δt; eqsig takes peaks at the samples
    # only, so the free vibration after the record is excluded here
    periods = rs.period_grid(0.06, 10.0, 120)
    ours = rs.response_spectrum(acc, DT_RECORD, periods, zeta, free_vibration=False)
    sd, psv, psa = eqsig_sdof.pseudo_response_spectra(acc, DT_RECORD, periods, zeta)
    np.testing.assert_allclose(ours.sd, sd, rtol=1e-6)
    np.testing.assert_allclose(ours.psv, psv, rtol=1e-6)
    np.testing.assert_allclose(ours.psa, psa, rtol=1e-6)
    _, sv, sa = eqsig_sdof.true_response_spectra(acc, DT_RECORD, periods, zeta)
    np.testing.assert_allclose(ours.sv, sv, rtol=1e-6)
    np.testing.assert_allclose(ours.sa, sa, rtol=1e-6)


def test_free_vibration_peak_against_eqsig_with_a_long_quiet_tail():
    # the record cut at 8 s (in its strong motion) and brought to zero in one more step — for
    # eqsig followed by 60 s of zeros, which samples the free vibration every 0.01 s: never
    # above the exact peak, and below it by at most about (πΔt/T)²/2 (≤ 5e-4 here)
    eqsig_sdof = pytest.importorskip("eqsig.sdof")
    acc = np.append(synthetic_record()[:801], 0.0)
    periods = rs.period_grid(1.0, 10.0, 30)
    ours = rs.response_spectrum(acc, DT_RECORD, periods, 0.05)
    assert ours.free_vibration_governs.any()
    padded = np.concatenate([acc, np.zeros(6000)])
    sd, _, _ = eqsig_sdof.pseudo_response_spectra(padded, DT_RECORD, periods, 0.05)
    assert np.all(sd <= ours.sd * (1 + 1e-8))
    np.testing.assert_allclose(sd, ours.sd, rtol=5e-4)


# ---------------------------------------------------------------------------------------
# The paper's Section 3 observations
# ---------------------------------------------------------------------------------------

PAPER_GRID = dict(start=0.02, stop=10.0, count=200, spacing="log")


def pulse_spectrum(pulse):
    periods = rs.period_grid(**PAPER_GRID)
    s = rs.response_spectrum(pulse.acceleration, pulse.time_step, periods, 0.05, steps_per_period=20)
    return s, rs.ground_motion(pulse.acceleration, pulse.time_step), rs.trilinear_fit(periods, s.sd, s.psv, s.psa)


def test_paper_ground_pulse():
    # Sec. 3, Figures 2–3: the ground translates 25 mm in about 1 s; PGV 50 mm/s; corner
    # periods T1 ≈ 1 s and T2 ≈ 2 s; Vmax (65 mm/s) about 1.3·PGV; Dmax (22 mm) consistent with
    # the translation. The paper's "0.15 g" PGA matches 2πD/td² = 0.157 m/s² (0.016 g) of
    # this pulse, so it reads as m/s².
    pulse = rs.ground_displacement_pulse(0.025, 1.0, rs.pulse_steps(1.0, 0.02))
    _, ground, fit = pulse_spectrum(pulse)
    assert ground.pga == pytest.approx(2 * math.pi * 0.025, rel=1e-6)
    assert ground.pgv == pytest.approx(0.050, rel=1e-4)
    assert ground.pgd == pytest.approx(0.025, rel=1e-4)
    assert ground.terminal_velocity == pytest.approx(0.0, abs=1e-9)
    assert fit.displacement_plateau
    assert fit.t1 == pytest.approx(1.0, rel=0.1)
    assert fit.t2 == pytest.approx(2.0, rel=0.15)
    assert 1.2 <= fit.vmax / ground.pgv <= 1.45
    assert fit.dmax == pytest.approx(0.022, rel=0.1)
    assert fit.dmax < 0.025
    assert 0.05 <= fit.octave_exponent <= 0.3  # "about T^0.15" over the last octave


def test_paper_collision_pulse():
    # Sec. 3, Figures 4–5: a half-sine collision pulse of 0.5 s with terminal velocity
    # 60–65 mm/s; Vmax consistent with it; no displacement-controlled segment (T2 beyond the
    # range; SD grows about as T^1.0).
    pulse = rs.half_sine_pulse(0.5, rs.pulse_steps(0.5, 0.02), amplitude=0.2)
    _, ground, fit = pulse_spectrum(pulse)
    assert 0.060 <= ground.terminal_velocity <= 0.065
    assert not fit.displacement_plateau
    assert fit.dmax is None and fit.t2 is None and fit.period_dmax is None
    assert fit.octave_exponent == pytest.approx(1.0, abs=0.15)
    assert fit.vmax == pytest.approx(ground.terminal_velocity, rel=0.1)
    model = fit.as_trilinear()
    assert math.isinf(model.t2) and math.isinf(model.dmax)
    assert model.rsv(50.0) == pytest.approx(fit.vmax, rel=1e-12)  # velocity branch runs on


# ---------------------------------------------------------------------------------------
# Properties
# ---------------------------------------------------------------------------------------

records = st.lists(st.floats(-10.0, 10.0), min_size=3, max_size=120).map(np.array)
dampings = st.floats(0.0, 0.5)
periods_st = st.lists(st.floats(0.005, 20.0), min_size=1, max_size=6).map(np.array)
time_steps = st.floats(0.001, 0.05)


def rounding_floor(acc, periods):
    """Absolute rounding floors of (SD, velocity, acceleration) ordinates: 1e-12 of the natural
    scales max|a|/ω², max|a|/ω, max|a| (a sampled velocity can be ~0 when ωΔt is near 2πk)."""
    a = np.max(np.abs(acc)) + 1e-300
    w = 2 * math.pi / np.asarray(periods)
    return 1e-12 * a / w**2, 1e-12 * a / w, 1e-12 * a


@settings(max_examples=60, deadline=None)
@given(records, time_steps, periods_st, dampings, st.floats(-100.0, 100.0).filter(lambda k: abs(k) > 1e-3))
def test_linear_in_amplitude(acc, dt, periods, zeta, k):
    a = rs.response_spectrum(acc, dt, periods, zeta)
    b = rs.response_spectrum(k * acc, dt, periods, zeta)
    fd, fv, fa = rounding_floor(k * acc, periods)
    for x, y, floor in ((a.sd, b.sd, fd), (a.psv, b.psv, fv), (a.psa, b.psa, fa), (a.sv, b.sv, fv), (a.sa, b.sa, fa)):
        assert np.all(np.abs(y - abs(k) * x) <= 1e-9 * np.abs(y) + floor)


@settings(max_examples=60, deadline=None)
@given(records, time_steps, periods_st, dampings, st.floats(0.1, 10.0))
def test_unit_free_time_scaling(acc, dt, periods, zeta, lam):
    # t → λt with the same accelerations: u scales as λ², u̇ as λ, accelerations unchanged
    a = rs.response_spectrum(acc, dt, periods, zeta)
    b = rs.response_spectrum(acc, lam * dt, lam * periods, zeta)
    fd, fv, fa = rounding_floor(acc, lam * periods)
    for x, y, floor in ((lam**2 * a.sd, b.sd, fd), (lam * a.psv, b.psv, fv), (a.psa, b.psa, fa)):
        assert np.all(np.abs(y - x) <= 1e-8 * np.abs(y) + floor)
    for x, y, floor in ((lam * a.sv, b.sv, fv), (a.sa, b.sa, fa)):
        assert np.all(np.abs(y - x) <= 1e-8 * np.abs(y) + floor)


@settings(max_examples=60, deadline=None)
@given(records, time_steps, periods_st, dampings)
def test_nonnegative_and_pseudo_relations(acc, dt, periods, zeta):
    s = rs.response_spectrum(acc, dt, periods, zeta)
    w = 2 * math.pi / s.periods
    assert np.all(s.sd >= 0) and np.all(s.sv >= 0) and np.all(s.sa >= 0)
    np.testing.assert_allclose(s.psv, w * s.sd, rtol=1e-14)
    np.testing.assert_allclose(s.psa, w * w * s.sd, rtol=1e-14)
    without = rs.response_spectrum(acc, dt, periods, zeta, free_vibration=False)
    assert np.all(s.sd >= without.sd) and np.all(s.sv >= without.sv) and np.all(s.sa >= without.sa)


@settings(max_examples=60, deadline=None)
@given(records, time_steps, st.floats(0.02, 0.5))
def test_absolute_acceleration_tends_to_pga_for_rigid_oscillators(acc, dt, zeta):
    # T → 0: the oscillator moves with the ground, ü + a_g → a_g. The record starts from zero
    # (a sudden start would leave a decaying transient).
    acc = acc.copy()
    acc[0] = 0.0
    pga = np.max(np.abs(acc))
    s = rs.response_spectrum(acc, dt, [dt * 1e-3], zeta)
    assert s.sa[0] == pytest.approx(pga, rel=1e-3, abs=1e-12)
    assert s.psa[0] == pytest.approx(pga, rel=1e-3, abs=1e-12)


def test_short_and_long_periods_are_finite_and_stable():
    acc = random_record(500, 3)
    periods = np.array([1.3e-6, 1.7e-4, 3e-3, 0.017, 0.13, 13.0, 1.3e3, 1.3e5])
    for zeta in (0.0, 0.05, 0.9):
        s = rs.response_spectrum(acc, 0.01, periods, zeta)
        assert np.all(np.isfinite(s.sd)) and np.all(np.isfinite(s.sa)) and np.all(np.isfinite(s.sv))
        # very long periods: during the record the mass stays put, u ≈ −(ground displacement)
        # (afterwards the ground moves on at its terminal velocity, hence free_vibration=False)
        during = rs.response_spectrum(acc, 0.01, periods[-1:], zeta, free_vibration=False)
        assert during.sd[0] == pytest.approx(rs.ground_motion(acc, 0.01).pgd, rel=1e-3)


def test_subdivision_finds_the_peak_between_samples():
    # rectangle of 1 s sampled every 0.1 s, T = 0.25 s undamped: the peak 2A/ω² is at t = T/2 =
    # 0.125 s, between samples. steps_per_period = 64 subdivides by 32 (0.1/32 divides 0.125).
    pulse = rs.rectangular_pulse(1.0, 1.0, steps=10)
    exact = 2.0 / (2 * math.pi / 0.25) ** 2
    coarse = rs.response_spectrum(pulse.acceleration, pulse.time_step, [0.25], 0.0)
    fine = rs.response_spectrum(pulse.acceleration, pulse.time_step, [0.25], 0.0, steps_per_period=64)
    assert coarse.sd[0] < 0.99 * exact
    assert fine.sd[0] == pytest.approx(exact, rel=1e-10)
    long_period = rs.response_spectrum(pulse.acceleration, pulse.time_step, [0.25, 20.0], 0.0, steps_per_period=64)
    assert long_period.sd[0] == fine.sd[0]


def test_subdivided_record_is_the_same_record():
    acc = random_record(50, 5)
    fine = rs.subdivide(acc, 8)
    assert fine.size == 49 * 8 + 1
    np.testing.assert_array_equal(fine[::8], acc)
    a, b = rs.ground_motion(acc, 0.02), rs.ground_motion(fine, 0.02 / 8)
    assert b.terminal_velocity == pytest.approx(a.terminal_velocity, rel=1e-12, abs=1e-15)
    assert b.final_displacement == pytest.approx(a.final_displacement, rel=1e-11, abs=1e-15)
    assert b.pgv == pytest.approx(a.pgv, rel=1e-12)


def test_bad_inputs():
    with pytest.raises(ValueError, match="damping"):
        rs.response_spectrum([0.0, 1.0], 0.01, [1.0], 1.0)
    with pytest.raises(ValueError, match="damping"):
        rs.response_spectrum([0.0, 1.0], 0.01, [1.0], -0.01)
    with pytest.raises(ValueError, match="periods"):
        rs.response_spectrum([0.0, 1.0], 0.01, [0.0], 0.05)
    with pytest.raises(ValueError, match="time step"):
        rs.response_spectrum([0.0, 1.0], 0.0, [1.0], 0.05)
    with pytest.raises(ValueError, match="non-finite"):
        rs.response_spectrum([0.0, math.nan], 0.01, [1.0], 0.05)
    with pytest.raises(ValueError, match="at least 2"):
        rs.response_spectrum([1.0], 0.01, [1.0], 0.05)


# ---------------------------------------------------------------------------------------
# Ground motion
# ---------------------------------------------------------------------------------------


def test_ground_motion_by_hand():
    # a = 1 → −1 over Δt = 1 s: v(s) = s − s², peak 1/4 at s = 1/2 (inside the step), v(1) = 0;
    # d(s) = s²/2 − s³/3, d(1) = 1/6 (the trapezoid/cubic update: Δt²(2a0 + a1)/6 = 1/6)
    g = rs.ground_motion([1.0, -1.0], 1.0)
    assert g.pga == 1.0
    assert g.pgv == pytest.approx(0.25, rel=1e-15)
    assert g.terminal_velocity == 0.0
    assert g.pgd == pytest.approx(1 / 6, rel=1e-15)
    assert g.final_displacement == pytest.approx(1 / 6, rel=1e-15)


def test_ground_displacement_extremum_inside_a_step():
    # a = −2 → 4 over Δt = 1 s: v(s) = −2s + 3s², zero at s = 2/3; d(s) = −s² + s³, so
    # d(2/3) = −4/9 + 8/27 = −4/27 inside the step while d(1) = 0
    g = rs.ground_motion([-2.0, 4.0], 1.0)
    assert g.final_displacement == pytest.approx(0.0, abs=1e-15)
    assert g.pgd == pytest.approx(4 / 27, rel=1e-14)


@settings(max_examples=40, deadline=None)
@given(records, time_steps)
def test_ground_motion_against_dense_polynomials(acc, dt):
    g = rs.ground_motion(acc, dt)
    s = np.linspace(0.0, dt, 2001)
    v0 = d0 = 0.0
    vmax = dmax = 0.0
    for a0, a1 in itertools.pairwise(acc):
        slope = (a1 - a0) / dt
        v = v0 + a0 * s + slope * s**2 / 2
        d = d0 + v0 * s + a0 * s**2 / 2 + slope * s**3 / 6
        vmax, dmax = max(vmax, np.abs(v).max()), max(dmax, np.abs(d).max())
        v0, d0 = v[-1], d[-1]
    assert g.pgv >= vmax * (1 - 1e-12) and g.pgv == pytest.approx(vmax, rel=1e-6, abs=1e-300)
    assert g.pgd >= dmax * (1 - 1e-12) and g.pgd == pytest.approx(dmax, rel=1e-6, abs=1e-300)
    assert g.terminal_velocity == pytest.approx(v0, rel=1e-9, abs=1e-12 * max(vmax, 1e-300))
    assert g.final_displacement == pytest.approx(d0, rel=1e-9, abs=1e-12 * max(dmax, 1e-300))


def test_ground_pulse_integrates_to_its_closed_form():
    # v = (D/td)(1 − cos 2πt/td), d = D(t/td − sin(2πt/td)/(2π)); the trapezoid rule on the
    # 400-step samples errs by about (2π/400)²/12 ≈ 2e-5 of the peak
    d_, td = 0.025, 1.0
    pulse = rs.ground_displacement_pulse(d_, td, 400)
    g = rs.ground_motion(pulse.acceleration, pulse.time_step)
    t = np.arange(401) * pulse.time_step
    np.testing.assert_allclose(g.velocity, d_ / td * (1 - np.cos(2 * math.pi * t / td)), atol=5e-5 * 0.05)
    np.testing.assert_allclose(
        g.displacement, d_ * (t / td - np.sin(2 * math.pi * t / td) / (2 * math.pi)), atol=5e-5 * d_
    )
    assert rs.ground_pulse_peak_velocity(d_, td) == pytest.approx(0.05)
    assert rs.ground_pulse_peak_acceleration(d_, td) == pytest.approx(0.15708, rel=1e-5)


def test_baseline_definitions():
    acc = synthetic_record()
    t = np.arange(acc.size) * DT_RECORD
    v = rs.ground_motion(acc, DT_RECORD).velocity
    same, none = rs.baseline_correction(acc, DT_RECORD, "none")
    np.testing.assert_array_equal(same, acc)
    assert none == ()
    lin, (c1,) = rs.baseline_correction(acc, DT_RECORD, "linear")
    np.testing.assert_allclose(lin, acc - c1, rtol=0, atol=1e-15)
    v_lin = rs.ground_motion(lin, DT_RECORD).velocity
    np.testing.assert_allclose(v_lin, v - c1 * t, atol=1e-12)
    assert abs(np.dot(v_lin, t)) < 1e-9 * np.dot(np.abs(v), t)  # least squares: residual ⟂ t
    quad, (q1, q2) = rs.baseline_correction(acc, DT_RECORD, "quadratic")
    np.testing.assert_allclose(quad, acc - (q1 + 2 * q2 * t), atol=1e-15)
    v_quad = rs.ground_motion(quad, DT_RECORD).velocity
    np.testing.assert_allclose(v_quad, v - q1 * t - q2 * t * t, atol=1e-12)
    for basis in (t, t * t):
        assert abs(np.dot(v_quad, basis)) < 1e-9 * np.dot(np.abs(v), np.abs(basis))
    with pytest.raises(ValueError, match="baseline"):
        rs.baseline_correction(acc, DT_RECORD, "cubic")


def test_baseline_removes_its_own_polynomial_exactly():
    t = np.arange(501) * 0.02
    constant, _ = rs.baseline_correction(np.full(501, 0.3), 0.02, "linear")
    np.testing.assert_allclose(constant, 0.0, atol=1e-13)
    ramp, _ = rs.baseline_correction(0.3 - 0.05 * t, 0.02, "quadratic")
    np.testing.assert_allclose(ramp, 0.0, atol=1e-12)


# ---------------------------------------------------------------------------------------
# Tri-linear fit and period grids
# ---------------------------------------------------------------------------------------


def test_fit_recovers_the_papers_construct():
    # the paper's Table 1, class B, Z = 0.08: Amax = 0.24 g, Vmax = 0.108 m/s, T2 = 1.5 s
    model = sp.paper_spectrum(0.08, 1.0, 1.0)
    periods = rs.period_grid(0.01, 10.0, 400)
    sd, psv, psa = model.rsd(periods), model.rsv(periods), model.rsa(periods)  # SI: RSA in m/s²
    fit = rs.trilinear_fit(periods, sd, psv, psa)
    assert fit.amax == pytest.approx(0.24 * G, rel=1e-12)
    assert fit.vmax == pytest.approx(0.108, rel=1e-12)
    assert fit.dmax == pytest.approx(0.108 * 1.5 / (2 * math.pi), rel=1e-12)
    assert fit.t1 == pytest.approx(model.t1, rel=1e-12)
    assert fit.t2 == pytest.approx(1.5, rel=1e-12)
    assert fit.displacement_plateau and fit.octave_exponent == pytest.approx(0.0, abs=1e-12)
    back = fit.as_trilinear()
    np.testing.assert_allclose(back.rsa(periods), model.rsa(periods), rtol=1e-12)


@pytest.mark.parametrize(("power", "plateau"), [(0.15, True), (0.45, True), (0.55, False), (1.0, False)])
def test_plateau_rule_on_power_laws(power, plateau):
    # SD = c·T^p on a grid that does not contain T_max/2 (log-log interpolation is exact)
    periods = rs.period_grid(0.03, 7.0, 37)
    assert not np.any(np.isclose(periods, 3.5))
    sd = 0.01 * periods**power
    w = 2 * math.pi / periods
    fit = rs.trilinear_fit(periods, sd, w * sd, w * w * sd)
    assert fit.octave_exponent == pytest.approx(power, rel=1e-12)
    assert fit.displacement_plateau is plateau
    assert (fit.dmax is None) is (not plateau)
    assert (fit.t2 is None) is (not plateau)


def test_fit_needs_an_octave():
    periods = np.array([1.0, 1.5, 1.9])
    with pytest.raises(ValueError, match="octave"):
        rs.trilinear_fit(periods, periods, periods, periods)


def test_corner_period_2_formula():
    # T2 = 2π·Dmax/Vmax: 2π × 0.02578 / 0.108 = 1.4998 s
    assert rs.corner_period_2(0.02578, 0.108) == pytest.approx(1.49985, rel=1e-4)
    assert rs.corner_period_2.ref.startswith("Unified model, Eq. (2b)")


def test_period_grids():
    log = rs.period_grid(0.02, 10.0, 200)
    assert log[0] == 0.02 and log[-1] == 10.0
    assert log[57] == pytest.approx(0.02 * 500 ** (57 / 199), rel=1e-14)
    lin = rs.period_grid(0.1, 2.0, 20, "linear")
    np.testing.assert_allclose(lin, 0.1 + np.arange(20) * 0.1, rtol=1e-14)
    for bad in [(0.0, 1.0, 10, "log"), (2.0, 1.0, 10, "log"), (0.1, 1.0, 1, "log"), (0.1, 1.0, 10, "geometric")]:
        with pytest.raises(ValueError):
            rs.period_grid(*bad)


# ---------------------------------------------------------------------------------------
# Pulses
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "make", [lambda n: rs.ground_displacement_pulse(0.025, 1.0, n), lambda n: rs.half_sine_pulse(0.5, n, amplitude=0.2)]
)
def test_smooth_pulses_converge_at_second_order(make):
    periods = rs.period_grid(0.05, 10.0, 60)
    psa = {}
    for n in (400, 800, 1600):
        pulse = make(n)
        psa[n] = rs.response_spectrum(pulse.acceleration, pulse.time_step, periods, 0.05).psa
    first = np.max(np.abs(psa[800] / psa[400] - 1))
    second = np.max(np.abs(psa[1600] / psa[800] - 1))
    assert first < 2e-4
    assert 3.0 < first / second < 6.0  # halving Δt divides the change by about 4


def test_pulse_sampling_rule():
    assert rs.pulse_steps(1.0, 0.02) == 1000  # 20 × 1 s / 0.02 s
    assert rs.pulse_steps(0.5, 0.1) == 400  # the minimum
    assert rs.pulse_steps(0.01, 0.001) == 400
    with pytest.raises(ValueError):
        rs.pulse_steps(0.0, 0.1)


def test_half_sine_amplitude_or_terminal_velocity():
    # V_T = 2 A td / π = 2 × 0.2 × 0.5 / π = 0.063662 m/s
    assert rs.half_sine_terminal_velocity(0.2, 0.5) == pytest.approx(0.0636620, rel=1e-6)
    a = rs.half_sine_pulse(0.5, 400, amplitude=0.2)
    b = rs.half_sine_pulse(0.5, 400, terminal_velocity=rs.half_sine_terminal_velocity(0.2, 0.5))
    np.testing.assert_allclose(a.acceleration, b.acceleration, rtol=1e-14)
    assert a.time_step == 0.5 / 400 and a.acceleration.size == 401
    with pytest.raises(ValueError, match="exactly one"):
        rs.half_sine_pulse(0.5, 400)
    with pytest.raises(ValueError, match="exactly one"):
        rs.half_sine_pulse(0.5, 400, amplitude=0.2, terminal_velocity=0.06)


def test_rectangular_pulse_ground_motion_is_exact():
    pulse = rs.rectangular_pulse(0.4, 0.25, steps=5)
    g = rs.ground_motion(pulse.acceleration, pulse.time_step)
    assert g.terminal_velocity == pytest.approx(0.1, rel=1e-14)  # A τ
    assert g.final_displacement == pytest.approx(0.4 * 0.25**2 / 2, rel=1e-14)  # A τ² / 2


def test_pulse_errors():
    with pytest.raises(ValueError):
        rs.ground_displacement_pulse(0.025, 0.0, 400)
    with pytest.raises(ValueError):
        rs.rectangular_pulse(1.0, 1.0, steps=0)


@pytest.mark.parametrize("size", [1e-200, 1e-310, 1e200])
def test_ground_motion_of_a_tiny_or_huge_record_scales_exactly(size):
    # PGV, PGD and every history are linear in the record: a record of 1e-200 m/s² (whose
    # products a_n·a_{n+1} underflow to 0) or 1e200 m/s² (whose squares overflow) scales
    t = np.arange(401) * 0.01
    base = np.sin(2 * np.pi * t / 0.7) + 0.3 * np.sin(2 * np.pi * t / 0.13)
    unit = rs.ground_motion(base, 0.01)
    scaled = rs.ground_motion(base * size, 0.01)
    for name in ("pga", "pgv", "pgd", "terminal_velocity", "final_displacement"):
        assert getattr(scaled, name) == pytest.approx(getattr(unit, name) * size, rel=1e-9 if size > 1e-300 else 1e-4)
    assert scaled.pgv > 0.0


def test_ground_motion_is_unchanged_by_its_power_of_two_scaling():
    # dividing by a power of two is exact: the result is that of the unscaled arithmetic
    t = np.arange(301) * 0.02
    acc = 3.7 * np.sin(2 * np.pi * t / 1.1)
    v = np.concatenate([[0.0], np.cumsum(0.5 * 0.02 * (acc[:-1] + acc[1:]))])
    np.testing.assert_array_equal(rs.ground_motion(acc, 0.02).velocity, v)


def test_subdivision_factors_never_wrap():
    # 2**ceil(log2(20·Δt/T)) in int64 wrapped to 0 for Δt = 1e15 s and T = 1e-6 s
    assert list(rs.subdivision_factors(1e15, [1e-6, 1.0], 20)) == [64, 64]
    assert list(rs.subdivision_factors(1e300, [1e-300], 20)) == [64]
    assert list(rs.subdivision_factors(0.01, [0.2, 0.1, 0.05, 0.0021, 1e-9], 20)) == [1, 2, 4, 64, 64]
