"""The impact mechanics (paper Sections 4–5) against independent numbers and invariants."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from actions_cli.mechanics import impact as mech

TWO_PI = 2 * math.pi


class TestPaperSection4:
    """m = 10 kg, M = 100 kg, V0 = 10 m/s, ν = 1, T = 0.28 s (paper Section 4, hand-checked)."""

    V = mech.target_velocity(10.0, 1.0, 10.0, 100.0)

    def test_target_velocity(self):
        assert self.V == pytest.approx(1.818, abs=5e-4)  # 200/110 = 1.81818
        assert self.V == pytest.approx(200 / 110, rel=1e-15)

    def test_acceleration_displacement_force(self):
        A = mech.hard_acceleration(self.V, 0.28)
        D = mech.hard_displacement(self.V, 0.28)
        assert A == pytest.approx(40.8, rel=1e-3)  # 2π × 1.818 / 0.28 = 40.8 m/s²
        assert D == pytest.approx(0.0810, rel=1e-3)  # 1.818 × 0.28 / 2π = 81.0 mm
        assert mech.inertia_force(100.0, A) == pytest.approx(4080, rel=1e-3)  # 4.08 kN

    def test_energy_equality(self):
        A = mech.hard_acceleration(self.V, 0.28)
        D = mech.hard_displacement(self.V, 0.28)
        assert 0.5 * 100.0 * self.V**2 == pytest.approx(0.5 * 100.0 * A * D, rel=1e-12)

    def test_section5_projectile_period(self):
        # hand calculation: k = 25 kN/m → Tm = 0.1257 s; paper prints 0.12 s
        assert mech.projectile_period(10.0, 25e3) == pytest.approx(0.1257, abs=5e-5)

    def test_section5_force_cap(self):
        # hand calculation: the generalised cap M·V·2π/Tm is 9.1 kN
        Tm = mech.projectile_period(10.0, 25e3)
        assert mech.peak_force_cap(100.0, self.V, Tm) == pytest.approx(9.1e3, rel=5e-3)


def test_drop_velocity_closed_form():
    # √(2 × 9.80665 × 5) = √98.0665 = 9.90285
    assert mech.drop_velocity(5.0) == pytest.approx(9.90285, rel=1e-6)


def test_eq_4b_is_eq_4a_for_light_projectile_without_rebound():
    m, M, v0 = 1.0, 1000.0, 20.0
    assert mech.target_velocity_light_projectile(m, M, v0) == pytest.approx(
        mech.target_velocity(m, 0.0, v0, M), rel=2e-3
    )


def test_period_stiffness_round_trip():
    K = mech.stiffness_from_period(100.0, 0.28)
    assert K == pytest.approx(100 * (TWO_PI / 0.28) ** 2)  # 50 355 N/m
    assert mech.natural_period(100.0, K) == pytest.approx(0.28, rel=1e-14)


def test_generalised_response_branches():
    V, T = 1.0, 0.2
    # T > Tm: hard values
    A, D = mech.generalised_response(V, T, 0.1)
    assert A == pytest.approx(TWO_PI / T) and D == pytest.approx(T / TWO_PI)
    # T ≤ Tm: A = 2πV/Tm and Δ = A/(2π/T)²
    A, D = mech.generalised_response(V, T, 0.5)
    assert A == pytest.approx(TWO_PI / 0.5)
    assert D == pytest.approx((TWO_PI / 0.5) / (TWO_PI / T) ** 2)
    # Tm = 0: hard projectile
    A0, D0 = mech.generalised_response(V, T)
    assert A0 == pytest.approx(mech.hard_acceleration(V, T))
    assert D0 == pytest.approx(mech.hard_displacement(V, T))


positive = st.floats(min_value=1e-2, max_value=1e4, allow_nan=False, allow_infinity=False)
periods = st.floats(min_value=1e-3, max_value=10.0)


@given(m=positive, M=positive, v0=st.floats(0.1, 100), nu=st.floats(0, 1), T=periods)
def test_energy_equality_for_linear_targets(m, M, v0, nu, T):
    """½MV² = ½FΔ at the hard model's design point (Eq. 3 is an energy statement)."""
    V = mech.target_velocity(m, nu, v0, M)
    F = mech.inertia_force(M, mech.hard_acceleration(V, T))
    D = mech.hard_displacement(V, T)
    assert 0.5 * M * V**2 == pytest.approx(0.5 * F * D, rel=1e-9)


@given(m=positive, M=positive, v0=st.floats(0.1, 100), nu=st.floats(0, 1))
def test_momentum_conservation(m, M, v0, nu):
    """Eq. (4a) is Newton's restitution (separation speed = ν·V0) with momentum conserved."""
    V = mech.target_velocity(m, nu, v0, M)
    v_projectile = V - nu * v0  # after impact
    assert m * v0 == pytest.approx(m * v_projectile + M * V, rel=1e-9)
    if nu == 1.0:  # elastic: kinetic energy conserved too
        assert 0.5 * m * v0**2 == pytest.approx(0.5 * m * v_projectile**2 + 0.5 * M * V**2, rel=1e-9)


@given(v0a=st.floats(0.1, 50), v0b=st.floats(0.1, 50), T=periods, Tm=st.floats(1e-3, 5))
def test_force_and_displacement_monotonic_in_v0(v0a, v0b, T, Tm):
    lo, hi = sorted((v0a, v0b))
    Va, Vb = (mech.target_velocity(10.0, 0.5, v, 100.0) for v in (lo, hi))
    Aa, Da = mech.generalised_response(Va, T, Tm)
    Ab, Db = mech.generalised_response(Vb, T, Tm)
    assert Ab >= Aa and Db >= Da


@given(T=st.floats(0.05, 5), ratio=st.floats(1e3, 1e6))
def test_t_much_greater_than_tm_recovers_hard_model(T, ratio):
    V = 2.0
    A, D = mech.generalised_response(V, T, T / ratio)
    assert A == pytest.approx(mech.hard_acceleration(V, T), rel=1e-12)
    assert D == pytest.approx(mech.hard_displacement(V, T), rel=1e-12)


@given(T=st.floats(0.01, 5), Tm=st.floats(0.01, 5))
def test_generalised_never_exceeds_hard(T, Tm):
    A, D = mech.generalised_response(1.0, T, Tm)
    assert A <= mech.hard_acceleration(1.0, T) * (1 + 1e-12)
    assert D <= mech.hard_displacement(1.0, T) * (1 + 1e-12)


def test_arrays_evaluate_elementwise():
    rng = np.random.default_rng(1)
    V, T, Tm = rng.uniform(0.1, 5, 1000), rng.uniform(0.05, 2, 1000), rng.uniform(0.01, 1, 1000)
    A, D = mech.generalised_response(V, T, Tm)
    for i in range(0, 1000, 97):
        a, d = mech.generalised_response(float(V[i]), float(T[i]), float(Tm[i]))
        assert A[i] == pytest.approx(a) and D[i] == pytest.approx(d)


# --- non-linear backbone (Figure 8b) against an independent bisection ---------------------


def _bisect(fn, lo, hi):
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if fn(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


BACKBONE = ([0.0, 0.03, 0.15], [0.0, 2500.0, 3000.0])


def _force(d):
    return float(np.interp(d, *BACKBONE))


def test_backbone_intersection_against_bisection():
    M, V = 100.0, 200 / 110
    expected = _bisect(lambda d: _force(d) * d - M * V**2, 0.0, 0.15)
    D, F = mech.backbone_demand_intersection(*BACKBONE, M, V)
    assert D == pytest.approx(expected, rel=1e-9)
    assert D == pytest.approx(0.115704, rel=1e-5)  # closed form in examples/impact/nonlinear-target.yaml
    assert F == pytest.approx(_force(expected), rel=1e-9)


def test_energy_displacement_against_numerical_area():
    M, V = 100.0, 200 / 110

    def area(d):  # trapezoidal area under the piecewise-linear curve, fine grid
        x = np.linspace(0.0, d, 20001)
        return float(np.sum(0.5 * (np.interp(x[1:], *BACKBONE) + np.interp(x[:-1], *BACKBONE)) * np.diff(x)))

    expected = _bisect(lambda d: area(d) - 0.5 * M * V**2, 0.0, 0.15)
    assert mech.backbone_energy_displacement(*BACKBONE, M, V) == pytest.approx(expected, rel=1e-6)


def test_linear_backbone_reproduces_linear_target():
    M, T, V = 100.0, 0.28, 1.5
    K = mech.stiffness_from_period(M, T)
    d = [0.0, 1.0]
    f = [0.0, K * 1.0]
    D, F = mech.backbone_demand_intersection(d, f, M, V)
    assert D == pytest.approx(mech.hard_displacement(V, T), rel=1e-12)
    assert F == pytest.approx(K * D, rel=1e-12)
    assert mech.backbone_energy_displacement(d, f, M, V) == pytest.approx(D, rel=1e-12)


def test_backbone_exhausted_gives_nan():
    D, F = mech.backbone_demand_intersection(*BACKBONE, 100.0, 10.0)
    assert math.isnan(D) and math.isnan(F)
    assert math.isnan(mech.backbone_energy_displacement(*BACKBONE, 100.0, 10.0))


@settings(max_examples=50)
@given(V=st.floats(0.05, 2.5))
def test_backbone_results_on_the_curve_and_hyperbola(V):
    D, F = mech.backbone_demand_intersection(*BACKBONE, 100.0, V)
    if not math.isnan(D):
        assert F == pytest.approx(_force(D), rel=1e-9)
        assert F * D == pytest.approx(100.0 * V**2, rel=1e-9)


def test_million_evaluations_vectorised():
    """10⁶ generalised-model evaluations in one numpy call (timing in tests/benchmarks)."""
    n = 1_000_000
    V = np.full(n, 1.8)
    A, D = mech.generalised_response(V, np.linspace(0.05, 2, n), 0.1257)
    assert A.shape == (n,) and np.all(np.isfinite(D))
