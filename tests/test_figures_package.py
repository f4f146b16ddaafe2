"""The figures package (report/figures/): its public names, deterministic SVG, the house style
taken from style.py only, typed figure inputs, and the physics it draws taken from mechanics."""

from __future__ import annotations

import math

import pytest

from actions_cli.mechanics import impact as mech


def test_capacity_line_acceleration_against_a_hand_value():
    # T = 0.5 s: (2π/T)² = 4π²/0.25 = 157.9137 s⁻²; at Δ = 10 mm, A = 1.579137 m/s²
    assert mech.capacity_acceleration(0.5, 0.010) == pytest.approx(1.579137, rel=1e-6)
    assert 4 * math.pi**2 / 0.25 * 0.010 == pytest.approx(1.579137, rel=1e-6)


def test_capacity_line_meets_the_demand_hyperbola_at_the_hard_model_point():
    # Section 4: the line A = (2π/T)²Δ meets A·Δ = V² at Δ = VT/2π, A = 2πV/T
    V, T = 3.0, 0.28
    D = mech.hard_displacement(V, T)
    assert mech.capacity_acceleration(T, D) == pytest.approx(mech.hard_acceleration(V, T), rel=1e-12)
    assert mech.capacity_acceleration(T, D) * D == pytest.approx(V**2, rel=1e-12)
