"""mechanics.collision: the demand models of a soft projectile against speed, and the speed solve."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from actions_cli.mechanics import collision


def test_generalised_demand_is_the_closed_form():
    """Section 5, Figure 13 by hand: V = m(1+ν)v/(m+M); F = M·2πV/max(T, Tm)."""
    m, k, nu, M, K, zeta = 1500.0, 3.0e5, 0.0, 20_000.0, 4.0e8, 0.05
    v = np.array([2.0, 5.0, 10.0])
    d = collision.momentum_demand(m, k, nu, M, K, zeta, v)
    V = m * (1 + nu) * v / (m + M)
    T, Tm = 2 * math.pi * math.sqrt(M / K), 2 * math.pi * math.sqrt(m / k)
    assert d.generalised == pytest.approx(M * 2 * math.pi * V / max(T, Tm), rel=1e-12)
    assert d.complete.all() and d.th.shape == v.shape


def test_demand_is_linear_in_speed():
    """Linear springs, contact opening at zero force: every model is homogeneous of degree 1 in v."""
    args = (1500.0, 3.0e5, 0.4, 20_000.0, 4.0e8, 0.05)
    one, three = collision.momentum_demand(*args, 1.0), collision.momentum_demand(*args, 3.0)
    assert three.generalised == pytest.approx(3 * one.generalised, rel=1e-12)
    assert three.th == pytest.approx(3 * one.th, rel=1e-9)
    assert three.contact == pytest.approx(3 * one.contact, rel=1e-9)


@settings(max_examples=40, deadline=None)
@given(
    a=st.floats(0.5, 50.0),
    b=st.floats(0.0, 5.0),
    targets=st.lists(st.floats(1.0, 1e3), min_size=1, max_size=5),
)
def test_speeds_for_forces_solves_a_non_linear_relation(a, b, targets):
    """The secant refinement finds the root of a·v + b·v² = F (closed form) when the guess is off."""

    def force(v):
        return a * v + b * v**2

    v, miss = collision.speeds_for_forces(force, 1.0, force(1.0), targets, rtol=1e-12, iterations=60)
    F = np.asarray(targets)
    exact = 2 * F / (a + np.sqrt(a * a + 4 * b * F))  # the positive root, free of cancellation
    assert miss <= 1e-10
    assert v == pytest.approx(exact, rel=1e-9)


def test_speeds_for_forces_exact_guess_for_a_linear_relation():
    v, miss = collision.speeds_for_forces(lambda v: 7.0 * v, 2.0, 14.0, [7.0, 70.0], rtol=1e-12)
    assert v == pytest.approx([1.0, 10.0], rel=1e-15) and miss == pytest.approx(0.0, abs=1e-15)
