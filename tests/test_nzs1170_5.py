"""NZS 1170.5:2004 (incl. Amendment 1) behind the seismic-code interface (``code: nzs1170.5``).

Every branch of Ch(T) for every subsoil class against its closed form written here and
against the values the published reproductions of the standard's Ch(T) table print (two
decimals), the equivalent static form, R of Table 3.5, N(T, D) with Nmax(T), the Z·R cap,
the A–V–D parameters, every branch of kμ and the minimum Cd(T1), bad input (exit 2 with the
key path), the spectrum command's overlay (with AS 1170.4's edition reaching it) and the
starter's site blocks.
"""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from conftest import assert_rejected
from actions_cli.provisions.seismic import nzs1170_5 as nz

G = 9.80665
TWO_PI = 2 * math.pi

# ---------------------------------------------------------------------------------------
# Ch(T): every branch, every class
# ---------------------------------------------------------------------------------------

#: Closed forms of Cl 3.1.2 (modal form), written out here: (T, class) → Ch.
CLOSED = {
    "A": lambda t: (
        1 + 1.35 * t / 0.1
        if t < 0.1
        else 2.35
        if t <= 0.3
        else 1.6 * (0.5 / t) ** 0.75
        if t <= 1.5
        else 1.05 / t
        if t <= 3
        else 3.15 / t**2
    ),
    "C": lambda t: (
        1.33 + 1.6 * t / 0.1
        if t < 0.1
        else 2.93
        if t <= 0.3
        else 2.0 * (0.5 / t) ** 0.75
        if t <= 1.5
        else 1.32 / t
        if t <= 3
        else 3.96 / t**2
    ),
    "D": lambda t: (
        1.12 + 1.88 * t / 0.1
        if t < 0.1
        else 3.0
        if t <= 0.56
        else 2.4 * (0.75 / t) ** 0.75
        if t <= 1.5
        else 2.14 / t
        if t <= 3
        else 6.42 / t**2
    ),
    "E": lambda t: (
        1.12 + 1.88 * t / 0.1
        if t < 0.1
        else 3.0
        if t <= 1.0
        else 3.0 / t**0.75
        if t <= 1.5
        else 3.32 / t
        if t <= 3
        else 9.96 / t**2
    ),
}
CLOSED["B"] = CLOSED["A"]

#: One period in every branch of every class (rise, plateau, T^-0.75, 1/T, 1/T²).
BRANCH_PERIODS = (0.05, 0.2, 0.8, 2.2, 4.0)


@pytest.mark.parametrize("cls", nz.SUBSOIL_CLASSES)
@pytest.mark.parametrize("t", BRANCH_PERIODS)
def test_ch_every_branch(cls, t):
    assert nz.spectral_shape_factor(t, cls) == pytest.approx(CLOSED[cls](t), rel=1e-12)


#: Ch(T) as the published reproductions of the standard's table print it (modal form),
#: at 0, 0.1, 0.2, …, 1.0, 1.5, 2.0, …, 4.5 s.
TABLE_T = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5)
TABLE = {
    "A": (1.00, 2.35, 2.35, 2.35, 1.89, 1.60, 1.40, 1.24, 1.12, 1.03, 0.95, 0.70, 0.53, 0.42, 0.35, 0.26, 0.20, 0.16),
    "C": (1.33, 2.93, 2.93, 2.93, 2.36, 2.00, 1.74, 1.55, 1.41, 1.29, 1.19, 0.88, 0.66, 0.53, 0.44, 0.32, 0.25, 0.20),
    "D": (1.12, 3.00, 3.00, 3.00, 3.00, 3.00, 2.84, 2.53, 2.29, 2.09, 1.93, 1.43, 1.07, 0.86, 0.71, 0.52, 0.40, 0.32),
    "E": (1.12, 3.00, 3.00, 3.00, 3.00, 3.00, 3.00, 3.00, 3.00, 3.00, 3.00, 2.21, 1.66, 1.33, 1.11, 0.81, 0.62, 0.49),
}


@pytest.mark.parametrize("cls", sorted(TABLE))
def test_ch_agrees_with_the_tabulated_values(cls):
    got = [nz.spectral_shape_factor(t, cls) for t in TABLE_T]
    assert got == pytest.approx(TABLE[cls], abs=0.0051)


def test_ch_is_continuous_at_its_corners():
    for cls in nz.SUBSOIL_CLASSES:
        s = nz.SHAPES[cls]
        for corner in (0.1, s.tp, 1.5, 3.0):
            below, above = (nz.spectral_shape_factor(corner * (1 + e), cls) for e in (-1e-9, 1e-9))
            assert below == pytest.approx(above, rel=0.01), (cls, corner)  # the equations' two decimals


@pytest.mark.parametrize("cls, plateau", [("A", 1.89), ("B", 1.89), ("C", 2.36), ("D", 3.00), ("E", 3.00)])
def test_equivalent_static_form(cls, plateau):
    for t in (0.0, 0.05, 0.2, 0.39):
        assert nz.spectral_shape_factor(t, cls, esm=True) == pytest.approx(plateau, rel=1e-12)
    for t in (0.5, 1.0, 2.0, 4.0):  # from 0.4 s on, the same as the modal form
        assert nz.spectral_shape_factor(t, cls, esm=True) == pytest.approx(CLOSED[cls](t), rel=1e-12)


# ---------------------------------------------------------------------------------------
# R, N(T, D), Z
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "p, r",
    [(1 / 20, 0.20), (1 / 25, 0.25), (1 / 50, 0.35), (1 / 100, 0.5), (1 / 250, 0.75), (1 / 500, 1.0),
     (1 / 1000, 1.3), (1 / 2000, 1.7), (1 / 2500, 1.8)],
)  # fmt: skip
def test_return_period_factor(p, r):
    assert nz.return_period_factor(p)[1] == r


def test_return_period_factor_is_not_interpolated():
    with pytest.raises(Exception, match=r"not interpolated.*site\.return_period_factor"):
        nz.return_period_factor(1 / 300)


@pytest.mark.parametrize("t, n", [(0.5, 1.0), (1.5, 1.0), (1.75, 1.06), (2.0, 1.12), (2.5, 1.24), (3.0, 1.36),
                                  (4.0, 1.60), (4.5, 1.66), (5.0, 1.72), (8.0, 1.72)])  # fmt: skip
def test_nmax(t, n):
    assert nz.nmax(t) == pytest.approx(n, rel=1e-12)


def test_near_fault_factor():
    p = 1 / 500
    assert nz.near_fault_factor(3.0, 0.0, p) == pytest.approx(1.36)
    assert nz.near_fault_factor(3.0, 2000.0, p) == pytest.approx(1.36)
    # 2 < D ≤ 20 km: 1 + (Nmax − 1)(20 − D)/18; D = 11 km → halfway
    assert nz.near_fault_factor(3.0, 11000.0, p) == pytest.approx(1 + 0.36 * 9 / 18)
    assert nz.near_fault_factor(3.0, 20000.0, p) == pytest.approx(1.0)
    assert nz.near_fault_factor(3.0, 25000.0, p) == 1.0
    # 1/250 and more frequent: N = 1 whatever D
    assert nz.near_fault_factor(3.0, 0.0, 1 / 250) == 1.0
    assert nz.near_fault_factor(3.0, None, 1 / 100) == 1.0


def test_built_in_hazard_factors():
    assert {n: nz.HAZARD_FACTORS[nz.location_name(n.lower())] for n in ("Auckland", "Wellington", "Christchurch")} == {
        "Auckland": 0.13,
        "Wellington": 0.40,
        "Christchurch": 0.30,
    }
    with pytest.raises(Exception, match=r"not built in.*site\.hazard_factor"):
        nz.location_name("Dunedin")


# ---------------------------------------------------------------------------------------
# the spectrum through the interface
# ---------------------------------------------------------------------------------------


class _Site:
    def __init__(self, **kw):
        self.location = kw.get("location")
        self.hazard_factor = kw.get("hazard_factor")
        self.subsoil_class = kw["subsoil_class"]
        self.return_period_factor = kw.get("return_period_factor")
        self.fault_distance = kw.get("fault_distance")


class _Case:
    def __init__(self, p, **site):
        self.site = _Site(**site)
        self.annual_probability = p


def _spectrum(p, **site):
    log = nz.Log()
    case = _Case(p, **site)
    h = nz.hazard(case, log)
    return nz.spectrum(case, h, log), log


@pytest.mark.parametrize("cls", nz.SUBSOIL_CLASSES)
def test_spectrum_is_ch_z_r_n_g_on_every_branch(cls):
    spec, _ = _spectrum(1 / 1000, hazard_factor=0.3, subsoil_class=cls, fault_distance=5000.0)
    t = np.array([0.0, *BRANCH_PERIODS, 4.5])
    n = np.array([1.0 if x <= 1.5 else 1 + (np.interp(x, nz.NMAX_PERIODS, nz.NMAX_VALUES) - 1) * 15 / 18 for x in t])
    expected = np.array([CLOSED[cls](x) for x in t]) * 0.3 * 1.3 * n * G
    assert spec.rsa(t) == pytest.approx(expected, rel=1e-12)
    for x, e in zip(t[1:], expected[1:], strict=True):  # the step's piecewise formula at T1 > 0 gives the same
        args = spec.arguments(float(x))
        assert spec.piecewise(**args) == pytest.approx(e, rel=1e-12)


def test_zr_is_capped_at_0_7():
    spec, log = _spectrum(1 / 2500, location="Wellington", subsoil_class="D", fault_distance=30000.0)
    assert spec.amax == pytest.approx(3.0 * 0.7 * G)  # 0.40 × 1.8 = 0.72 → 0.7
    assert any("exceeds 0.7" in n for n in log.notes)
    # N = 1 (D > 20 km): a displacement plateau from 3 s, Dmax = 6.42·0.7·g/(2π)²
    assert spec.dmax == pytest.approx(6.42 * 0.7 * G / TWO_PI**2)
    # RSV at 1.5 s, 2.4·(0.75/1.5)^0.75·1.5 = 2.1406, is above the 1/T branch's 2.14: the larger
    assert spec.vmax == pytest.approx(2.4 * 0.5**0.75 * 1.5 * 0.7 * G / TWO_PI, rel=1e-12)
    assert spec.t1 == 0.56 and spec.t2 == 3.0


def test_vmax_is_the_larger_of_the_branch_ends():
    # class A: 1.6·(0.5/1.5)^0.75·1.5 = 1.0528 > 1.05, so RSV peaks at the end of the T^-0.75 branch
    spec, _ = _spectrum(1 / 500, hazard_factor=0.2, subsoil_class="A", fault_distance=50000.0)
    assert spec.vmax == pytest.approx(1.6 * (0.5 / 1.5) ** 0.75 * 1.5 * 0.2 * G / TWO_PI, rel=1e-12)
    grid = np.union1d(np.linspace(0.1, 4.5, 20001), [1.5, 3.0])
    assert spec.vmax == pytest.approx(float(np.max(spec.rsv(grid))), rel=1e-6)


def test_no_displacement_plateau_near_a_fault():
    spec, log = _spectrum(1 / 500, location="Wellington", subsoil_class="C", fault_distance=2000.0)
    assert spec.dmax is None
    assert any(s.title.startswith("Maximum spectral displacement: none") for s in log.steps)
    # RSV peaks at 3 s with N = Nmax(3 s) = 1.36
    assert spec.vmax == pytest.approx(1.32 * 0.4 * 1.36 * G / TWO_PI, rel=1e-12)


def test_the_figures_end_where_the_spectrum_does():
    """Ch(T) is tabulated to 4.5 s: the curves of all four figures stop there (the case refuses a
    longer T1); a code without such a limit keeps the full ranges."""
    from actions_cli.commands.seismic.figures import code_curves

    spec, _ = _spectrum(1 / 2500, location="Wellington", subsoil_class="D", fault_distance=2000.0)
    curves = code_curves(spec, 4.0)
    assert curves.lin.max() == nz.MAX_PERIOD and curves.log.max() == pytest.approx(nz.MAX_PERIOD, rel=1e-12)
    last = spec.rsa(nz.MAX_PERIOD)
    assert curves.adrs[1][-1] == pytest.approx(last, rel=1e-9)  # the action diagram's last point is at 4.5 s
    unlimited = code_curves(dataclasses.replace(spec, max_period=None), 4.0)
    assert unlimited.lin.max() == 6.0 and unlimited.log.max() == pytest.approx(10.0)


# ---------------------------------------------------------------------------------------
# through the command
# ---------------------------------------------------------------------------------------


def _file(site: str, extra: str = "    annual_probability: 1/500\n", structure: str = "{period: 1 s}") -> str:
    return (
        "command: seismic\ncases:\n  - name: c\n    code: nzs1170.5\n"
        f"    site: {site}\n{extra}    structure: {structure}\n"
    )


def test_given_hazard_factor_and_return_period_factor(seismic_json):
    case = seismic_json(
        _file(
            "{hazard_factor: 0.22, subsoil_class: B, return_period_factor: 0.9, fault_distance: 40 km}",
            "    annual_probability: 1/400\n",
            "{period: 0.2 s}",
        )
    )
    r = case["results"]
    assert r["hazard_factor"]["value"] == 0.22
    assert r["spectral_acceleration"]["value"] == pytest.approx(2.35 * 0.22 * 0.9, rel=1e-9)
    titles = [s["title"] for s in case["steps"]]
    assert "Return period factor: value given by user" in titles
    assert "base_shear" not in r  # the equivalent static method is not built in


def test_sheet_states_edition_confidence_and_scope(cli, case_file, tmp_path):
    path = case_file(_file("{location: Christchurch, subsoil_class: D, fault_distance: 30 km}"), "nz.yaml")
    out = tmp_path / "o"
    assert cli("seismic", path, "-o", out, "--format", "md", "--quiet").exit_code == 0
    md = (out / "nz.md").read_text()
    for text in (
        "NZS 1170.5:2004 incl. Amendment 1",
        "confidence Medium",
        "SLAT",
        "engineervsheep.com",
        "BVT Consulting",
        "the distribution of V over the levels",
        "NZS 1170.5:2004, Structural design actions",  # the references list
    ):
        assert text in md, text


def test_equivalent_static_form_above_the_modal_form_is_a_warning(seismic_json):
    case = seismic_json(
        _file("{location: Auckland, subsoil_class: A}", "    annual_probability: 1/100\n", "{period: 0.02 s}")
    )
    assert any("exceeds the modal form" in w for w in case["warnings"])


@pytest.mark.parametrize(
    "t1, mu, cls, kmu",
    [
        (0.8, 4.0, "C", 4.0),  # T1 ≥ 0.7 s: kμ = μ
        (0.5, 4.0, "A", 3 * 0.5 / 0.7 + 1),  # (μ − 1)T1/0.7 + 1
        (0.2, 4.0, "D", 3 * 0.4 / 0.7 + 1),  # T1 taken as 0.4 s
        (0.5, 3.0, "E", 1.5 * 0.5 + 1.5),  # class E, T1 < 1 s, μ ≥ 1.5: (μ − 1.5)T1 + 1.5
        (0.2, 3.0, "E", 1.5 * 0.4 + 1.5),  # … with T1 taken as 0.4 s
        (0.5, 1.25, "E", 1.25),  # class E, μ < 1.5: kμ = μ
        (1.2, 3.0, "E", 3.0),  # class E, T1 ≥ 1 s: kμ = μ
    ],
)
def test_ductility_scaling_every_branch(t1, mu, cls, kmu):
    assert nz.ductility_scaling(t1, mu, cls)[0] == pytest.approx(kmu, rel=1e-12)


def test_design_coefficient_through_the_command(seismic_json):
    # Christchurch (Z 0.30) class B, 1/1000 (R 1.3), D 30 km: C(T1) at 0.6 s = 1.6·(0.5/0.6)^0.75·0.39
    case = seismic_json(
        _file(
            "{location: Christchurch, subsoil_class: B, fault_distance: 30 km}",
            "    annual_probability: 1/1000\n",
            "{period: 0.6 s, ductility: 3, performance_factor: 0.7, seismic_weight: 12000 kN}",
        )
    )
    r = case["results"]
    c = 1.6 * (0.5 / 0.6) ** 0.75 * 0.3 * 1.3
    kmu = 2 * 0.6 / 0.7 + 1
    assert r["design_coefficient"]["value"] == pytest.approx(c * 0.7 / kmu, rel=1e-9)
    assert r["base_shear"]["value"] == pytest.approx(c * 0.7 / kmu * 12000, rel=1e-9)


def test_minimum_design_coefficient_governs(seismic_json):
    # Auckland (Z 0.13) class A, 1/2500 (R 1.8), D 30 km, T1 3 s, μ 6: C·Sp/kμ = 0.35·0.234/6 = 0.01365;
    # minimum max((0.13/20 + 0.02)·1.8, 0.03·1.8) = max(0.0477, 0.054) = 0.054
    case = seismic_json(
        _file(
            "{location: Auckland, subsoil_class: A, fault_distance: 30 km}",
            "    annual_probability: 1/2500\n",
            "{period: 3 s, ductility: 6, seismic_weight: 1000 kN}",
        )
    )
    assert case["results"]["design_coefficient"]["value"] == pytest.approx(0.054, rel=1e-12)
    assert case["results"]["base_shear"]["value"] == pytest.approx(54.0, rel=1e-12)
    raw = next(s for s in case["steps"] if s["title"] == "Horizontal design action coefficient")
    assert raw["result"]["value"] == pytest.approx(0.35 * 0.234 / 6, rel=1e-9)


def test_performance_factor_defaults_to_one(seismic_json):
    case = seismic_json(
        _file("{location: Auckland, subsoil_class: C, fault_distance: 30 km}", structure="{period: 1 s}")
    )
    titles = [s["title"] for s in case["steps"]]
    assert "Structural performance factor (default 1.0: not reduced)" in titles
    c = 2.0 * 0.5**0.75 * 0.13  # kμ = μ = 1
    assert case["results"]["design_coefficient"]["value"] == pytest.approx(c, rel=1e-9)


@pytest.mark.parametrize(
    "text, fragments",
    [
        (_file("{location: Wellington, subsoil_class: C, fault_distance: 5 km}", ""), ["give 'annual_probability'"]),
        (_file("{location: Wellington, subsoil_class: C}"), ["site.fault_distance", "below 1/250"]),
        (
            _file("{location: Dunedin, subsoil_class: C}", "    annual_probability: 1/100\n"),
            ["site.location", "not built in"],
        ),
        (
            _file("{location: Wellington, subsoil_class: C, fault_distance: 5 km}", "    annual_probability: 1/300\n"),
            ["Table 3.5", "site.return_period_factor"],
        ),
        (_file("{location: Wellington, subsoil_class: F}", "    annual_probability: 1/100\n"), ["site.subsoil_class"]),
        (_file("{subsoil_class: C}", "    annual_probability: 1/100\n"), ["location", "hazard_factor"]),
        (
            _file("{location: Auckland, subsoil_class: C}", "    annual_probability: 1/100\n", "{period: 5 s}"),
            ["structure.period", "4.5 s"],
        ),
        (
            _file("{location: Auckland, subsoil_class: C}", "    annual_probability: 1/100\n    importance_level: 2\n"),
            ["importance_level: not fields of code nzs1170.5"],
        ),
        (
            _file("{location: Auckland, subsoil_class: C, site_class: IV}", "    annual_probability: 1/100\n"),
            ["site.site_class", "unknown key"],
        ),
    ],
)
def test_bad_input(text, fragments, cli, case_file, tmp_path):
    path = case_file(text, "bad.yaml")
    out = tmp_path / "out"
    assert_rejected(cli("seismic", path, "-o", out), path, out, fragments)


# ---------------------------------------------------------------------------------------
# the spectrum command's overlay: NZS 1170.5, and AS 1170.4's edition
# ---------------------------------------------------------------------------------------

PULSE = """command: spectrum
cases:
  - name: p
    pulse: {shape: ground-displacement, displacement: 25 mm, duration: 1 s}
    periods: {from: 0.02 s, to: 10 s, count: 60, spacing: log}
    at_periods: [0.2 s, 2 s]
"""


def test_overlay_near_a_fault(cli, case_file, tmp_path):
    text = PULSE + (
        "    code: nzs1170.5\n    site: {location: Wellington, subsoil_class: E, fault_distance: 8 km}\n"
        "    annual_probability: 1/1000\n"
    )
    path = case_file(text, "sp.yaml")
    result = cli("spectrum", path, "-o", tmp_path / "o", "--format", "md", "--json")
    assert result.exit_code == 0, result.stderr
    steps = json.loads(result.stdout)["cases"][0]["steps"]
    code = [s["result"]["value"] for s in steps if s["title"].startswith("Code spectral acceleration at T")]
    n2 = 1 + 0.12 * (20 - 8) / 18  # N(2 s, 8 km)
    assert code == pytest.approx((3.0 * 0.4 * 1.3, 3.32 / 2 * 0.4 * 1.3 * n2), rel=1e-9)


def test_overlay_refuses_a_missing_distance(cli, case_file, tmp_path):
    text = (
        PULSE
        + "    code: nzs1170.5\n    site: {location: Wellington, subsoil_class: E}\n    annual_probability: 1/500\n"
    )
    path = case_file(text, "bad.yaml")
    assert_rejected(cli("spectrum", path, "-o", tmp_path / "o"), path, tmp_path / "o", ["site.fault_distance"])


def test_overlay_edition_2024(cli, case_file, tmp_path):
    text = PULSE + "    edition: 2024\n    site: {location: Sydney, subsoil_class: Be}\n"
    path = case_file(text, "bad.yaml")
    assert_rejected(
        cli("spectrum", path, "-o", tmp_path / "o"), path, tmp_path / "o", ["could not be confirmed", "hazard_factor"]
    )
    text = PULSE + "    edition: 2024\n    site: {hazard_factor: 0.1, subsoil_class: Be}\n"
    path = case_file(text, "ok.yaml")
    result = cli("spectrum", path, "-o", tmp_path / "o", "--format", "md", "--json")
    assert result.exit_code == 0, result.stderr
    case = json.loads(result.stdout)["cases"][0]
    assert any("AS 1170.4:2024 selected for the overlay" in w for w in case["warnings"])
    md = (tmp_path / "o" / "ok.md").read_text()
    assert "AS 1170.4 overlay (AS 1170.4:2024" in md
    # the values are the 2007+A2 ones: kpZ = 0.1 (P = 1/500 default, kp 1.0), Be plateau 2.94 at 0.2 s
    code = [s["result"]["value"] for s in case["steps"] if s["title"].startswith("AS 1170.4 spectral acceleration")]
    assert code[0] == pytest.approx(0.294, rel=1e-9)


def test_overlay_edition_belongs_to_as1170_4(cli, case_file, tmp_path):
    text = PULSE + "    code: nzs1170.5\n    edition: 2024\n    site: {location: Auckland, subsoil_class: C}\n"
    text += "    annual_probability: 1/100\n"
    path = case_file(text, "bad.yaml")
    assert_rejected(cli("spectrum", path, "-o", tmp_path / "o"), path, tmp_path / "o", ["edition", "as1170.4 overlay"])


# ---------------------------------------------------------------------------------------
# the starter: every code's site block, commented
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("command", ["seismic", "spectrum"])
def test_new_shows_the_site_block_of_each_code(cli, tmp_path, command):
    """`actions new seismic` and `actions new spectrum` (its code overlay) show every code's site block."""
    path = tmp_path / "s.yaml"
    assert cli("new", command, path).exit_code == 0
    text = path.read_text()
    for code in ("ts1170.5", "nzs1170.5", "en1998-1"):
        assert f"code: {code}" in text, code
    for field in ("#   site_class: IV", "#   subsoil_class: C", "#   fault_distance: 12 km", "#   ground_type: C"):
        assert field in text, field
    assert cli("check", path).exit_code == 0  # still runs as it is


def test_each_starter_site_block_is_a_valid_case():
    from actions_cli.cases.seismic import SeismicCase

    for heading, model, values in SeismicCase.STARTER_ALTERNATIVES["site"]:
        code = heading.split("code: ")[-1].split(" ")[0]
        extra = {"annual_probability": 1 / 500} if "annual_probability" in heading else {}
        case = SeismicCase.model_validate({"name": "c", "code": code, "site": values, **extra})
        assert isinstance(case.site, model), code
