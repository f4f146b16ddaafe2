"""Column/beam stiffness and effective mass at a point (actions_cli.mechanics.members).

Expected numbers are hand-derived closed forms, textbook values (Rayleigh effective masses
of the static deflected shape), or an independent numpy finite-element model (cubic Hermite beam
elements) integrated with scipy.integrate.quad, never values from the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from actions_cli.mechanics import members as mb

SUPPORTS = ["cantilever", "propped", "fixed-fixed", "pinned-pinned"]


# --------------------------------------------------------------------------- independent FE model


def _hermite(xi, le):
    """Cubic Hermite shape functions on an element of length le, xi in [0, 1]."""
    return np.array(
        [
            1 - 3 * xi**2 + 2 * xi**3,
            le * (xi - 2 * xi**2 + xi**3),
            3 * xi**2 - 2 * xi**3,
            le * (-(xi**2) + xi**3),
        ]
    )


def fe_solve(support, L, a, EI=1.0, n=12):
    """Unit lateral load at a; returns (nodes, w, theta) of an Euler–Bernoulli FE model.

    Nodes include the load point, so the Hermite solution is exact (the exact solution is a
    cubic in each element).
    """
    nodes = np.unique(np.concatenate([np.linspace(0, a, n + 1), np.linspace(a, L, n + 1)]))
    ndof = 2 * len(nodes)
    Kg = np.zeros((ndof, ndof))
    for e in range(len(nodes) - 1):
        le = nodes[e + 1] - nodes[e]
        k = (
            EI
            / le**3
            * np.array(
                [
                    [12, 6 * le, -12, 6 * le],
                    [6 * le, 4 * le**2, -6 * le, 2 * le**2],
                    [-12, -6 * le, 12, -6 * le],
                    [6 * le, 2 * le**2, -6 * le, 4 * le**2],
                ]
            )
        )
        idx = np.arange(2 * e, 2 * e + 4)
        Kg[np.ix_(idx, idx)] += k
    f = np.zeros(ndof)
    f[2 * int(np.argmin(abs(nodes - a)))] = 1.0
    last = 2 * (len(nodes) - 1)
    fixed = {
        "cantilever": [0, 1],
        "propped": [0, 1, last],
        "fixed-fixed": [0, 1, last, last + 1],
        "pinned-pinned": [0, last],
    }[support]
    free = np.setdiff1d(np.arange(ndof), fixed)
    u = np.zeros(ndof)
    u[free] = np.linalg.solve(Kg[np.ix_(free, free)], f[free])
    return nodes, u[0::2], u[1::2]


def fe_deflection(nodes, w, th, z, e=None):
    """Hermite interpolation of the FE solution at z (in element e if given)."""
    if e is None:
        e = min(int(np.searchsorted(nodes, z, side="right")) - 1, len(nodes) - 2)
    le = nodes[e + 1] - nodes[e]
    N = _hermite((z - nodes[e]) / le, le)
    return N @ np.array([w[e], th[e], w[e + 1], th[e + 1]])


def fe_effective_mass_ratio(support, L, a):
    """(1/L)∫ψ² dz by quad, element by element, of the FE solution normalised at a."""
    nodes, w, th = fe_solve(support, L, a)
    wa = w[int(np.argmin(abs(nodes - a)))]
    total = sum(
        quad(
            lambda z, e=e: (fe_deflection(nodes, w, th, z, e) / wa) ** 2,
            nodes[e],
            nodes[e + 1],
        )[0]
        for e in range(len(nodes) - 1)
    )
    return total / L


# --------------------------------------------------------------------------- sections


def test_circular_section():
    # D = 1.2 m: A = π·1.44/4 = 1.130973 m²; I = π·2.0736/64 = 0.1017876 m⁴
    s = mb.circular_section(1.2)
    assert s.area == pytest.approx(1.1309734, rel=1e-7)
    assert s.second_moment == pytest.approx(0.10178760, rel=1e-7)


def test_rectangular_section_depth_in_direction_of_impact():
    # b = 0.6 m across, d = 1.2 m along the impact: A = 0.72 m², I = 0.6·1.728/12 = 0.0864 m⁴
    s = mb.rectangular_section(width=0.6, depth=1.2)
    assert s.area == pytest.approx(0.72)
    assert s.second_moment == pytest.approx(0.0864)


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan")])
def test_section_dimensions_must_be_positive(bad):
    with pytest.raises(ValueError):
        mb.circular_section(bad)
    with pytest.raises(ValueError):
        mb.rectangular_section(bad, 1.0)


def test_mass_per_length():
    # 2500 kg/m³ × 0.72 m² = 1800 kg/m
    assert mb.mass_per_length(2500.0, 0.72) == pytest.approx(1800.0)


# --------------------------------------------------------------------------- stiffness, closed forms


E, I, L = 32e9, 0.1, 7.0
EI = E * I


def test_cantilever_stiffness_at_impact_point():
    # 3EI/a³ with a = 1.2 m: 3·3.2e9/1.728 = 5.5556e9 N/m
    assert mb.point_stiffness("cantilever", E, I, L, 1.2) == pytest.approx(3 * EI / 1.2**3, rel=1e-12)
    assert mb.point_stiffness("cantilever", E, I, L, 1.2) == pytest.approx(5.555556e9, rel=1e-6)


def test_cantilever_stiffness_at_tip():
    assert mb.point_stiffness("cantilever", E, I, L, L) == pytest.approx(3 * EI / L**3, rel=1e-12)


def test_fixed_fixed_midspan_stiffness():
    assert mb.point_stiffness("fixed-fixed", E, I, L, L / 2) == pytest.approx(192 * EI / L**3, rel=1e-12)


def test_propped_midspan_stiffness():
    assert mb.point_stiffness("propped", E, I, L, L / 2) == pytest.approx(768 * EI / (7 * L**3), rel=1e-12)


def test_pinned_midspan_stiffness():
    assert mb.point_stiffness("pinned-pinned", E, I, L, L / 2) == pytest.approx(48 * EI / L**3, rel=1e-12)


def test_propped_stiffness_off_centre_hand_value():
    # Fixed at z = 0, pinned at z = L, load at a (superposition of the cantilever under P and
    # the prop reaction R = Pa²(3L − a)/(2L³)): δ = a³b²(3L + b)/(12EIL³).
    # L = 1, a = 0.25, b = 0.75: δ·EI = 0.015625·0.5625·3.75/12 = 0.00274658203125
    assert 1 / mb.point_stiffness("propped", 1.0, 1.0, 1.0, 0.25) == pytest.approx(0.00274658203125, rel=1e-12)


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("frac", [0.15, 0.3, 0.5, 0.72, 0.9])
def test_stiffness_matches_finite_elements(support, frac):
    Lm, a = 6.0, 6.0 * frac
    nodes, w, _ = fe_solve(support, Lm, a, EI=EI)
    delta_a = w[int(np.argmin(abs(nodes - a)))]
    assert mb.point_stiffness(support, E, I, Lm, a) == pytest.approx(1 / delta_a, rel=1e-8)


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("frac", [0.2, 0.5, 0.8])
def test_deflected_shape_matches_finite_elements(support, frac):
    Lm, a = 5.0, 5.0 * frac
    nodes, w, th = fe_solve(support, Lm, a, EI=EI)
    z = np.linspace(0, Lm, 37)
    expected = np.array([fe_deflection(nodes, w, th, zi) for zi in z])
    got = mb.static_deflected_shape(support, Lm, a, z, EI=EI)
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9 * np.max(abs(expected)))


def test_cantilever_tip_at_impact_full_load_point():
    # Cantilever with impact at the tip: deflected shape under a tip load z²(3L − z)/(6EI)
    z = np.array([0.0, 1.0, 2.0])
    np.testing.assert_allclose(mb.static_deflected_shape("cantilever", 2.0, 2.0, z), z**2 * (6 - z) / 6)


def test_normalised_shape_is_one_at_impact():
    for support in SUPPORTS:
        assert mb.normalised_shape(support, 4.0, 1.3, 1.3) == pytest.approx(1.0)


# --------------------------------------------------------------------------- effective mass


def test_effective_mass_simply_supported_midspan():
    # textbook closed form: simply supported beam at midspan 17/35 = 0.486 of the mass
    assert mb.effective_mass("pinned-pinned", 1000.0, 4.0, 2.0) == pytest.approx(17 / 35 * 4000.0, rel=1e-12)


def test_effective_mass_cantilever_tip():
    # textbook closed form: cantilever at its tip 33/140 = 0.236
    assert mb.effective_mass("cantilever", 1000.0, 4.0, 4.0) == pytest.approx(33 / 140 * 4000.0, rel=1e-12)


def test_effective_mass_fixed_fixed_midspan():
    # textbook closed form: fixed–fixed at midspan 13/35 = 0.371
    assert mb.effective_mass("fixed-fixed", 1000.0, 4.0, 2.0) == pytest.approx(13 / 35 * 4000.0, rel=1e-12)


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("frac", [0.17, 0.4, 0.5, 0.65, 0.95])
def test_effective_mass_ratio_matches_quad_of_fe_shape(support, frac):
    Lm = 7.0
    a = Lm * frac
    expected = fe_effective_mass_ratio(support, Lm, a)
    assert mb.mass_participation(support, Lm, a) == pytest.approx(expected, rel=1e-8)
    assert mb.effective_mass(support, 2827.0, Lm, a) == pytest.approx(expected * 2827.0 * Lm, rel=1e-8)


def test_cantilever_top_mass_contribution():
    # Cantilever, load at a: ψ(L) = a²(3L − a)/6 ÷ a³/3 = (3L − a)/(2a); L = 7, a = 3.5 → 2.5
    m0 = mb.effective_mass("cantilever", 1000.0, 7.0, 3.5)
    m1 = mb.effective_mass("cantilever", 1000.0, 7.0, 3.5, top_mass=2000.0)
    assert m1 - m0 == pytest.approx(2000.0 * 2.5**2)
    assert mb.top_shape_value("cantilever", 7.0, 3.5) == pytest.approx(2.5)
    # impact at the tip: the top mass moves with the impact point
    tip = mb.effective_mass("cantilever", 1000.0, 7.0, 7.0, top_mass=2000.0)
    assert tip == pytest.approx(33 / 140 * 7000.0 + 2000.0)


@pytest.mark.parametrize("support", ["propped", "fixed-fixed", "pinned-pinned"])
def test_top_mass_adds_nothing_when_top_is_held(support):
    assert mb.top_shape_value(support, 7.0, 2.0) == 0.0
    assert mb.effective_mass(support, 1000.0, 7.0, 2.0, top_mass=5e5) == mb.effective_mass(support, 1000.0, 7.0, 2.0)


def test_vectorised_over_impact_height():
    a = np.array([0.5, 1.2, 3.0, 6.9])
    got = mb.effective_mass("propped", 1500.0, 7.0, a)
    expected = [mb.effective_mass("propped", 1500.0, 7.0, float(x)) for x in a]
    np.testing.assert_allclose(got, expected, rtol=1e-14)
    k = mb.point_stiffness("fixed-fixed", E, I, 7.0, a)
    np.testing.assert_allclose(
        k,
        [mb.point_stiffness("fixed-fixed", E, I, 7.0, float(x)) for x in a],
        rtol=1e-14,
    )


# Exact first-mode eigenvalues β₁L of uniform Euler–Bernoulli members (standard tables).
BETA1_L = {
    "cantilever": 1.8751040687,
    "propped": 3.9266023120,
    "fixed-fixed": 4.7300407449,
    "pinned-pinned": math.pi,
}


@settings(max_examples=60, deadline=None)
@given(
    support=st.sampled_from(SUPPORTS),
    frac=st.floats(0.02, 0.98),
    Lm=st.floats(1.0, 30.0),
    mu=st.floats(10.0, 1e5),
    EIv=st.floats(1e5, 1e11),
)
def test_rayleigh_quotient_bounds_fundamental_frequency(support, frac, Lm, mu, EIv):
    # Rayleigh's principle: K/M_eff from any admissible shape ≥ ω₁² = (β₁L)⁴ EI/(μL⁴).
    a = frac * Lm
    w2 = mb.point_stiffness(support, EIv, 1.0, Lm, a) / mb.effective_mass(support, mu, Lm, a)
    assert w2 >= BETA1_L[support] ** 4 * EIv / (mu * Lm**4) * (1 - 1e-9)


def test_rayleigh_cantilever_tip_value():
    # static tip shape: ω² = (3EI/L³)/(33/140 μL) = 420/33 EI/(μL⁴) = 12.7273 (exact 12.362)
    assert mb.point_stiffness("cantilever", 1, 1, 1, 1) / mb.effective_mass("cantilever", 1, 1, 1) == pytest.approx(
        420 / 33
    )


@settings(max_examples=80, deadline=None)
@given(
    support=st.sampled_from(SUPPORTS),
    frac=st.floats(0.05, 0.95),
    Lm=st.floats(0.5, 40.0),
    Ev=st.floats(1e6, 3e11),
    Iv=st.floats(1e-6, 5.0),
    c=st.floats(0.01, 100.0),
)
def test_stiffness_scales_with_EI(support, frac, Lm, Ev, Iv, c):
    a = frac * Lm
    k = mb.point_stiffness(support, Ev, Iv, Lm, a)
    assert k > 0
    assert mb.point_stiffness(support, c * Ev, Iv, Lm, a) == pytest.approx(c * k, rel=1e-9)
    assert mb.point_stiffness(support, Ev, c * Iv, Lm, a) == pytest.approx(c * k, rel=1e-9)
    assert mb.point_stiffness(support, Ev * Iv, 1.0, Lm, a) == pytest.approx(k, rel=1e-9)


@settings(max_examples=80, deadline=None)
@given(
    support=st.sampled_from(SUPPORTS),
    frac=st.floats(0.02, 0.98),
    Lm=st.floats(0.5, 40.0),
    mu=st.floats(1.0, 1e5),
    c=st.floats(0.01, 100.0),
    top=st.floats(0.0, 1e6),
)
def test_effective_mass_scales_with_mass_per_length(support, frac, Lm, mu, c, top):
    a = frac * Lm
    m = mb.effective_mass(support, mu, Lm, a)
    assert m > 0
    assert mb.effective_mass(support, c * mu, Lm, a) == pytest.approx(c * m, rel=1e-9)
    assert mb.effective_mass(support, mu, Lm, a, top_mass=top) >= m


@settings(max_examples=80, deadline=None)
@given(
    support=st.sampled_from(SUPPORTS),
    frac=st.floats(0.02, 0.98),
    Lm=st.floats(0.5, 40.0),
    mu=st.floats(1.0, 1e5),
    top=st.floats(0.0, 1e6),
)
def test_effective_mass_bounded_by_total_mass_times_peak_shape(support, frac, Lm, mu, top):
    # 0 < M_eff ≤ (μL + m_top)·max ψ², with ψ sampled on a fine grid (ψ is normalised to 1
    # at the impact point, so max ψ ≥ 1; it is 1 only where the member deflects most).
    a = frac * Lm
    peak = float(np.max(np.abs(mb.normalised_shape(support, Lm, a, np.linspace(0, Lm, 4001)))))
    m = mb.effective_mass(support, mu, Lm, a, top_mass=top)
    assert 0 < m <= (mu * Lm + top) * peak**2 * (1 + 1e-9)


@settings(max_examples=40, deadline=None)
@given(
    support=st.sampled_from(["cantilever", "fixed-fixed", "pinned-pinned"]),
    Lm=st.floats(0.5, 40.0),
    mu=st.floats(1.0, 1e5),
    top=st.floats(0.0, 1e6),
)
def test_effective_mass_at_most_total_when_struck_where_it_deflects_most(support, Lm, mu, top):
    # Cantilever tip, midspan of a symmetric member: 0 ≤ ψ ≤ 1, so 0 < M_eff ≤ μL + m_top.
    a = Lm if support == "cantilever" else Lm / 2
    m = mb.effective_mass(support, mu, Lm, a, top_mass=top)
    assert 0 < m <= (mu * Lm + top) * (1 + 1e-12)


def test_low_impact_on_cantilever_exceeds_member_mass():
    # Hand integration for a cantilever struck at a: ψ = z²(3a − z)/(2a³) below a gives
    # 33a/140; ψ = (3z − a)/(2a) above gives ((3L − a)³ − 8a³)/(36a²). L = 7, a = 1.2:
    # (0.282857 + (7762.392 − 13.824)/51.84)/7 = (0.282857 + 149.4708)/7 = 21.393
    a, Lm = 1.2, 7.0
    expected = (33 * a / 140 + ((3 * Lm - a) ** 3 - 8 * a**3) / (36 * a**2)) / Lm
    assert expected == pytest.approx(21.393, abs=1e-3)
    assert mb.mass_participation("cantilever", Lm, a) == pytest.approx(expected, rel=1e-12)
    assert expected > 20  # an impact low on a cantilever engages a "mass" > 20× the column's


# --------------------------------------------------------------------------- validation


@pytest.mark.parametrize("a", [0.0, -0.5, 7.01, float("nan")])
def test_cantilever_impact_height_out_of_range(a):
    with pytest.raises(ValueError, match="impact height"):
        mb.point_stiffness("cantilever", E, I, 7.0, a)
    with pytest.raises(ValueError, match="impact height"):
        mb.effective_mass("cantilever", 1000.0, 7.0, a)


@pytest.mark.parametrize("support", ["propped", "fixed-fixed", "pinned-pinned"])
@pytest.mark.parametrize("a", [0.0, 7.0, 8.0, -1.0])
def test_held_top_impact_height_out_of_range(support, a):
    with pytest.raises(ValueError, match=r"0 < a < L"):
        mb.point_stiffness(support, E, I, 7.0, a)
    with pytest.raises(ValueError, match="impact height"):
        mb.effective_mass(support, 1000.0, 7.0, a)
    with pytest.raises(ValueError, match="impact height"):
        mb.static_deflected_shape(support, 7.0, a, 1.0)


def test_impact_height_error_in_array_names_bad_value():
    with pytest.raises(ValueError, match="a = 9"):
        mb.effective_mass("cantilever", 1000.0, 7.0, np.array([1.0, 9.0]))


def test_unknown_support_lists_valid_supports():
    with pytest.raises(ValueError, match="cantilever, propped, fixed-fixed, pinned-pinned"):
        mb.point_stiffness("clamped", E, I, 7.0, 1.0)


def test_bad_length_and_heights():
    with pytest.raises(ValueError, match="length"):
        mb.point_stiffness("cantilever", E, I, 0.0, 1.0)
    with pytest.raises(ValueError, match="within the member"):
        mb.static_deflected_shape("cantilever", 7.0, 1.0, np.array([0.0, 7.5]))
    with pytest.raises(ValueError, match="negative"):
        mb.effective_mass("cantilever", -1.0, 7.0, 1.0)


def test_stiffness_formulas_carry_references():
    for f in mb.STIFFNESS_FORMULAS.values():
        assert f.ref and f.result_unit == "N/m"
        assert set(f.placeholders) <= set(f.units)
