"""AS 1170.4–2007 (with Amendment 2): tables, spectral shape factor, ESA, EDC.

Expected values are restated from the standard's tables or hand-computed (shown in the
comments); none is produced by the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from actions_cli.errors import ProvisionLookupError
from actions_cli.provisions import as1170_4 as a4

# ---------------------------------------------------------------------------------------
# Table 3.2 (2007) hazard factor Z (restated from the table)
# ---------------------------------------------------------------------------------------

TABLE_3_2 = {
    "Adelaide": 0.10,
    "Brisbane": 0.05,
    "Canberra": 0.08,
    "Darwin": 0.09,
    "Hobart": 0.03,
    "Melbourne": 0.08,
    "Perth": 0.09,
    "Sydney": 0.08,
    "Albany": 0.08,
    "Albury/Wodonga": 0.09,
    "Alice Springs": 0.08,
    "Ballarat": 0.08,
    "Bathurst": 0.08,
    "Bendigo": 0.09,
    "Broome": 0.12,
    "Bundaberg": 0.11,
    "Burnie": 0.07,
    "Cairns": 0.06,
    "Camden": 0.09,
    "Carnarvon": 0.09,
    "Coffs Harbour": 0.05,
    "Cooma": 0.08,
    "Dampier": 0.12,
    "Derby": 0.09,
    "Dubbo": 0.08,
    "Esperance": 0.09,
    "Geelong": 0.10,
    "Geraldton": 0.09,
    "Gladstone": 0.09,
    "Gold Coast": 0.05,
    "Gosford": 0.09,
    "Grafton": 0.05,
    "Gippsland": 0.10,
    "Goulburn": 0.09,
    "Karratha": 0.12,
    "Katoomba": 0.09,
    "Latrobe Valley": 0.10,
    "Launceston": 0.04,
    "Lismore": 0.05,
    "Lorne": 0.10,
    "Mackay": 0.07,
    "Maitland": 0.10,
    "Mittagong": 0.09,
    "Morisset": 0.10,
    "Newcastle": 0.11,
    "Noosa": 0.08,
    "Orange": 0.08,
    "Port Augusta": 0.11,
    "Port Lincoln": 0.10,
    "Port Hedland": 0.12,
    "Port Macquarie": 0.06,
    "Port Pirie": 0.10,
    "Robe": 0.10,
    "Rockhampton": 0.08,
    "Shepparton": 0.09,
    "Tamworth": 0.07,
    "Taree": 0.08,
    "Tennant Creek": 0.13,
    "Toowoomba": 0.06,
    "Townsville": 0.07,
    "Tweed Heads": 0.05,
    "Uluru": 0.08,
    "Wagga Wagga": 0.09,
    "Wangaratta": 0.09,
    "Whyalla": 0.09,
    "Wollongong": 0.09,
    "Woomera": 0.08,
    "Wyndham": 0.09,
    "Wyong": 0.10,
    # Meckering region
    "Ballidu": 0.15,
    "Corrigin": 0.14,
    "Cunderdin": 0.22,
    "Dowerin": 0.20,
    "Goomalling": 0.16,
    "Kellerberrin": 0.14,
    "Meckering": 0.20,
    "Northam": 0.14,
    "Wongan Hills": 0.15,
    "Wickepin": 0.15,
    "York": 0.14,
    # islands
    "Christmas Island": 0.15,
    "Cocos Islands": 0.08,
    "Heard Island": 0.10,
    "Lord Howe Island": 0.06,
    "Macquarie Island": 0.60,
    "Norfolk Island": 0.08,
}


@pytest.mark.parametrize(("name", "z"), sorted(TABLE_3_2.items()))
def test_every_listed_location(name, z):
    assert a4.hazard_factor_for(name) == (name, z)


def test_table_has_no_unlisted_places():
    assert set(a4.HAZARD_FACTORS) == set(TABLE_3_2)


@pytest.mark.parametrize(
    ("given", "canonical", "z"),
    [
        ("albury-wodonga", "Albury/Wodonga", 0.09),
        ("ALBURY / WODONGA", "Albury/Wodonga", 0.09),
        ("Albury", "Albury/Wodonga", 0.09),
        ("wagga wagga", "Wagga Wagga", 0.09),
        ("WaggaWagga", "Wagga Wagga", 0.09),
        ("  melbourne ", "Melbourne", 0.08),
        ("port-hedland", "Port Hedland", 0.12),
        ("Christmas", "Christmas Island", 0.15),
        ("lord howe", "Lord Howe Island", 0.06),
        ("Cocos (Keeling) Islands", "Cocos Islands", 0.08),
    ],
)
def test_location_matching_ignores_case_and_punctuation(given, canonical, z):
    assert a4.hazard_factor_for(given) == (canonical, z)


def test_unknown_location_names_table_and_suggests():
    with pytest.raises(ProvisionLookupError) as err:
        a4.hazard_factor_for("Melborne")
    msg = str(err.value)
    assert "Table 3.2" in msg
    assert "Melbourne" in msg
    assert "hazard_factor" in msg


def test_bare_macquarie_is_ambiguous_and_suggests_both():
    # Macquarie Island (0.60) and Port Macquarie (0.06): no silent guess.
    with pytest.raises(ProvisionLookupError) as err:
        a4.hazard_factor_for("Macquarie")
    assert "Macquarie Island" in str(err.value)
    assert "Port Macquarie" in str(err.value)


def test_nearest_locations():
    assert a4.nearest_locations("Wagga", 3)[0] == "Wagga Wagga"
    assert a4.nearest_locations("Sidney", 1) == ["Sydney"]
    near = a4.nearest_locations("Newcastel", 3)
    assert len(near) == 3
    assert near[0] == "Newcastle"


@pytest.mark.parametrize(
    ("z", "expected"),
    [
        (0.03, (0.08, True)),  # Hobart
        (0.05, (0.08, True)),  # Brisbane
        (0.07, (0.08, True)),
        (0.08, (0.08, False)),  # exactly at the minimum: not raised
        (0.10, (0.10, False)),
        (0.60, (0.60, False)),
    ],
)
def test_amendment_2_minimum_hazard_factor(z, expected):
    assert a4.hazard_factor_with_minimum(z) == expected


# ---------------------------------------------------------------------------------------
# Table 3.1 kp and Table 3.3 minimum kpZ
# ---------------------------------------------------------------------------------------

TABLE_3_1 = [
    (2500, 1.8),
    (2000, 1.7),
    (1500, 1.5),
    (1000, 1.3),
    (800, 1.25),
    (500, 1.0),
    (250, 0.75),
    (200, 0.7),
    (100, 0.5),
    (50, 0.35),
    (25, 0.25),
    (20, 0.20),
]


@pytest.mark.parametrize(("rp", "kp"), TABLE_3_1)
def test_probability_factor_rows(rp, kp):
    assert a4.probability_factor(1 / rp) == kp


@pytest.mark.parametrize(
    ("p", "kp"),
    [
        (0.002, 1.0),  # 1/500 written as a decimal
        (0.000667, 1.5),  # 1/0.000667 = 1499.25 years, within 1 % of 1500
        (0.0004, 1.8),  # 1/2500
        (0.04, 0.25),  # 1/25
    ],
)
def test_probability_factor_tolerance(p, kp):
    assert a4.probability_factor(p) == kp


@pytest.mark.parametrize("p", [0.003, 0.0021, 1 / 300, 1 / 5000, 0.0, -0.002, 1.0, 2.0, math.nan])
def test_probability_not_in_table_lists_allowed(p):
    with pytest.raises(ProvisionLookupError) as err:
        a4.probability_factor(p)
    msg = str(err.value)
    assert "Table 3.1" in msg
    if 0 < p < 1:
        assert "1/500" in msg and "1/2500" in msg and "1/20" in msg


@pytest.mark.parametrize(("rp", "floor"), [(500, 0.08), (1000, 0.10), (1500, 0.12), (2000, 0.14), (2500, 0.15)])
def test_minimum_kpz_rows(rp, floor):
    assert a4.minimum_kpz(1 / rp) == floor


@pytest.mark.parametrize("rp", [20, 25, 50, 100, 200, 250, 800, 300])
def test_minimum_kpz_none_elsewhere(rp):
    assert a4.minimum_kpz(1 / rp) is None


@pytest.mark.parametrize(
    ("kpz", "p", "expected"),
    [
        (0.05, 1 / 500, (0.08, 0.08, True)),  # Brisbane IL2: 1.0 x 0.05 < 0.08
        (0.08, 1 / 500, (0.08, 0.08, False)),  # exactly at the floor
        (0.09, 1 / 500, (0.09, 0.08, False)),
        (0.065, 1 / 1000, (0.10, 0.10, True)),  # IL3 Brisbane: 1.3 x 0.05 = 0.065 < 0.10
        (0.0375, 1 / 250, (0.0375, None, False)),  # 0.75 x 0.05, no floor for 1/250
        (0.05, None, (0.05, None, False)),  # kp stated directly
    ],
)
def test_kpz_with_minimum(kpz, p, expected):
    assert a4.kpz_with_minimum(kpz, p) == pytest.approx(expected)


def test_kpz_product():
    assert a4.kpz_product(1.3, 0.08) == pytest.approx(0.104)  # 1.3 x 0.08


# ---------------------------------------------------------------------------------------
# Table 6.4 Ch(T) (coefficients restated from the table: cap, c2, c3, a, b)
# ---------------------------------------------------------------------------------------

TABLE_6_4 = {
    "Ae": (2.35, 0.704, 1.056, 0.8, 15.5),
    "Be": (2.94, 0.88, 1.32, 1.0, 19.4),
    "Ce": (3.68, 1.25, 1.874, 1.3, 23.8),
    "De": (3.68, 1.98, 2.97, 1.1, 25.8),
    "Ee": (3.68, 3.08, 4.62, 1.1, 25.8),
}
#: first corner periods T_c1 = c2/cap to two decimals (hand-computed from the table)
T1_PRINTED = {"Ae": 0.30, "Be": 0.30, "Ce": 0.34, "De": 0.54, "Ee": 0.84}


def table_6_4(t, cls, ramp=True):
    """Independent restatement of Table 6.4 for one scalar period."""
    cap, c2, c3, a, b = TABLE_6_4[cls]
    if ramp and t <= 0.1:
        return a + b * t
    if t <= 1.5:
        return cap if t == 0 else min(cap, c2 / t)
    return c3 / t**2


# (class, T, ramp, expected) hand-computed from the table
HAND_VALUES = [
    ("Ae", 0.0, True, 0.8),
    ("Ae", 0.0, False, 2.35),
    ("Ae", 0.05, True, 1.575),  # 0.8 + 15.5 x 0.05
    ("Ae", 0.1, True, 2.35),  # 0.8 + 1.55
    ("Ae", 0.31, True, 2.270968),  # 0.704 / 0.31
    ("Ae", 1.0, True, 0.704),
    ("Ae", 2.0, True, 0.264),  # 1.056 / 4
    ("Be", 0.0, True, 1.0),
    ("Be", 0.0, False, 2.94),
    ("Be", 0.05, True, 1.97),  # 1.0 + 19.4 x 0.05
    ("Be", 0.05, False, 2.94),
    ("Be", 0.29, True, 2.94),  # 0.88/0.29 = 3.034 > cap
    ("Be", 0.5, True, 1.76),  # 0.88 / 0.5
    ("Be", 1.5, True, 0.586667),  # 0.88 / 1.5
    ("Be", 2.0, True, 0.33),  # 1.32 / 4
    ("Be", 3.0, False, 0.1466667),  # 1.32 / 9
    ("Ce", 0.05, True, 2.49),  # 1.3 + 1.19
    ("Ce", 0.33, True, 3.68),  # 1.25/0.33 = 3.788 > cap
    ("Ce", 0.35, True, 3.571429),  # 1.25 / 0.35
    ("Ce", 1.5, True, 0.833333),  # 1.25 / 1.5
    ("Ce", 2.0, True, 0.4685),  # 1.874 / 4
    ("De", 0.05, True, 2.39),  # 1.1 + 1.29
    ("De", 0.53, True, 3.68),  # 1.98/0.53 = 3.736 > cap
    ("De", 0.55, True, 3.6),  # 1.98 / 0.55
    ("De", 1.5, True, 1.32),  # 1.98 / 1.5
    ("De", 2.0, True, 0.7425),  # 2.97 / 4
    ("Ee", 0.0, True, 1.1),
    ("Ee", 0.83, True, 3.68),  # 3.08/0.83 = 3.711 > cap
    ("Ee", 0.85, True, 3.623529),  # 3.08 / 0.85
    ("Ee", 1.0, True, 3.08),
    ("Ee", 1.5, True, 2.053333),  # 3.08 / 1.5
    ("Ee", 2.0, True, 1.155),  # 4.62 / 4
]


@pytest.mark.parametrize(("cls", "t", "ramp", "expected"), HAND_VALUES)
def test_ch_hand_values(cls, t, ramp, expected):
    assert a4.spectral_shape_factor(t, cls, ramp=ramp) == pytest.approx(expected, rel=1e-6)


EPS = 1e-9


@pytest.mark.parametrize("cls", list(TABLE_6_4))
@pytest.mark.parametrize("ramp", [True, False])
def test_ch_at_and_around_break_points(cls, ramp):
    cap, c2, *_ = TABLE_6_4[cls]
    t1 = c2 / cap
    points = [0.0, EPS, 0.05, 0.1 - EPS, 0.1, 0.1 + EPS, t1 - 1e-6, t1, t1 + 1e-6, 1.5 - EPS, 1.5, 1.5 + EPS, 2.0, 5.0]
    for t in points:
        assert a4.spectral_shape_factor(t, cls, ramp=ramp) == pytest.approx(table_6_4(t, cls, ramp), rel=1e-12), (
            cls,
            t,
            ramp,
        )


@pytest.mark.parametrize("cls", list(TABLE_6_4))
def test_ch_branch_edges(cls):
    cap, c2, c3, a, b = TABLE_6_4[cls]
    # T = 0: ramp intercept for modal analysis, plateau for ESA
    assert a4.spectral_shape_factor(0.0, cls) == a
    assert a4.spectral_shape_factor(0.0, cls, ramp=False) == cap
    # T = 0.1 is the ramp's end and equals the cap (the ramp is continuous)
    assert a4.spectral_shape_factor(0.1, cls) == pytest.approx(cap, rel=1e-12)
    assert a + b * 0.1 == pytest.approx(cap, rel=1e-12)
    # T = 1.5 belongs to the c2/T branch; just above is c3/T²
    assert a4.spectral_shape_factor(1.5, cls) == pytest.approx(c2 / 1.5, rel=1e-12)
    assert a4.spectral_shape_factor(1.5 + 1e-6, cls) == pytest.approx(c3 / (1.5 + 1e-6) ** 2, rel=1e-12)


@pytest.mark.parametrize("cls", list(TABLE_6_4))
def test_corner_periods(cls):
    cap, c2, *_ = TABLE_6_4[cls]
    t1, t2 = a4.corner_periods(cls)
    assert t1 == pytest.approx(c2 / cap, rel=1e-12)
    assert round(t1, 2) == T1_PRINTED[cls]
    assert t2 == 1.5
    b = a4.spectral_shape_coefficients(cls)
    assert (b.cap, b.c2, b.c3, b.ramp_intercept, b.ramp_slope) == TABLE_6_4[cls]
    assert b.t1 == pytest.approx(c2 / cap, rel=1e-12)
    assert a4.first_corner_period(c2, cap) == pytest.approx(c2 / cap, rel=1e-12)


@pytest.mark.parametrize("cls", list(TABLE_6_4))
@pytest.mark.parametrize("ramp", [True, False])
def test_ch_vectorised_matches_table(cls, ramp):
    cap, c2, *_ = TABLE_6_4[cls]
    t = np.concatenate([np.linspace(0.0, 5.0, 2001), [0.1, 1.5, c2 / cap]])
    ch = a4.spectral_shape_factor(t, cls, ramp=ramp)
    assert isinstance(ch, np.ndarray) and ch.shape == t.shape
    expected = np.array([table_6_4(x, cls, ramp) for x in t])
    np.testing.assert_allclose(ch, expected, rtol=1e-12)


def test_ch_scalar_gives_float_and_2d_keeps_shape():
    assert isinstance(a4.spectral_shape_factor(0.5, "Be"), float)
    t = np.array([[0.5, 2.0], [0.0, 1.0]])
    ch = a4.spectral_shape_factor(t, "Be")
    assert ch.shape == (2, 2)
    np.testing.assert_allclose(ch, [[1.76, 0.33], [1.0, 0.88]])


@pytest.mark.parametrize("bad", [-0.1, math.nan, math.inf])
def test_ch_rejects_bad_periods(bad):
    with pytest.raises(ValueError):
        a4.spectral_shape_factor(bad, "Be")
    with pytest.raises(ValueError):
        a4.spectral_shape_factor(np.array([0.5, bad]), "Be")


@pytest.mark.parametrize(("given", "canonical"), [("be", "Be"), ("BE", "Be"), ("B_e", "Be"), ("ee", "Ee")])
def test_site_class_names(given, canonical):
    assert a4.site_class_name(given) == canonical


@pytest.mark.parametrize("bad", ["Fe", "B", "rock", ""])
def test_unknown_site_class(bad):
    with pytest.raises(ProvisionLookupError) as err:
        a4.spectral_shape_factor(0.5, bad)
    msg = str(err.value)
    assert "Table 6.4" in msg
    assert "Ae, Be, Ce, De, Ee" in msg


def test_unknown_site_class_suggests_nearest():
    with pytest.raises(ProvisionLookupError) as err:
        a4.site_class_name("B")
    assert "nearest: Be" in str(err.value)


def test_spectral_shape_rule_names_branch():
    assert "0.88/T" in a4.spectral_shape_rule(0.5, "Be")
    assert "plateau" in a4.spectral_shape_rule(0.2, "Be")
    assert "19.4·T" in a4.spectral_shape_rule(0.05, "Be")
    assert "plateau" in a4.spectral_shape_rule(0.05, "Be", ramp=False)
    assert "1.32/T²" in a4.spectral_shape_rule(2.0, "Be")


def test_elastic_spectral_acceleration():
    # 0.08 x 1.76 = 0.1408 g (in SI: times 9.80665 m/s²)
    assert a4.elastic_spectral_acceleration(0.08, 1.76) / 9.80665 == pytest.approx(0.1408)


# ---------------------------------------------------------------------------------------
# Clause 6.2 equivalent static analysis
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("system", "kt"),
    [
        ("steel_moment_frame", 0.11),
        ("concrete_moment_frame", 0.075),
        ("eccentrically_braced_steel_frame", 0.06),
        ("other", 0.05),
        ("Steel moment frame", 0.11),
        ("CONCRETE-MOMENT-FRAME", 0.075),
    ],
)
def test_period_coefficient(system, kt):
    assert a4.period_coefficient(system) == kt


def test_unknown_system_suggests():
    with pytest.raises(ProvisionLookupError) as err:
        a4.period_coefficient("steel_moment_frames_x")
    msg = str(err.value)
    assert "Cl 6.2.3" in msg and "steel_moment_frame" in msg


@pytest.mark.parametrize(
    ("kt", "hn", "t1"),
    [
        (0.11, 16.0, 1.1),  # 16^0.75 = 8; 1.25 x 0.11 x 8
        (0.075, 16.0, 0.75),  # 1.25 x 0.075 x 8
        (0.06, 16.0, 0.6),  # 1.25 x 0.06 x 8
        (0.05, 16.0, 0.5),  # 1.25 x 0.05 x 8
        (0.05, 81.0, 1.6875),  # 81^0.75 = 27; 1.25 x 0.05 x 27
        (0.11, 20.0, 1.300395),  # 20^0.75 = e^(0.75 ln 20) = 9.457416; x 0.1375
        (0.075, 20.0, 0.886633),  # 9.457416 x 0.09375
    ],
)
def test_fundamental_period(kt, hn, t1):
    assert a4.fundamental_period(kt, hn) == pytest.approx(t1, rel=1e-6)


def test_fundamental_period_formula_metadata():
    f = a4.fundamental_period
    assert f.ref == "AS 1170.4–2007 Cl 6.2.3, Eq. 6.2(7)"
    assert f.placeholders == ["kt", "hn"]
    assert f.result_unit == "s"


@pytest.mark.parametrize(
    ("t1", "k"),
    [(0.1, 1.0), (0.5, 1.0), (1.0, 1.25), (1.5, 1.5), (2.0, 1.75), (2.5, 2.0), (4.0, 2.0)],
)
def test_distribution_exponent(t1, k):
    # k = 1 + (T1 - 0.5)/2 between 0.5 and 2.5 s, e.g. 1 + 0.5/2 = 1.25 at 1.0 s
    assert a4.distribution_exponent(t1) == pytest.approx(k, abs=1e-12)


def test_distribution_exponent_vectorised():
    np.testing.assert_allclose(a4.distribution_exponent(np.array([0.3, 1.5, 3.0])), [1.0, 1.5, 2.0])


def test_base_shear_hand_example():
    # Be, T1 = 0.5 s: Ch = 0.88/0.5 = 1.76; kpZ 0.08, Sp 0.77, mu 2:
    # 0.08 x 1.76 x 0.77 / 2 = 0.054208; Wt = 20 000 kN -> V = 1084.16 kN
    c = a4.base_shear_coefficient(0.08, 1.76, 0.77, 2.0)
    assert c == pytest.approx(0.054208, rel=1e-12)
    assert a4.base_shear(0.054208, 20_000e3) == pytest.approx(1084.16e3, rel=1e-12)


def test_level_forces_hand_example():
    # V = 100 kN, W = 1000 kN at 3 m and 6 m.
    # k = 1: shares 3000 : 6000 -> 33.333, 66.667 kN; k = 2: 9000 : 36000 -> 20, 80 kN
    w, h = [1000e3, 1000e3], [3.0, 6.0]
    np.testing.assert_allclose(a4.level_forces(100e3, w, h, 1.0), [33.3333333e3, 66.6666667e3])
    np.testing.assert_allclose(a4.level_forces(100e3, w, h, 2.0), [20e3, 80e3])


def test_storey_shears_and_overturning_hand_example():
    f = [100e3 / 3, 200e3 / 3]  # 33.333 and 66.667 kN at 3 m and 6 m
    # storey shears bottom first: 100, 66.667 kN
    np.testing.assert_allclose(a4.storey_shears(f), [100e3, 66.6666667e3])
    # base: 33.333 x 3 + 66.667 x 6 = 500 kNm; at 3 m: 66.667 x 3 = 200 kNm; top: 0
    m = a4.overturning_moments(f, [3.0, 6.0])
    np.testing.assert_allclose(m, [500e3, 200e3, 0.0], atol=1e-6)


def test_overturning_requires_ascending_heights():
    with pytest.raises(ValueError):
        a4.overturning_moments([1.0, 2.0], [6.0, 3.0])


def test_level_forces_reject_bad_input():
    with pytest.raises(ValueError):
        a4.level_forces(1.0, [1.0, 2.0], [3.0], 1.0)
    with pytest.raises(ValueError):
        a4.level_forces(1.0, [0.0, 0.0], [3.0, 6.0], 1.0)
    with pytest.raises(ValueError):
        a4.level_forces(1.0, [-1.0, 2.0], [3.0, 6.0], 1.0)


levels = st.integers(min_value=1, max_value=30).flatmap(
    lambda n: st.tuples(
        st.lists(st.floats(1e3, 1e8), min_size=n, max_size=n),
        st.lists(st.floats(0.5, 300.0), min_size=n, max_size=n),
    )
)


@given(levels=levels, v=st.floats(1e3, 1e9), t1=st.floats(0.05, 5.0))
def test_level_forces_sum_to_base_shear(levels, v, t1):
    w, h = levels
    h = sorted(h)
    k = a4.distribution_exponent(t1)
    f = a4.level_forces(v, w, h, k)
    assert f.sum() == pytest.approx(v, rel=1e-9)
    assert np.all(f >= 0)
    shears = a4.storey_shears(f)
    assert shears[0] == pytest.approx(v, rel=1e-9)
    assert shears[-1] == pytest.approx(f[-1], rel=1e-12)
    m = a4.overturning_moments(f, h)
    assert m.shape == (len(h) + 1,)
    assert m[0] == pytest.approx(float(np.dot(f, h)), rel=1e-9)  # base moment = sum Fi hi
    assert m[-1] == pytest.approx(0.0, abs=1e-6 * m[0])


def test_edc1_simplified_forces():
    assert a4.edc1_level_force(500e3) == pytest.approx(50e3)  # 0.1 x 500 kN
    np.testing.assert_allclose(a4.edc1_level_force(np.array([1e3, 2e3])), [100.0, 200.0])


# ---------------------------------------------------------------------------------------
# Table 6.5(A)
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("mu", "sp", "listed"),
    [
        (4, 0.67, True),
        (3, 0.67, True),
        (2, 0.77, True),
        (1, 0.77, True),
        (2.0, 0.77, True),
        (2, 0.67, False),
        (4, 0.77, False),
        (1, 1.0, False),
        (1.5, 0.77, False),
        (6, 0.67, False),
    ],
)
def test_sp_mu_list(mu, sp, listed):
    assert a4.is_listed_sp_mu(mu, sp) is listed


# ---------------------------------------------------------------------------------------
# Table 2.1 EDC (2007 form)
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("il", "kpz", "cls", "hn", "edc"),
    [
        # IL2, first row (Be <= 0.11): hn <= 12 -> I; 12 < hn < 50 -> II; >= 50 -> III
        (2, 0.11, "Be", 12.0, "I"),
        (2, 0.11, "Be", 11.9, "I"),
        (2, 0.11, "Be", 12.001, "II"),
        (2, 0.11, "Be", 49.999, "II"),
        (2, 0.11, "Be", 50.0, "III"),
        (2, 0.05, "De", 12.0, "I"),
        (2, 0.05, "Ee", 12.0, "I"),
        (2, 0.08, "Ce", 12.0, "I"),
        (2, 0.14, "Ae", 12.0, "I"),
        # IL2, second row (Be 0.11 < kpZ <= 0.17): < 50 -> II; >= 50 -> III
        (2, 0.111, "Be", 12.0, "II"),
        (2, 0.17, "Be", 49.9, "II"),
        (2, 0.17, "Be", 50.0, "III"),
        (2, 0.08, "De", 12.0, "II"),
        (2, 0.12, "Ce", 25.0, "II"),
        (2, 0.21, "Ae", 49.0, "II"),
        # IL2, above: < 25 -> II; >= 25 -> III
        (2, 0.171, "Be", 24.99, "II"),
        (2, 0.171, "Be", 25.0, "III"),
        (2, 0.0801, "De", 25.0, "III"),
        (2, 0.1201, "Ce", 12.0, "II"),
        # IL3: <= mid row: < 50 -> II, >= 50 -> III; above: < 25 -> II, >= 25 -> III
        (3, 0.05, "Be", 12.0, "II"),  # never EDC I for IL3
        (3, 0.21, "Ae", 49.0, "II"),
        (3, 0.21, "Ae", 50.0, "III"),
        (3, 0.22, "Ae", 24.0, "II"),
        (3, 0.22, "Ae", 25.0, "III"),
        (3, 0.08, "Ee", 49.0, "II"),
        (3, 0.081, "Ee", 25.0, "III"),
        # IL4: < 12 -> II; >= 12 -> III (any kpZ)
        (4, 0.05, "Be", 11.99, "II"),
        (4, 0.05, "Be", 12.0, "III"),
        (4, 0.30, "Ee", 3.0, "II"),
    ],
)
def test_edc_boundaries(il, kpz, cls, hn, edc):
    cat, rule = a4.earthquake_design_category(il, kpz, cls, hn)
    assert cat == edc
    assert "Table 2.1" in rule and f"EDC {edc}" in rule


def test_edc_threshold_from_product_counts_as_on_it():
    # 1.7 x 0.1 is 0.17 in decimal arithmetic: on the Be mid limit, so hn = 30 m -> II
    cat, _ = a4.earthquake_design_category(2, 1.7 * 0.1, "Be", 30.0)
    assert cat == "II"


def test_edc_rule_text_is_specific():
    _, rule = a4.earthquake_design_category(2, 0.08, "Be", 12.0)
    assert "IL2" in rule and "Be" in rule and "0.11" in rule and "12 m" in rule


def test_edc_il1_not_designed():
    cat, rule = a4.earthquake_design_category(1, 0.08, "Be", 10.0)
    assert cat is None
    assert "exempt from earthquake design" in rule and "Section 1 (scope)" in rule


@pytest.mark.parametrize("il", [0, 5, "2", True])
def test_edc_unknown_importance_level(il):
    with pytest.raises(ProvisionLookupError) as err:
        a4.earthquake_design_category(il, 0.08, "Be", 10.0)
    assert "Table 2.1" in str(err.value)


def test_edc_unknown_class():
    with pytest.raises(ProvisionLookupError):
        a4.earthquake_design_category(2, 0.08, "Xe", 10.0)


def test_edc_negative_height():
    with pytest.raises(ValueError):
        a4.earthquake_design_category(2, 0.08, "Be", -1.0)
