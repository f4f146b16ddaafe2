"""Member targets: section properties, Rayleigh and modal effective mass with added and lumped
masses, and the static action effects of a point load (mechanics.sections, members, modes, beams).

Expected numbers come from published section tables, textbook closed forms (17/35 μL,
48EI/L³, 33/140 μL, 13/35 μL, Roark's Table 8.1 values at midspan), transcendental frequency
equations solved here with scipy, numerical integration of geometry with scipy, and an
independent finite-element beam model written in this file (uniform mesh, scipy's generalised
eigensolver, reactions from the assembled stiffness) — never from the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import dblquad, quad
from scipy.optimize import brentq

from actions_cli.mechanics import beams, members, modes, sections

SUPPORTS = ["cantilever", "propped", "fixed-fixed", "pinned-pinned"]
MM = 1e-3

# --------------------------------------------------------------------------- sections


def test_universal_beam_with_root_fillets_matches_the_published_table():
    # OneSteel, Hot Rolled and Structural Steel Products, 3rd ed. (2003), Table 15: 310UB46.2
    # d = 307, bf = 166, tf = 11.8, tw = 6.7, r1 = 11.4 mm; Ag = 5930 mm², Ix = 100e6 mm⁴, Iy = 9.01e6 mm⁴.
    dims = dict(depth=307 * MM, flange_width=166 * MM, flange_thickness=11.8 * MM, web_thickness=6.7 * MM)
    major = sections.section_properties("i-section", "major", root_radius=11.4 * MM, **dims)
    minor = sections.section_properties("i-section", "minor", root_radius=11.4 * MM, **dims)
    assert major.area / MM**2 == pytest.approx(5930, rel=2e-3)  # the table rounds to 3 figures
    assert major.second_moment / MM**4 == pytest.approx(100e6, rel=5e-3)
    assert minor.second_moment / MM**4 == pytest.approx(9.01e6, rel=5e-3)


def test_310ub40_4_with_root_fillets():
    # Same table: 310UB40.4 d = 304, bf = 165, tf = 10.2, tw = 6.1, r1 = 11.4 mm;
    # Ag = 5210 mm², Ix = 86.4e6 mm⁴, Iy = 7.65e6 mm⁴.
    dims = dict(depth=304 * MM, flange_width=165 * MM, flange_thickness=10.2 * MM, web_thickness=6.1 * MM)
    major = sections.section_properties("i-section", "major", root_radius=11.4 * MM, **dims)
    minor = sections.section_properties("i-section", "minor", root_radius=11.4 * MM, **dims)
    assert major.area / MM**2 == pytest.approx(5210, rel=2e-3)
    assert major.second_moment / MM**4 == pytest.approx(86.4e6, rel=5e-3)
    assert minor.second_moment / MM**4 == pytest.approx(7.65e6, rel=5e-3)


def test_i_section_plates_by_hand():
    # 304 × 165 × 10.2 / 6.1 without fillets: A = 2·165·10.2 + 283.6·6.1 = 5095.96 mm²;
    # Ix = (165·304³ − 158.9·283.6³)/12; Iy = (2·10.2·165³ + 283.6·6.1³)/12.
    dims = dict(depth=304 * MM, flange_width=165 * MM, flange_thickness=10.2 * MM, web_thickness=6.1 * MM)
    p = sections.section_properties("i-section", "major", **dims)
    assert p.area / MM**2 == pytest.approx(5095.96, rel=1e-12)
    assert p.second_moment / MM**4 == pytest.approx((165 * 304**3 - 158.9 * 283.6**3) / 12, rel=1e-12)
    q = sections.section_properties("i-section", "minor", **dims)
    assert q.second_moment / MM**4 == pytest.approx((2 * 10.2 * 165**3 + 283.6 * 6.1**3) / 12, rel=1e-12)


def test_fillet_geometry_by_numerical_integration():
    # The fillet between faces x = 0 and y = 0 with the circle (x−r)² + (y−r)² = r² (r = 1):
    # 0 <= y <= r − sqrt(r² − (x − r)²) for 0 <= x <= r.
    r = 1.0
    top = lambda x: r - math.sqrt(r * r - (x - r) ** 2)  # noqa: E731
    area, _ = dblquad(lambda y, x: 1.0, 0, r, 0, top)
    first, _ = dblquad(lambda y, x: y, 0, r, 0, top)
    second, _ = dblquad(lambda y, x: y * y, 0, r, 0, top)
    assert sections.fillet_area(r) == pytest.approx(area, rel=1e-9)
    assert sections.fillet_centroid(r) == pytest.approx(first / area, rel=1e-9)
    Ar, yr = sections.fillet_area(r), sections.fillet_centroid(r)
    assert sections.fillet_own_moment(r, Ar, yr) == pytest.approx(second - area * (first / area) ** 2, rel=1e-8)


def test_solid_and_hollow_sections_by_hand():
    circle = sections.section_properties("circular", diameter=1.5)
    assert circle.area == pytest.approx(math.pi * 1.5**2 / 4)
    assert circle.second_moment == pytest.approx(math.pi * 1.5**4 / 64)
    chs = sections.section_properties("hollow-circular", diameter=0.2191, thickness=0.0082)
    assert chs.area == pytest.approx(math.pi / 4 * (0.2191**2 - 0.2027**2))
    assert chs.second_moment == pytest.approx(math.pi / 64 * (0.2191**4 - 0.2027**4))
    rhs = sections.section_properties("hollow-rectangular", "major", depth=0.2, width=0.1, thickness=0.01)
    assert rhs.area == pytest.approx(0.2 * 0.1 - 0.18 * 0.08)
    assert rhs.second_moment == pytest.approx((0.1 * 0.2**3 - 0.08 * 0.18**3) / 12)
    rhs_minor = sections.section_properties("hollow-rectangular", "minor", depth=0.2, width=0.1, thickness=0.01)
    assert rhs_minor.second_moment == pytest.approx((0.2 * 0.1**3 - 0.18 * 0.08**3) / 12)
    rect = sections.section_properties("rectangular", "minor", depth=0.6, width=0.3)
    assert rect.second_moment == pytest.approx(0.6 * 0.3**3 / 12)
    given_props = sections.section_properties("properties", second_moment=2e-4, area=1e-2)
    assert given_props == (1e-2, 2e-4)


@pytest.mark.parametrize(
    "shape, dims, key",
    [
        ("hollow-circular", dict(diameter=0.1, thickness=0.06), "thickness"),
        ("hollow-rectangular", dict(depth=0.1, width=0.2, thickness=0.05), "thickness"),
        ("i-section", dict(depth=0.1, flange_width=0.1, flange_thickness=0.05, web_thickness=0.01), "flange_thickness"),
        ("i-section", dict(depth=0.3, flange_width=0.1, flange_thickness=0.01, web_thickness=0.2), "web_thickness"),
        ("hollow-circular", dict(diameter=0.1, thickness=0.0), "thickness"),
        (
            "i-section",
            dict(depth=0.3, flange_width=0.1, flange_thickness=0.01, web_thickness=0.01, root_radius=0.05),
            "root_radius",
        ),
    ],
)
def test_impossible_sections_name_the_dimension(shape, dims, key):
    problems = sections.dimension_problems(shape, dims)
    assert [k for k, _ in problems] == [key]
    with pytest.raises(ValueError, match=key):
        sections.section_properties(shape, **dims)


def test_a_tube_of_half_the_diameter_is_the_solid_circle():
    solid = sections.section_properties("circular", diameter=0.3)
    full = sections.section_properties("hollow-circular", diameter=0.3, thickness=0.15)
    assert full.area == pytest.approx(solid.area) and full.second_moment == pytest.approx(solid.second_moment)


# --------------------------------------------------------------------------- independent FE model


def _fe(support, L, EI, mu, points, lumped=(), n=400):
    """Uniform Hermite mesh of n elements (points must fall on nodes): global K, M and node positions."""
    x = np.linspace(0.0, L, n + 1)
    for p in points:
        assert np.min(np.abs(x - p)) < 1e-9 * L, "test points must be mesh nodes"
    h = L / n
    k = (EI / h**3) * np.array(
        [
            [12, 6 * h, -12, 6 * h],
            [6 * h, 4 * h**2, -6 * h, 2 * h**2],
            [-12, -6 * h, 12, -6 * h],
            [6 * h, 2 * h**2, -6 * h, 4 * h**2],
        ]
    )
    m = (mu * h / 420) * np.array(
        [
            [156, 22 * h, 54, -13 * h],
            [22 * h, 4 * h**2, 13 * h, -3 * h**2],
            [54, 13 * h, 156, -22 * h],
            [-13 * h, -3 * h**2, -22 * h, 4 * h**2],
        ]
    )
    nd = 2 * (n + 1)
    K = np.zeros((nd, nd))
    M = np.zeros((nd, nd))
    for e in range(n):
        K[2 * e : 2 * e + 4, 2 * e : 2 * e + 4] += k
        M[2 * e : 2 * e + 4, 2 * e : 2 * e + 4] += m
    for xi, mi in lumped:
        j = int(np.argmin(np.abs(x - xi)))
        M[2 * j, 2 * j] += mi
    last = 2 * n
    held = {
        "cantilever": [0, 1],
        "propped": [0, 1, last],
        "fixed-fixed": [0, 1, last, last + 1],
        "pinned-pinned": [0, last],
    }[support]
    free = np.setdiff1d(np.arange(nd), held)
    return x, K, M, free, held


def fe_static(support, L, EI, a, n=400):
    """Deflections under a unit load at a, and the support reactions (forces at the held deflection DOFs)."""
    x, K, _, free, held = _fe(support, L, EI, 1.0, [a], n=n)
    f = np.zeros(len(K))
    j = int(np.argmin(np.abs(x - a)))
    f[2 * j] = 1.0
    u = np.zeros(len(K))
    u[free] = np.linalg.solve(K[np.ix_(free, free)], f[free])
    r = K @ u - f  # support forces on the member
    return x, u[0::2], {d: r[d] for d in held}, j


def fe_first_mode(support, L, EI, mu, a, lumped=(), n=160):
    x, K, M, free, _ = _fe(support, L, EI, mu, [a] + [p for p, _ in lumped], lumped, n)
    # the largest eigenvalue of M φ = (1/ω²) K φ (full relative precision, unlike the smallest of K φ = ω² M φ)
    nf = len(free)
    w, v = scipy.linalg.eigh(M[np.ix_(free, free)], K[np.ix_(free, free)], subset_by_index=[nf - 1, nf - 1])
    phi = np.zeros(len(K))
    phi[free] = v[:, 0]
    gen = phi @ M @ phi
    j = int(np.argmin(np.abs(x - a)))
    return 1.0 / math.sqrt(w[0]), gen / phi[2 * j] ** 2, phi[0::2]


def fe_rayleigh_mass(support, L, mu, a, lumped=(), n=40):
    """∫ μ ψ² dx + Σ m ψ(x)² with ψ the FE static shape normalised at a (Hermite interpolation, quad)."""
    x, K, _, free, _ = _fe(support, L, 1.0, 1.0, [a] + [p for p, _ in lumped], n=n)
    j = int(np.argmin(np.abs(x - a)))
    f = np.zeros(len(K))
    f[2 * j] = 1.0
    u = np.zeros(len(K))
    u[free] = np.linalg.solve(K[np.ix_(free, free)], f[free])
    h = L / n

    def psi(z):
        e = min(int(z / h), n - 1)
        s = (z - e * h) / h
        N = [1 - 3 * s**2 + 2 * s**3, h * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3, h * (-(s**2) + s**3)]
        return float(np.dot(N, u[2 * e : 2 * e + 4])) / u[2 * j]

    total = sum(quad(lambda z: psi(z) ** 2, x[e], x[e + 1])[0] for e in range(n))
    return mu * total + sum(m * psi(p) ** 2 for p, m in lumped)


# --------------------------------------------------------------------------- closed forms


@pytest.mark.parametrize(
    "support, a, alpha, k",
    [
        ("pinned-pinned", 0.5, 17 / 35, 48.0),
        ("cantilever", 1.0, 33 / 140, 3.0),
        ("fixed-fixed", 0.5, 13 / 35, 192.0),
    ],
)
def test_rayleigh_closed_forms(support, a, alpha, k):
    L, mu, EI = 6.0, 40.4, 200e9 * 86.4e-6
    assert members.rayleigh_mass(support, mu, L, a * L) == pytest.approx(alpha * mu * L, rel=1e-12)
    assert members.point_stiffness(support, 200e9, 86.4e-6, L, a * L) == pytest.approx(k * EI / L**3, rel=1e-12)


def test_rayleigh_lumped_mass_at_the_impact_point_adds_itself():
    assert members.rayleigh_mass("pinned-pinned", 10.0, 4.0, 2.0, [(2.0, 200.0)]) == pytest.approx(
        17 / 35 * 40.0 + 200.0, rel=1e-12
    )


def test_rayleigh_lumped_mass_on_a_held_support_adds_nothing():
    assert members.rayleigh_mass("propped", 10.0, 4.0, 1.0, [(4.0, 500.0), (0.0, 80.0)]) == pytest.approx(
        members.rayleigh_mass("propped", 10.0, 4.0, 1.0), rel=1e-12
    )


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("a_frac", [0.25, 0.6])
def test_rayleigh_off_centre_with_lumped_masses_matches_the_fe_model(support, a_frac):
    L, mu = 5.0, 30.0
    lumped = [(0.75 * L, 150.0), (0.125 * L, 40.0)]
    expected = fe_rayleigh_mass(support, L, mu, a_frac * L, lumped, n=40)
    assert members.rayleigh_mass(support, mu, L, a_frac * L, lumped) == pytest.approx(expected, rel=1e-6)


# --------------------------------------------------------------------------- modal: transcendental forms


def _beta(support):
    """βL of the first mode from the frequency equation (solved here)."""
    eqs = {
        "pinned-pinned": (math.sin, 3.0, 3.3),
        "cantilever": (lambda b: math.cos(b) * math.cosh(b) + 1, 1.5, 2.2),
        "fixed-fixed": (lambda b: math.cos(b) * math.cosh(b) - 1, 4.5, 5.0),
        "propped": (lambda b: math.tan(b) - math.tanh(b), 3.8, 4.1),
    }
    f, lo, hi = eqs[support]
    return brentq(f, lo, hi, xtol=1e-15)


def _mode_shape(support, L):
    b = _beta(support) / L
    if support == "pinned-pinned":
        return lambda x: math.sin(b * x)
    bl = b * L
    if support == "cantilever":
        s = (math.cosh(bl) + math.cos(bl)) / (math.sinh(bl) + math.sin(bl))
    else:  # fixed at x = 0; fixed or pinned at L: w(L) = 0 gives the same ratio
        s = (math.cosh(bl) - math.cos(bl)) / (math.sinh(bl) - math.sin(bl))
    return lambda x: math.cosh(b * x) - math.cos(b * x) - s * (math.sinh(b * x) - math.sin(b * x))


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("a_frac", [0.3, 0.5, 0.85])
def test_modal_mass_and_frequency_match_the_closed_form_modes(support, a_frac):
    L, EI, mu = 7.0, 5.2e8, 4400.0
    a = a_frac * L
    phi = _mode_shape(support, L)
    omega = (_beta(support) / L) ** 2 * math.sqrt(EI / mu)
    mass = mu * quad(lambda x: phi(x) ** 2, 0, L, limit=200)[0] / phi(a) ** 2
    got = modes.fundamental_mode(support, EI, mu, L, a)
    assert got.omega == pytest.approx(omega, rel=1e-6)
    assert got.mass == pytest.approx(mass, rel=1e-6)
    assert got.stiffness == pytest.approx(omega**2 * mass, rel=1e-5)
    assert got.period == pytest.approx(2 * math.pi / omega, rel=1e-6)


def test_modal_closed_forms_at_midspan_and_tip():
    # SS at midspan: φ = sin(πx/L), M = μL/2. Cantilever tip: the mode cosh − cos − σ(sinh − sin) has
    # φ(L)² = 4 and ∫φ² dx = L, so M = μL/4.
    L, EI, mu = 6.0, 1.7e7, 40.0
    assert modes.fundamental_mode("pinned-pinned", EI, mu, L, L / 2).mass == pytest.approx(mu * L / 2, rel=1e-7)
    assert modes.fundamental_mode("cantilever", EI, mu, L, L).mass == pytest.approx(mu * L / 4, rel=1e-6)


# --------------------------------------------------------------------------- modal: lumped masses (FE)


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("a_frac", [0.25, 0.625])
def test_modal_with_lumped_and_added_masses_matches_an_independent_fe_model(support, a_frac):
    L, EI, mu = 8.0, 3.4e7, 40.4 + 120.0
    lumped = [(0.75 * L, 600.0), (0.5 * L, 200.0)]
    a = a_frac * L
    omega, mass, _ = fe_first_mode(support, L, EI, mu, a, lumped)
    got = modes.fundamental_mode(support, EI, mu, L, a, lumped)
    assert got.omega == pytest.approx(omega, rel=1e-5)
    assert got.mass == pytest.approx(mass, rel=1e-4)  # well inside the 0.5 % asked for
    assert got.stiffness == pytest.approx(omega**2 * mass, rel=1e-4)


def test_a_tip_mass_on_a_cantilever_lowers_the_frequency_as_the_fe_model_does():
    L, EI, mu = 7.0, 6.2e9, 4240.0
    omega, mass, _ = fe_first_mode("cantilever", L, EI, mu, 1.4, [(L, 50_000.0)])
    got = modes.fundamental_mode("cantilever", EI, mu, L, 1.4, [(L, 50_000.0)])
    assert got.omega == pytest.approx(omega, rel=1e-5) and got.mass == pytest.approx(mass, rel=1e-4)


def test_modal_rejects_masses_off_the_member():
    with pytest.raises(ValueError, match="lie on the member"):
        modes.fundamental_mode("pinned-pinned", 1.0, 1.0, 1.0, 0.5, [(1.5, 1.0)])


# --------------------------------------------------------------------------- higher modes


def test_higher_mode_rule():
    assert modes.higher_mode_reasons(1.0, 1.0, 1.0) == []
    assert modes.higher_mode_reasons(1.19, 1.0, 1.0) == []
    (reason,) = modes.higher_mode_reasons(1.25, 1.0, 1.0)
    assert "25%" in reason
    (reason,) = modes.higher_mode_reasons(1.0, 1.0, 0.1)
    assert "node" in reason


def test_a_low_impact_on_a_cantilever_trips_the_rule_and_a_tip_impact_does_not():
    L, EI, mu = 7.0, 6.2e9, 4240.0
    low = modes.fundamental_mode("cantilever", EI, mu, L, 1.2)
    assert modes.higher_mode_reasons(members.rayleigh_mass("cantilever", mu, L, 1.2), low.mass, low.impact_fraction)
    tip = modes.fundamental_mode("cantilever", EI, mu, L, L)
    # 33/140 against 1/4: 5.7 % apart
    assert modes.higher_mode_reasons(members.rayleigh_mass("cantilever", mu, L, L), tip.mass, tip.impact_fraction) == []


# --------------------------------------------------------------------------- action effects


@pytest.mark.parametrize(
    "support, reactions, moments",
    [
        ("pinned-pinned", (0.5, 0.5), {"M_a": 1 / 4}),
        ("cantilever", (1.0,), {"M_1": 1 / 2}),
        ("propped", (11 / 16, 5 / 16), {"M_1": 3 / 16, "M_a": 5 / 32}),
        ("fixed-fixed", (0.5, 0.5), {"M_1": 1 / 8, "M_a": 1 / 8, "M_2": 1 / 8}),
    ],
)
def test_midspan_values_of_the_textbook(support, reactions, moments):
    # F = 1, L = 1, a = L/2 (cantilever: a = L/2 too, M = F a)
    e = beams.point_load_effects(support, 1.0, 1.0, 0.5)
    assert e.reactions == pytest.approx(reactions, rel=1e-12)
    assert {s: v for s, v, _ in e.moments} == pytest.approx(moments, rel=1e-12)
    assert e.max_moment == pytest.approx(max(moments.values()), rel=1e-12)


def test_largest_moment_location():
    assert beams.point_load_effects("pinned-pinned", 10.0, 6.0, 2.0).max_moment_at == 2.0
    assert beams.point_load_effects("cantilever", 10.0, 6.0, 2.0).max_moment_at == 0.0
    ff = beams.point_load_effects("fixed-fixed", 10.0, 6.0, 4.5)  # nearer the second support
    assert ff.max_moment_at == 6.0 and ff.max_moment == pytest.approx(10 * 4.5**2 * 1.5 / 36)
    assert beams.point_load_effects("propped", 10.0, 6.0, 3.0).max_moment_at == 0.0


def test_base_moment_of_a_lumped_target():
    assert beams.base_moment(2.0e6, 1.2) == pytest.approx(2.4e6)


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("a_frac", [0.125, 0.375, 0.75])
def test_reactions_and_moments_match_the_fe_model(support, a_frac):
    L, F = 8.0, 1.0
    a = a_frac * L
    _, _, r, _ = fe_static(support, L, 1.0, a, n=64)
    last = 2 * 64
    fe_reactions = [-r[0]] + ([-r[last]] if last in r else [])
    e = beams.point_load_effects(support, F, L, a)
    assert e.reactions == pytest.approx(fe_reactions, rel=1e-8)
    if 1 in r:  # the moment reaction at a fixed first support
        assert dict((s, v) for s, v, _ in e.moments)["M_1"] == pytest.approx(abs(r[1]), rel=1e-8)
    if last + 1 in r:
        assert dict((s, v) for s, v, _ in e.moments)["M_2"] == pytest.approx(abs(r[last + 1]), rel=1e-8)


@settings(max_examples=200, deadline=None)
@given(
    support=st.sampled_from(SUPPORTS),
    L=st.floats(0.5, 50.0),
    frac=st.floats(0.01, 0.99),
    F=st.floats(1.0, 1e7),
)
def test_equilibrium(support, L, frac, F):
    a = frac * L
    e = beams.point_load_effects(support, F, L, a)
    assert sum(e.reactions) == pytest.approx(F, rel=1e-9)
    m = {s: v for s, v, _ in e.moments}
    R1 = e.reactions[0]
    hog1 = m.get("M_1", 0.0)
    if support == "cantilever":
        # the free body from the fixed end to the load: M(a) = 0 = −M₁ + R₁ a
        assert R1 * a == pytest.approx(hog1, rel=1e-9)
        return
    # sagging moment under the load from the left (−M₁ + R₁ a) and from the right (−M₂ + R₂ b)
    Ma = m["M_a"]
    assert -hog1 + R1 * a == pytest.approx(Ma, rel=1e-7, abs=1e-9 * F * L)
    assert -m.get("M_2", 0.0) + e.reactions[1] * (L - a) == pytest.approx(Ma, rel=1e-7, abs=1e-9 * F * L)
    assert e.max_moment == pytest.approx(max(abs(v) for v in m.values()))


# --------------------------------------------------------------------------- the member target


def test_member_target_simply_supported_midspan():
    # 310UB40.4 (A = 5210 mm², I = 86.4e6 mm⁴), 6 m span, struck at midspan
    from actions_cli.mechanics.member_target import MemberModel, solve_member

    m = MemberModel("pinned-pinned", 6.0, 3.0, 200e9, 86.4e-6, 5210e-6, 7850.0)
    s = solve_member(m, "both")
    mu = 7850 * 5210e-6
    assert s.K_static == pytest.approx(48 * 200e9 * 86.4e-6 / 6**3, rel=1e-12)
    assert s.M_rayleigh == pytest.approx(17 / 35 * mu * 6, rel=1e-12)
    assert s.T_rayleigh == pytest.approx(2 * math.pi * math.sqrt(17 / 35 * mu * 6 / s.K_static), rel=1e-12)
    rayleigh, modal = s.idealisations
    assert (rayleigh.name, modal.name) == ("rayleigh", "modal")
    assert modal.M == pytest.approx(mu * 6 / 2, rel=1e-7)
    # K₁ = ω₁² μL/2 = π⁴ EI / (2 L³)
    assert modal.K == pytest.approx(math.pi**4 * 200e9 * 86.4e-6 / (2 * 6**3), rel=1e-6)
    assert modal.T == pytest.approx(2 * math.pi / (math.pi**2 / 36 * math.sqrt(200e9 * 86.4e-6 / mu)), rel=1e-6)
    assert s.higher_modes == ()  # 17/35 against 1/2: 2.9 % apart


def test_member_target_lumped_terms_and_a_single_idealisation():
    from actions_cli.mechanics.member_target import MemberModel, solve_member

    m = MemberModel("cantilever", 7.0, 7.0, 30e9, 0.2485, 1.767, 2400.0, added=0.0, lumped=((7.0, 20_000.0),))
    s = solve_member(m, "rayleigh")
    (term,) = s.lumped
    assert term.psi == pytest.approx(1.0) and term.effective == pytest.approx(20_000.0)
    assert s.M_rayleigh == pytest.approx(33 / 140 * 2400 * 1.767 * 7 + 20_000, rel=1e-12)
    assert [i.name for i in s.idealisations] == ["rayleigh"]


# --------------------------------------------------------------------------- figures


def test_time_history_draws_a_linear_reaction_once_with_a_displacement_axis():
    from actions_cli.report.figures import impact as fig

    t = np.linspace(0, 0.3, 300)
    x = 0.01 * np.sin(20 * t)
    K = 4e5
    assert fig.proportional_stiffness(K * x, x) == pytest.approx(K)
    assert fig.proportional_stiffness(K * x + 1.0, x) is None  # not a linear spring: both curves drawn
    data = fig.TimeHistoryData(
        t=t,
        contact_force=None,
        reaction_force=K * x,
        displacement=x,
        peak_reaction=(0.0785, K * 0.01),
        rebound=(0.2356, -K * 0.01),
    )
    svg = fig.time_history_figure(data)
    assert "x = R/K (mm)" in svg and "target displacement (mm)" not in svg


def test_pier_action_diagram_goes_logarithmic_when_the_hyperbola_is_off_a_linear_plot():
    from actions_cli.report.figures import pier

    base = dict(T=0.0109, Tm=0.444, M=1270.0, K=4.2e8, generalised=27e3, en_annex_c=58.9e3, th_reaction=58.9e3)
    far = pier.pier_action_diagram(pier.PierDiagramData(V=1.5, hard=1.1e6, governing="th", **base))
    assert "logarithmic" in far
    near = pier.pier_action_diagram(pier.PierDiagramData(V=0.002, hard=1.1e6, governing="th", **base))
    assert "logarithmic" not in near


def test_section_steps_lead_to_the_properties():
    dims = dict(depth=0.304, flange_width=0.165, flange_thickness=0.0102, web_thickness=0.0061, root_radius=0.0114)
    steps = sections.section_steps("i-section", "major", **dims)
    assert [s.symbol for s in steps] == ["A_p", "I_p", "A_r", r"\bar{y}_r", "I_r", "A", "I"]
    for s in steps:  # each step's value is its formula on the arguments it shows
        assert s.formula(**s.args) == s.value
    assert (steps[-2].value, steps[-1].value) == sections.section_properties("i-section", "major", **dims)
    assert sections.section_steps("properties", area=1e-2, second_moment=1e-4) == ()


def test_modal_effective_mass_from_the_generalised_mass():
    mode = modes.fundamental_mode("propped", 2.0e7, 50.0, 6.0, 1.5, [(4.0, 300.0)])
    assert modes.modal_effective_mass(mode.generalised_mass, mode.impact_fraction) == pytest.approx(
        mode.mass, rel=1e-14
    )
    assert modes.modal_stiffness(mode.omega, mode.mass) == pytest.approx(mode.stiffness, rel=1e-14)


@settings(max_examples=60, deadline=None)
@given(
    support=st.sampled_from(SUPPORTS),
    frac=st.floats(0.05, 0.95),
    masses=st.lists(st.tuples(st.floats(0.0, 1.0), st.floats(0.0, 5.0)), max_size=3),
)
def test_rayleighs_principle_the_static_shape_bounds_the_fundamental_frequency(support, frac, masses):
    # Rayleigh's principle: any admissible shape's quotient K/M is at least ω₁²; the static
    # shape under the impact load gives K = the static point stiffness, M = the Rayleigh mass.
    L, EI, mu = 5.0, 2.0e7, 60.0
    lumped = [(x * L, m * mu * L) for x, m in masses]
    a = frac * L
    K = members.point_stiffness(support, EI, 1.0, L, a)
    M = members.rayleigh_mass(support, mu, L, a, lumped)
    mode = modes.fundamental_mode(support, EI, mu, L, a, lumped)
    assert mode.omega**2 <= K / M * (1 + 1e-9)


def test_a_lumped_mass_next_to_a_node_is_merged_with_it():
    # a mass 1e-193 m from the support (found by the property test above): no vanishing element
    mode = modes.fundamental_mode("cantilever", 2.0e7, 60.0, 5.0, 2.5, [(3e-193, 0.0), (2.5 + 1e-12, 10.0)])
    assert math.isfinite(mode.omega) and math.isfinite(mode.mass)
    with pytest.raises(ValueError, match="does not move"):
        modes.fundamental_mode("pinned-pinned", 2.0e7, 60.0, 5.0, 1e-10)


def test_member_shapes_figure_draws_both_shapes_normalised_at_the_impact_point():
    from actions_cli.report.figures import member as figure

    mode = modes.fundamental_mode("cantilever", 8.15e9, 4241.0, 7.0, 1.2, [(7.0, 50e3)])
    assert mode.shape[np.argmin(np.abs(mode.x - 1.2))] == pytest.approx(1.0)
    svg = figure.member_shapes_figure(
        figure.MemberShapesData("cantilever", 7.0, 1.2, mode.x, mode.shape, [(7.0, 50e3)])
    )
    assert "fundamental mode" in svg and "static deflected shape" in svg and "50 t" in svg
