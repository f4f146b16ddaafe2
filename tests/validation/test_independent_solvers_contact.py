"""Impact with restitution: the rigid-contact limit and the hysteretic contact (paper Sections 4-5).

Expected values are independent of the code under test: closed-form mechanics (momentum,
energy, a mass on a spring), the paper's Section 4 model, the elastic 2DOF engine (itself
checked against solve_ivp in test_twodof.py) for ν = 1, and a separate numerical integration
(scipy's solve_ivp) of the bilinear hysteretic contact law for 0 < ν < 1.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from test_independent_solvers_twodof import REFERENCE_CASES

from actions_cli.mechanics import contact, twodof

TWO_PI = 2.0 * math.pi


def _energy(run, m, M, K, t):
    h = run.time_history(np.array([t]))
    return 0.5 * m * h["v_projectile"][0] ** 2 + 0.5 * M * h["v_target"][0] ** 2 + 0.5 * K * h["x_target"][0] ** 2


# --- Rigid contact -------------------------------------------------------------------------


def test_light_elastic_projectile_reproduces_section4_exactly():
    # Paper Section 4: m = 10 kg, M = 100 kg, V0 = 10 m/s, ν = 1, T = 0.28 s (ζ = 0)
    m, M, T, v0 = 10.0, 100.0, 0.28, 10.0
    K = M * (TWO_PI / T) ** 2
    run = contact.rigid_contact(m, M, K, 0.0, v0, 1.0)
    V = m * 2.0 * v0 / (m + M)  # Eq. (4a)
    assert run.reaction_force == pytest.approx(M * TWO_PI / T * V, rel=1e-12)  # ≈ 4080 N
    assert run.displacement == pytest.approx(V * T / TWO_PI, rel=1e-12)  # ≈ 81.0 mm
    assert run.time_of_peak_reaction == pytest.approx(T / 4, rel=1e-12)
    assert run.reaction_force_min == pytest.approx(-M * TWO_PI / T * V, rel=1e-12)
    assert run.contacts == 1 and math.isnan(run.contact_force)


@settings(max_examples=40, deadline=None)
@given(mass_ratio=st.floats(1e-3, 0.3), T=st.floats(0.01, 3.0), v0=st.floats(0.1, 50.0))
def test_section4_holds_whenever_the_projectile_leaves_for_good(mass_ratio, T, v0):
    M = 100.0
    m, K = mass_ratio * M, M * (TWO_PI / T) ** 2
    run = contact.rigid_contact(m, M, K, 0.0, v0, 1.0)
    V = m * 2.0 * v0 / (m + M)
    assert run.contacts == 1
    assert run.reaction_force == pytest.approx(M * TWO_PI / T * V, rel=1e-10)


def test_car_on_a_bollard_moves_with_it():
    # 1.2 t at 12 km/h, ν = 0, on 80 kg with K = 2400 kN/m: V = mV0/(m+M) = 3.125 m/s, then
    # m + M vibrate on K: F = V√(K(m+M)) = 173.2 kN; they part at x = 0 moving back at V and
    # the bollard alone swings to −V/ω_M: reverse reaction −V√(KM) = −43.30 kN.
    m, M, K, v0 = 1200.0, 80.0, 2.4e6, 12.0 / 3.6
    run = contact.rigid_contact(m, M, K, 0.0, v0, 0.0)
    V = m * v0 / (m + M)
    assert V == pytest.approx(3.125)
    assert run.reaction_force == pytest.approx(V * math.sqrt(K * (m + M)), rel=1e-12)
    assert run.reaction_force == pytest.approx(173.205e3, rel=1e-5)
    assert run.displacement == pytest.approx(V / math.sqrt(K / (m + M)), rel=1e-12)
    assert run.time_of_peak_reaction == pytest.approx(0.25 * TWO_PI * math.sqrt((m + M) / K), rel=1e-12)
    assert run.reaction_force_min == pytest.approx(-V * math.sqrt(K * M), rel=1e-10)
    assert run.projectile_velocity == pytest.approx(-V, rel=1e-12)


@pytest.mark.parametrize("nu", [0.0, 0.3, 0.8, 1.0])
@pytest.mark.parametrize("mass_ratio", [0.05, 1.0, 15.0])
def test_first_impact_conserves_momentum_and_applies_restitution(nu, mass_ratio):
    M, v0 = 80.0, 3.0
    m = mass_ratio * M
    run = contact.rigid_contact(m, M, 2.4e6, 0.02, v0, nu)
    _, _, vp, vt = run.phases[0][1].y0
    assert m * vp + M * vt == pytest.approx(m * v0, rel=1e-12)
    assert vt - vp == pytest.approx(nu * v0, abs=1e-12 * v0)


def test_elastic_undamped_impacts_conserve_energy_through_every_re_contact():
    # a heavy projectile (m/M = 15) with ν = 1 strikes the rebounding target again and again
    m, M, K, v0 = 1200.0, 80.0, 2.4e6, 3.0
    run = contact.rigid_contact(m, M, K, 0.0, v0, 1.0)
    assert run.contacts > 3
    for t in np.linspace(0.0, run.end_time, 7):
        assert _energy(run, m, M, K, t) == pytest.approx(0.5 * m * v0**2, rel=1e-9)


def test_plastic_impact_loses_the_textbook_energy():
    # ν = 0: kinetic energy after the impact is ½(m+M)V², V = mV0/(m+M)
    m, M, K, v0 = 20.0, 100.0, 1e5, 4.0
    run = contact.rigid_contact(m, M, K, 0.0, v0, 0.0)
    V = m * v0 / (m + M)
    assert _energy(run, m, M, K, 0.0) == pytest.approx(0.5 * (m + M) * V**2, rel=1e-12)


def test_damping_never_adds_energy():
    m, M, K, v0 = 1200.0, 80.0, 2.4e6, 3.0
    run = contact.rigid_contact(m, M, K, 0.05, v0, 0.7)
    energies = [_energy(run, m, M, K, t) for t in np.linspace(0.0, run.end_time, 200)]
    assert all(b <= a * (1 + 1e-9) for a, b in itertools.pairwise(energies))


def test_critically_damped_target_after_an_elastic_impact():
    # ζ = 1: x(t) = V·t·e^(−ωt), peak V/(ω·e) at t = 1/ω (closed form of the critically damped oscillator)
    m, M, K, v0 = 10.0, 100.0, 1e5, 10.0
    w, V = math.sqrt(K / M), m * 2.0 * v0 / (m + M)
    run = contact.rigid_contact(m, M, K, 1.0, v0, 1.0)
    assert run.displacement == pytest.approx(V / (w * math.e), rel=1e-12)
    assert run.time_of_peak_reaction == pytest.approx(1.0 / w, rel=1e-9)


def test_run_ends_after_the_rebound():
    m, M, T = 10.0, 100.0, 0.28
    K = M * (TWO_PI / T) ** 2
    run = contact.rigid_contact(m, M, K, 0.0, 10.0, 1.0)
    # first peak at T/4, first reverse peak at 3T/4: the run ends at the later
    assert run.time_of_min_reaction == pytest.approx(0.75 * T, rel=1e-12)
    assert run.end_time == pytest.approx(0.75 * T, rel=1e-12)


# --- Hysteretic contact --------------------------------------------------------------------


@pytest.mark.parametrize("nu", [0.0, 0.25, 0.6, 1.0])
def test_isolated_impact_on_a_rigid_wall_rebounds_with_exactly_nu(nu):
    # a target of 1e9 kg on 1e15 N/m is a wall to a 10 kg projectile
    run = contact.hysteretic_contact(10.0, 1e5, 1e9, 1e15, 0.0, 2.0, nu)
    assert run.projectile_velocity == pytest.approx(-nu * 2.0, abs=1e-8)
    assert run.contact_force == pytest.approx(2.0 * math.sqrt(1e5 * 10.0), rel=1e-6)  # v0√(km)


@pytest.mark.parametrize("case", REFERENCE_CASES[:16])
def test_elastic_contact_is_the_elastic_2dof_engine(case):
    old = twodof.peaks(*case)
    new = contact.hysteretic_contact(*case, 1.0)
    assert new.reaction_force == pytest.approx(float(old.reaction_force), rel=1e-9)
    assert new.contact_force == pytest.approx(float(old.contact_force), rel=1e-9)
    assert new.time_of_peak_reaction == pytest.approx(float(old.time_of_peak_reaction), rel=1e-8, abs=1e-12)
    assert new.contacts == int(old.contacts)


def _hysteretic_reference(m, k, M, K, zeta, v0, nu, t_end):
    """solve_ivp of the bilinear law F = max(0, min(kδ, (k/ν²)(δ − δmax(1 − ν²)))), δmax a state."""
    c = 2.0 * zeta * math.sqrt(K * M)
    ku = k / nu**2

    def force(y):
        delta, dmax = y[0] - y[1], max(y[4], y[0] - y[1])
        return max(0.0, min(k * delta, ku * (delta - dmax * (1.0 - nu**2))))

    def rhs(t, y):
        f = force(y)
        rate = y[2] - y[3]
        grow = rate if (y[0] - y[1] >= y[4] and rate > 0) else 0.0
        return [y[2], y[3], -f / m, (f - K * y[1] - c * y[3]) / M, grow]

    fastest = math.sqrt(ku / min(m, M) + K / M)
    sol = solve_ivp(rhs, (0, t_end), [0, 0, v0, 0, 0], max_step=TWO_PI / fastest / 400, rtol=1e-10, atol=1e-13)
    x = sol.y[1]
    contact_forces = [force(y) for y in sol.y.T]
    return K * x.max(), K * x.min(), max(contact_forces)


@pytest.mark.parametrize(
    "case",
    [
        (10.0, 25e3, 100.0, 100.0 * (TWO_PI / 0.28) ** 2, 0.005, 10.0, 0.5),  # the paper's Section 5 case
        (30.0, 1e5, 10.0, 10.0 * (TWO_PI / 0.03) ** 2, 0.02, 8.0, 0.3),  # heavy on light
        (20.0, 2e5, 183.3, 3.84e6, 0.02, 17.155, 0.2),  # toolbox on a canopy
    ],
)
def test_hysteretic_contact_against_numerical_integration(case):
    run = contact.hysteretic_contact(*case)
    ref_max, ref_min, ref_contact = _hysteretic_reference(*case, t_end=run.end_time)
    # measured agreement 2e-6 or better; the reference's fixed step bounds it
    assert run.reaction_force == pytest.approx(ref_max, rel=1e-4)
    assert run.reaction_force_min == pytest.approx(ref_min, rel=1e-4)
    assert run.contact_force == pytest.approx(ref_contact, rel=1e-4)


def test_plastic_soft_contact_approaches_the_rigid_limit():
    # the bollard with a soft bumper of growing stiffness: the soft engine tends to rigid contact
    m, M, K, v0 = 1200.0, 80.0, 2.4e6, 12.0 / 3.6
    rigid = contact.rigid_contact(m, M, K, 0.0, v0, 0.0)
    errors = [
        abs(contact.hysteretic_contact(m, k, M, K, 0.0, v0, 0.0).reaction_force / rigid.reaction_force - 1)
        for k in (1e7, 1e8, 1e9)
    ]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-4  # k = 1e9 N/m: within 0.01 %


def test_elastic_soft_contact_approaches_the_rigid_limit_with_re_contacts():
    m, M, K, v0 = 1200.0, 80.0, 2.4e6, 3.0
    rigid = contact.rigid_contact(m, M, K, 0.02, v0, 1.0)
    soft = contact.hysteretic_contact(m, 1e13, M, K, 0.02, v0, 1.0)
    assert soft.contacts == rigid.contacts
    assert soft.reaction_force == pytest.approx(rigid.reaction_force, rel=1e-4)


# --- Batches, limits and errors --------------------------------------------------------------


def test_batch_dispatch_matches_single_cases():
    m, k, M, zeta, v0 = 10.0, 25e3, 100.0, 0.005, 10.0
    K = np.array([5e4, 5e5, 5e6])
    for nu in (1.0, 0.4):
        batch = contact.soft_peaks(m, k, M, K, zeta, v0, nu)
        for i, K_i in enumerate(K):
            single = contact.hysteretic_contact(m, k, M, K_i, zeta, v0, nu)
            assert batch.reaction_force[i] == pytest.approx(single.reaction_force, rel=1e-9)
            assert batch.contact_force[i] == pytest.approx(single.contact_force, rel=1e-9)
        assert batch.complete.all()


def test_run_that_cannot_finish_raises(monkeypatch):
    monkeypatch.setattr(contact, "_MAX_WINDOWS", 2)
    with pytest.raises(contact.IncompleteRunError, match="before its end condition"):
        contact.rigid_contact(1200.0, 80.0, 2.4e6, 0.0, 3.0, 1.0)


def test_batch_marks_runs_that_cannot_finish(monkeypatch):
    monkeypatch.setattr(contact, "_MAX_WINDOWS", 2)
    batch = contact.soft_peaks(1200.0, 1e8, 80.0, 2.4e6, 0.0, 3.0, 0.5)
    assert not batch.complete and math.isnan(batch.reaction_force)


def test_elastic_engine_flags_truncated_runs(monkeypatch):
    monkeypatch.setattr(twodof, "_MAX_WINDOWS", 1)
    peaks = twodof.peaks(10.0, 25e3, 100.0, 5e4, 0.005, 10.0)
    assert not bool(peaks.complete)
    batch = contact.soft_peaks(10.0, 25e3, 100.0, 5e4, 0.005, 10.0, 1.0)
    assert not batch.complete and math.isnan(batch.reaction_force)


def test_duration_before_the_first_peak_is_flagged():
    run = contact.rigid_contact(10.0, 100.0, 5e4, 0.0, 10.0, 1.0, duration=1e-9)
    assert not run.peak_found and run.end_time == pytest.approx(1e-9)


@pytest.mark.parametrize(
    "args",
    [
        (0.0, 80.0, 2.4e6, 0.0, 3.0, 0.0),
        (1.0, 80.0, 0.0, 0.0, 3.0, 0.0),
        (1.0, 80.0, 2.4e6, -0.1, 3.0, 0.0),
        (1.0, 80.0, 2.4e6, 0.0, 3.0, 1.5),
        (1.0, 80.0, math.nan, 0.0, 3.0, 0.5),
    ],
)
def test_invalid_inputs_are_rejected(args):
    with pytest.raises(ValueError):
        contact.rigid_contact(*args)
