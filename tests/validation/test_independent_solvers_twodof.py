"""Exact 2DOF impact engine (paper Section 5, Figures 9-15).

Expected values come from an independent numerical reference (scipy's solve_ivp with
event location for the contact switching), from conservation laws, from the hard-projectile
model of Section 4 (Eq. 4a and Δ = V·T/2π) or from hand calculations; none is
produced by the code under test.
"""

from __future__ import annotations

import itertools
import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from actions_cli.mechanics import twodof

TWO_PI = 2.0 * math.pi


# ---------------------------------------------------------------------------------------
# Independent reference: numerical integration with event location
# ---------------------------------------------------------------------------------------


def reference_peaks(m, k, M, K, zeta, v0, t_end, method="DOP853", rtol=1e-11, g=0.0):
    """Peaks of the 2DOF model by solve_ivp over [0, t_end], switching phases at events
    (``g``: gravity on the projectile along its motion, a downward projectile).

    Contact opens where the gap x_p − x_t falls through zero and closes where it rises
    through zero; target peaks (v_t = 0) and contact-force peaks (gap rate = 0) are events,
    so the reference locates them as accurately as it integrates.
    """
    c = 2.0 * zeta * math.sqrt(K * M)
    x_scale = v0 * math.sqrt(m / k)
    # Each phase starts at a zero of the gap: a tiny first step keeps a long first step from
    # straddling a short phase, whose end would then be found at its start.
    first_step = 1e-6 * min(math.sqrt(m / k), math.sqrt(M / K) if K > 0 else math.inf)
    atol = rtol * 1e-2 * np.array([x_scale, x_scale, v0, v0])

    def rhs(contact):
        def f(t, y):
            force = k * (y[0] - y[1]) if contact else 0.0
            return [y[2], y[3], g - force / m, (force - K * y[1] - c * y[3]) / M]

        return f

    def gap(t, y):
        return y[0] - y[1]

    def target_velocity(t, y):
        return y[3]

    def gap_rate(t, y):
        return y[2] - y[3]

    def reaction_rate(contact):
        def f(t, y):  # d/dt (K x_t + c v_t) = K v_t + c a_t
            return K * y[3] + c * rhs(contact)(t, y)[3]

        f.direction = -1.0
        return f

    gap.terminal = True
    target_velocity.direction = -1.0
    gap_rate.direction = -1.0
    t, y, contact = 0.0, np.array([0.0, 0.0, v0, 0.0]), True
    out = {"x": 0.0, "t_x": 0.0, "gap": 0.0, "t_gap": 0.0, "t_sep": math.nan, "contacts": 1, "nfev": 0}
    out["reaction"], out["t_R"] = 0.0, 0.0
    while t < t_end:
        gap.direction = -1.0 if contact else 1.0
        sol = solve_ivp(
            rhs(contact),
            (t, t_end),
            y,
            method=method,
            rtol=rtol,
            atol=atol,
            events=[gap, target_velocity, gap_rate, reaction_rate(contact)],
            first_step=first_step,
        )
        out["nfev"] += sol.nfev
        xs = np.concatenate([sol.y[1], sol.y_events[1][:, 1] if sol.y_events[1].size else []])
        ts = np.concatenate([sol.t, sol.t_events[1]])
        if xs.max() > out["x"]:
            out["x"], out["t_x"] = xs.max(), ts[xs.argmax()]
        states = np.concatenate([sol.y.T, sol.y_events[3]]) if sol.y_events[3].size else sol.y.T
        rs = K * states[:, 1] + c * states[:, 3]  # the support reaction: spring and dashpot
        if rs.max() > out["reaction"]:
            out["reaction"], out["t_R"] = rs.max(), np.concatenate([sol.t, sol.t_events[3]])[rs.argmax()]
        if contact and sol.t_events[2].size:
            gaps = sol.y_events[2][:, 0] - sol.y_events[2][:, 1]
            if gaps.max() > out["gap"]:
                out["gap"], out["t_gap"] = gaps.max(), sol.t_events[2][gaps.argmax()]
        if sol.status != 1:
            break
        t, y = sol.t_events[0][0], sol.y_events[0][0].copy()
        y[0] = y[1]
        if contact and math.isnan(out["t_sep"]):
            out["t_sep"] = t
        contact = not contact
        out["contacts"] += contact
    out["contact"] = k * out["gap"]
    return out


def case_from_ratios(period_ratio, mass_ratio, zeta, M=100.0, K=1.0e5, v0=10.0):
    """(m, k, M, K, zeta, v0) with T/Tm = period_ratio and m/M = mass_ratio."""
    T = TWO_PI * math.sqrt(M / K)
    Tm = T / period_ratio
    m = mass_ratio * M
    return m, m * (TWO_PI / Tm) ** 2, M, K, zeta, v0


def random_cases(n, seed, zeta_max=0.1):
    rng = np.random.default_rng(seed)
    ratios = 10 ** rng.uniform(math.log10(0.05), math.log10(20.0), n)
    masses = 10 ** rng.uniform(-2.0, math.log10(3.0), n)
    zetas = rng.uniform(0.0, zeta_max, n)
    return [case_from_ratios(r, q, z) for r, q, z in zip(ratios, masses, zetas, strict=True)]


# Seeded cases spanning T/Tm = 0.05…20 and m/M = 0.01…3, plus edge-of-range and heavily
# damped ones (including critical and overdamped targets).
REFERENCE_CASES = random_cases(24, seed=20240607) + [
    case_from_ratios(0.05, 0.01, 0.02),
    case_from_ratios(0.05, 3.0, 0.02),
    case_from_ratios(20.0, 0.01, 0.0),
    case_from_ratios(20.0, 3.0, 0.0),
    case_from_ratios(8.7, 1.5, 0.05),  # re-contact
    case_from_ratios(1.0, 0.3, 0.3),
    case_from_ratios(1.0, 0.3, 1.0),
    case_from_ratios(0.5, 0.1, 2.5),
]


def _period(M, K):
    return TWO_PI * math.sqrt(M / K)


@pytest.mark.parametrize("case", REFERENCE_CASES)
def test_matches_solve_ivp_reference(case):
    M, K = case[2], case[3]
    got = twodof.peaks(*case)
    T = _period(M, K)
    # Run the reference two periods past the engine's end: a re-contact the engine ruled
    # out would show up there as an extra contact phase or a larger peak.
    ref = reference_peaks(*case, float(got.end_time) + 2.0 * T)
    # Required: within 0.1 %; the exact solution does far better.
    assert float(got.reaction_force) == pytest.approx(ref["reaction"], rel=1e-6)
    assert float(got.displacement) == pytest.approx(ref["x"], rel=1e-6)
    assert float(got.contact_force) == pytest.approx(ref["contact"], rel=1e-6)
    # Undamped, the free target repeats its peak every period T: the reference may pick any.
    cycles = round((ref["t_x"] - float(got.time_of_peak_displacement)) / T) if case[4] == 0 else 0
    assert float(got.time_of_peak_displacement) + cycles * T == pytest.approx(ref["t_x"], abs=1e-6 * T)
    cycles = round((ref["t_R"] - float(got.time_of_peak_reaction)) / T) if case[4] == 0 else 0
    assert float(got.time_of_peak_reaction) + cycles * T == pytest.approx(ref["t_R"], abs=1e-6 * T)
    assert float(got.time_of_peak_contact) == pytest.approx(ref["t_gap"], abs=1e-6 * T)
    assert float(got.separation_time) == pytest.approx(ref["t_sep"], abs=1e-8 * T)
    assert int(got.contacts) == ref["contacts"]


def test_reference_cases_cover_the_required_ranges():
    period_ratios = [_period(M, K) / _period(m, k) for m, k, M, K, _, _ in REFERENCE_CASES]
    mass_ratios = [m / M for m, _, M, _, _, _ in REFERENCE_CASES]
    assert len(REFERENCE_CASES) >= 20
    assert min(period_ratios) == pytest.approx(0.05) and max(period_ratios) == pytest.approx(20.0)
    assert min(mass_ratios) == pytest.approx(0.01) and max(mass_ratios) == pytest.approx(3.0)
    assert any(int(twodof.peaks(*c).contacts) > 1 for c in REFERENCE_CASES)


# ---------------------------------------------------------------------------------------
# Conservation laws
# ---------------------------------------------------------------------------------------


def _energy(case, h):
    m, k, M, K, _, _ = case
    return (
        0.5 * m * h["v_projectile"] ** 2
        + 0.5 * M * h["v_target"] ** 2
        + 0.5 * K * h["x_target"] ** 2
        + 0.5 * h["contact_force"] ** 2 / k
    )


period_ratios = st.floats(0.05, 20.0).map(float)
mass_ratios = st.floats(0.01, 3.0).map(float)


@settings(max_examples=40, deadline=None)
@given(period_ratios, mass_ratios)
def test_undamped_energy_is_conserved_through_contact_and_after(period_ratio, mass_ratio):
    case = case_from_ratios(period_ratio, mass_ratio, 0.0)
    end = float(twodof.peaks(*case).end_time)
    t = np.linspace(0.0, 1.5 * end, 1501)
    e = _energy(case, twodof.time_history(*case, t))
    e0 = 0.5 * case[0] * case[5] ** 2
    assert np.max(np.abs(e / e0 - 1.0)) < 1e-9


def test_undamped_energy_with_re_contact():
    case = case_from_ratios(8.7, 1.5, 0.0)
    got = twodof.peaks(*case)
    assert int(got.contacts) >= 2
    t = np.linspace(0.0, 2.0 * float(got.end_time), 4001)
    e = _energy(case, twodof.time_history(*case, t))
    assert np.max(np.abs(e / e[0] - 1.0)) < 1e-9


def test_damping_dissipates_energy():
    case = case_from_ratios(2.0, 0.5, 0.05)
    t = np.linspace(0.0, 0.5, 2001)
    e = _energy(case, twodof.time_history(*case, t))
    assert np.all(np.diff(e) <= 1e-9 * e[0])
    assert e[-1] < 0.99 * e[0]


@pytest.mark.parametrize("mass_ratio", [0.01, 0.3, 1.0, 3.0])
def test_free_target_conserves_momentum_and_rebounds_as_an_elastic_collision(mass_ratio):
    m, k, M, v0 = 100.0 * mass_ratio, 2.5e4, 100.0, 10.0
    got = twodof.peaks(m, k, M, 0.0, 0.05, v0)
    t_sep = float(got.separation_time)
    # Two free bodies on a spring separate after half the relative period.
    assert t_sep == pytest.approx(math.pi / math.sqrt(k * (m + M) / (m * M)), rel=1e-12)
    t = np.linspace(0.0, 3.0 * t_sep, 901)
    h = twodof.time_history(m, k, M, 0.0, 0.05, v0, t)
    momentum = m * h["v_projectile"] + M * h["v_target"]
    assert np.max(np.abs(momentum / (m * v0) - 1.0)) < 1e-12
    # Elastic collision (ν = 1 in Eq. 4a) after separation.
    assert float(got.target_velocity) == pytest.approx(2.0 * m * v0 / (m + M), rel=1e-12)
    assert float(got.projectile_velocity) == pytest.approx((m - M) * v0 / (m + M), rel=1e-11, abs=1e-12 * v0)
    assert int(got.contacts) == 1 and float(got.reaction_force) == 0.0


def _gauss_integral(f, a, b, panels=1, n=48):
    """Composite Gauss–Legendre: ``panels`` equal panels of ``n`` nodes each (a single rule of
    thousands of nodes costs seconds to build and is no more accurate)."""
    x, w = np.polynomial.legendre.leggauss(n)
    edges = np.linspace(a, b, panels + 1)
    half, mid = 0.5 * np.diff(edges)[:, None], 0.5 * (edges[1:] + edges[:-1])[:, None]
    return float(np.dot((half * w).ravel(), f((half * x + mid).ravel())))


@settings(max_examples=30, deadline=None)
@given(period_ratios, mass_ratios, st.floats(0.0, 0.2))
def test_impulse_balance_over_the_first_contact(period_ratio, mass_ratio, zeta):
    """∫P dt = m·(V0 − v_p) and m·v_p + M·v_t + ∫(K x_t + c v_t) dt = m·V0 at separation."""
    case = m, _, M, K, zeta, v0 = case_from_ratios(period_ratio, mass_ratio, zeta)
    got = twodof.peaks(*case)
    t_sep = float(got.separation_time)
    c = 2.0 * zeta * math.sqrt(K * M)
    panels = 1 + int(8 * t_sep / _period(M, K))  # at most 1/8 of the target's period each
    impulse = _gauss_integral(lambda t: twodof.time_history(*case, t)["contact_force"], 0.0, t_sep, panels)
    end = twodof.time_history(*case, np.array([t_sep]))
    assert impulse == pytest.approx(m * (v0 - end["v_projectile"][0]), rel=1e-9)

    def support(t):
        h = twodof.time_history(*case, t)
        return K * h["x_target"] + c * h["v_target"]

    support_impulse = _gauss_integral(support, 0.0, t_sep, panels)
    momentum = m * end["v_projectile"][0] + M * end["v_target"][0]
    assert momentum + support_impulse == pytest.approx(m * v0, rel=1e-9)


# ---------------------------------------------------------------------------------------
# Limits and the paper's cases
# ---------------------------------------------------------------------------------------


def _hard_model(m, M, K, v0):
    """Section 4, elastic (ν = 1): V = m(1+ν)V0/(m+M), F = M·V·2π/T, Δ = V·T/2π."""
    V = 2.0 * m * v0 / (m + M)
    T = _period(M, K)
    return M * V * TWO_PI / T, V * T / TWO_PI


def test_stiff_contact_approaches_the_hard_projectile_model():
    errors = []
    for period_ratio in (5.0, 10.0, 20.0, 50.0, 200.0):
        m, k, M, K, zeta, v0 = case_from_ratios(period_ratio, 0.01, 0.0)
        got = twodof.peaks(m, k, M, K, zeta, v0)
        F, D = _hard_model(m, M, K, v0)
        errors.append(abs(float(got.reaction_force) / F - 1.0))
        assert float(got.displacement) == pytest.approx(D, rel=errors[-1] + 1e-12)
    assert errors[3] < 0.02  # T/Tm = 50, m ≪ M
    assert all(b < a for a, b in itertools.pairwise(errors))  # converges as k grows
    assert errors[-1] < 1e-4


def test_light_damping_barely_changes_the_hard_limit():
    m, k, M, K, _, v0 = case_from_ratios(50.0, 0.01, 0.0)
    F, _ = _hard_model(m, M, K, v0)
    got = twodof.peaks(m, k, M, K, 0.005, v0)
    assert float(got.reaction_force) == pytest.approx(F, rel=0.02)


def paper_section5():
    M, T = 100.0, 0.28
    return 10.0, 25.0e3, M, M * (TWO_PI / T) ** 2, 0.005, 10.0


def test_paper_section5_example():
    """The paper's Figures 10-11: peak reaction about 3.9 kN at about 0.10 s; contact about 4.8 kN."""
    got = twodof.peaks(*paper_section5())
    assert float(got.reaction_force) == pytest.approx(3.9e3, rel=0.02)
    assert float(got.time_of_peak_reaction) == pytest.approx(0.10, abs=0.005)
    assert float(got.contact_force) == pytest.approx(4.8e3, rel=0.02)
    # Delayed response (Figure 10): the contact force peaks long before the reaction.
    assert float(got.time_of_peak_contact) < 0.5 * float(got.time_of_peak_reaction)
    assert int(got.contacts) == 1
    # Precise values of this engine (checked against solve_ivp below).
    ref = reference_peaks(*paper_section5(), 0.3)
    assert float(got.reaction_force) == pytest.approx(ref["reaction"], rel=1e-8)
    assert float(got.contact_force) == pytest.approx(ref["contact"], rel=1e-8)


def test_paper_section5_reaction_below_the_generalised_cap():
    m, k, M, _, _, v0 = paper_section5()
    V = 2.0 * m * v0 / (m + M)  # Eq. 4a, ν = 1
    cap = M * V * TWO_PI / (TWO_PI * math.sqrt(m / k))  # M·V·2π/Tm
    assert cap == pytest.approx(9.09e3, rel=1e-3)
    assert float(twodof.peaks(*paper_section5()).reaction_force) < cap


@pytest.mark.parametrize("mass_ratio", [0.001, 0.01, 0.05])
def test_reaction_does_not_exceed_the_generalised_cap_when_m_is_small(mass_ratio):
    cases = [case_from_ratios(r, mass_ratio, 0.005) for r in np.geomspace(0.05, 50.0, 61)]
    m, k, M, K, zeta, v0 = (np.array(a) for a in zip(*cases, strict=True))
    got = twodof.peaks(m, k, M, K, zeta, v0)
    V = 2.0 * m * v0 / (m + M)
    cap = M * V * np.sqrt(k / m)
    assert np.all(got.reaction_force <= 1.0 * cap)


def test_lorry_on_a_pier():
    """A heavy lorry on a stiff pier: elastic 2DOF about 2.39 MN (generalised model with ν = 0: 949 kN)."""
    got = twodof.peaks(30.0e3, 300.0e3, 20.0e3, 100.0e6, 0.05, 25.0)
    assert float(got.reaction_force) == pytest.approx(2.39e6, rel=0.005)
    ref = reference_peaks(30.0e3, 300.0e3, 20.0e3, 100.0e6, 0.05, 25.0, float(got.end_time) + 0.2)
    assert float(got.reaction_force) == pytest.approx(ref["reaction"], rel=1e-8)
    generalised = 25.0 * math.sqrt(300.0e3 * 30.0e3) * 20.0e3 / 50.0e3  # ν = 0
    assert generalised == pytest.approx(949e3, rel=1e-3)
    assert float(got.reaction_force) > 2.0 * generalised


# ---------------------------------------------------------------------------------------
# Vectorisation, API and properties
# ---------------------------------------------------------------------------------------


FIELDS = (
    "reaction_force",
    "time_of_peak_reaction",
    "contact_force",
    "time_of_peak_contact",
    "displacement",
    "separation_time",
    "contacts",
    "end_time",
    "projectile_velocity",
    "target_velocity",
)


def test_vectorised_call_equals_scalar_calls():
    cases = random_cases(30, seed=7) + [case_from_ratios(8.7, 1.5, 0.05), (10.0, 2.5e4, 100.0, 0.0, 0.0, 10.0)]
    columns = [np.array(a).reshape(4, 8) for a in zip(*cases, strict=True)]
    batch = twodof.peaks(*columns)
    for i, case in enumerate(cases):
        one = twodof.peaks(*case)
        for name in FIELDS:
            got, want = getattr(batch, name).ravel()[i], getattr(one, name)
            assert getattr(one, name).shape == ()
            assert getattr(batch, name).shape == (4, 8)
            assert got == pytest.approx(float(want), rel=1e-12, abs=1e-15), name


def test_arguments_broadcast():
    m = np.array([[5.0], [10.0], [20.0]])
    v0 = np.array([5.0, 10.0])
    got = twodof.peaks(m, 25e3, 100.0, 5.0e4, 0.02, v0)
    assert got.reaction_force.shape == (3, 2)
    assert got.contacts.dtype.kind == "i"
    one = twodof.peaks(20.0, 25e3, 100.0, 5.0e4, 0.02, 5.0)
    assert got.reaction_force[2, 0] == pytest.approx(float(one.reaction_force), rel=1e-12)


@settings(max_examples=30, deadline=None)
@given(period_ratios, mass_ratios, st.floats(0.0, 0.3), st.floats(0.1, 10.0))
def test_response_is_proportional_to_the_impact_speed(period_ratio, mass_ratio, zeta, scale):
    case = case_from_ratios(period_ratio, mass_ratio, zeta)
    base = twodof.peaks(*case)
    scaled = twodof.peaks(*case[:5], case[5] * scale)
    for name in ("reaction_force", "contact_force", "displacement"):
        assert float(getattr(scaled, name)) == pytest.approx(scale * float(getattr(base, name)), rel=1e-9)
    for name in ("time_of_peak_reaction", "separation_time", "end_time"):
        assert float(getattr(scaled, name)) == pytest.approx(float(getattr(base, name)), rel=1e-9)
    assert int(scaled.contacts) == int(base.contacts)


@settings(max_examples=25, deadline=None)
@given(period_ratios, mass_ratios, st.floats(0.0, 0.2))
def test_time_history_agrees_with_peaks(period_ratio, mass_ratio, zeta):
    case = case_from_ratios(period_ratio, mass_ratio, zeta)
    K = case[3]
    got = twodof.peaks(*case)
    t = np.linspace(0.0, float(got.end_time), 3001)
    h = twodof.time_history(*case, t)
    assert np.max(h["reaction_force"]) <= float(got.reaction_force) * (1 + 1e-12)
    assert np.max(h["contact_force"]) <= float(got.contact_force) * (1 + 1e-12)
    at = twodof.time_history(*case, np.array([float(got.time_of_peak_reaction), float(got.time_of_peak_contact)]))
    assert at["reaction_force"][0] == pytest.approx(float(got.reaction_force), rel=1e-12)
    assert at["contact_force"][1] == pytest.approx(float(got.contact_force), rel=1e-12)
    c = twodof.dashpot_coefficient(case[4], K, case[2])
    assert np.allclose(h["reaction_force"], K * h["x_target"] + c * h["v_target"])  # spring and dashpot
    gap = h["x_projectile"] - h["x_target"]
    assert np.all(h["contact_force"] >= 0.0)
    assert np.all(gap[h["contact_force"] == 0.0] <= 1e-12 * float(got.displacement) + 1e-15)
    # The state is continuous across the separation.
    ts = float(got.separation_time)
    around = twodof.time_history(*case, np.array([ts * (1 - 1e-12), ts * (1 + 1e-12)]))
    for key in ("x_projectile", "x_target", "v_projectile", "v_target"):
        assert around[key][0] == pytest.approx(around[key][1], rel=1e-8, abs=1e-10)


def test_duration_stops_the_run():
    case = paper_section5()
    short = twodof.peaks(*case, duration=0.02)  # still in contact
    assert float(short.end_time) == 0.02
    assert np.isnan(short.separation_time) and int(short.contacts) == 1
    h = twodof.time_history(*case, np.linspace(0.0, 0.02, 2001))
    assert float(short.displacement) == pytest.approx(h["x_target"].max(), rel=1e-6)
    long = twodof.peaks(*case, duration=2.0)
    full = twodof.peaks(*case)
    assert float(long.end_time) == 2.0
    assert float(long.reaction_force) >= float(full.reaction_force)
    ref = reference_peaks(*case, 2.0)
    assert float(long.reaction_force) == pytest.approx(ref["reaction"], rel=1e-7)
    assert int(long.contacts) == ref["contacts"]


def test_default_run_ends_at_the_first_target_peak_after_separation():
    case = paper_section5()
    got = twodof.peaks(*case)
    assert float(got.end_time) > float(got.separation_time)
    h = twodof.time_history(*case, np.array([float(got.end_time)]))
    assert h["v_target"][0] == pytest.approx(0.0, abs=1e-9 * case[5])
    assert float(twodof.default_duration(*case)) > float(got.end_time)


def test_critical_damping_is_continuous():
    base = case_from_ratios(1.0, 0.3, 1.0)
    near = [twodof.peaks(*base[:4], z, base[5]) for z in (1.0 - 1e-9, 1.0, 1.0 + 1e-9)]
    for a in near[1:]:
        assert float(a.reaction_force) == pytest.approx(float(near[0].reaction_force), rel=1e-7)


def test_time_history_at_start():
    h = twodof.time_history(*paper_section5(), np.array([0.0]))
    assert h["v_projectile"][0] == pytest.approx(10.0)
    assert abs(h["x_target"][0]) < 1e-15 and h["contact_force"][0] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize(
    "args",
    [
        (0.0, 1e4, 100.0, 1e5, 0.0, 10.0),
        (10.0, -1.0, 100.0, 1e5, 0.0, 10.0),
        (10.0, 1e4, 100.0, -1.0, 0.0, 10.0),
        (10.0, 1e4, 100.0, 1e5, -0.1, 10.0),
        (10.0, 1e4, 100.0, 1e5, 0.0, 0.0),
        (10.0, 1e4, np.nan, 1e5, 0.0, 10.0),
    ],
)
def test_invalid_inputs_are_rejected(args):
    with pytest.raises(ValueError):
        twodof.peaks(*args)


def test_time_history_rejects_arrays_and_negative_times():
    with pytest.raises(ValueError):
        twodof.time_history(np.array([1.0, 2.0]), 1e4, 100.0, 1e5, 0.0, 10.0, [0.0])
    with pytest.raises(ValueError):
        twodof.time_history(10.0, 1e4, 100.0, 1e5, 0.0, 10.0, [-1.0])
    with pytest.raises(ValueError):
        twodof.peaks(10.0, 1e4, 100.0, 1e5, 0.0, 10.0, duration=0.0)


def test_no_warnings_on_ordinary_cases():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        twodof.peaks(*(np.array(a) for a in zip(*REFERENCE_CASES, strict=True)))


def test_dashpot_coefficient_formula():
    assert twodof.dashpot_coefficient(0.05, 1.0e8, 2.0e4) == pytest.approx(2 * 0.05 * math.sqrt(2.0e12))
    assert "Figure 9" in twodof.dashpot_coefficient.ref
    assert twodof.dashpot_coefficient.placeholders == ["zeta", "K", "M"]


def test_a_time_history_ending_at_the_separation_itself_finishes_there():
    """The run stops at its last sample time even when an event falls on it to the last bit (the
    separation here): it ran 20 000 windows of no length before, and now one contact phase."""
    case = case_from_ratios(5.804715642072467, 2.6443055571417973, 0.0)
    t_sep = float(twodof.peaks(*case).separation_time)
    at = twodof.time_history(*case, np.array([t_sep]))
    near = twodof.time_history(*case, np.array([t_sep * (1 - 1e-12)]))
    assert at["v_projectile"][0] == pytest.approx(near["v_projectile"][0], rel=1e-9)
    assert at["v_target"][0] == pytest.approx(near["v_target"][0], rel=1e-9)
    assert at["contact_force"][0] == 0.0  # separated


def test_a_time_history_past_the_window_limit_fails_loudly(monkeypatch):
    """Samples the run never reached are not extrapolated from its last phase: it raises."""
    from actions_cli.errors import CalculationError

    case = case_from_ratios(5.0, 0.5, 0.0)
    monkeypatch.setattr(twodof, "_MAX_WINDOWS", 1)  # the first contact phase only
    with pytest.raises(CalculationError, match="window limit"):
        twodof.time_history(*case, np.linspace(0.0, 50.0, 11))
