"""Seismic codes behind one interface: EN 1998-1:2004 and TS 1170.5:2025 (``code:``).

Every spectrum branch against its closed form written here, the TS 1170.5 Table 3.1 look-up
against published rows, the A–V–D parameters, the unified view (an impact on the same
diagram) for every code, bad input, and the schema.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import assert_rejected
from actions_cli.provisions import seismic as codes
from actions_cli.provisions.seismic import en1998_1 as en
from actions_cli.provisions.seismic import ts1170_5 as ts

G = 9.80665
TWO_PI = 2 * math.pi


# ---------------------------------------------------------------------------------------
# TS 1170.5 Table 3.1 (Standards New Zealand TS 1170.5:2025, as published by GNS Science)
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "location, p, cls, expected",
    [
        # the published rows (PGA g, Sa,s g, Tc s, Td s)
        ("Wellington", 1 / 500, "IV", (0.77, 1.71, 0.66, 2.6)),
        ("Auckland", 1 / 500, "VI", (0.20, 0.53, 0.79, 2.6)),
        ("Christchurch", 1 / 2500, "II", (0.72, 1.59, 0.39, 2.1)),
        ("Wellington", 1 / 25, "I", (0.11, 0.24, 0.27, 1.0)),
        ("Christchurch", 1 / 500, "IV", (0.41, 0.94, 0.56, 2.5)),
        ("Kaitaia", 1 / 250, "III", (0.12, 0.26, 0.52, 2.6)),
    ],
)
def test_table_3_1_rows(location, p, cls, expected):
    par = ts.site_parameters(location, p, cls)
    assert (par.pga, par.sas, par.tc, par.td) == pytest.approx(expected, abs=1e-12)


def test_table_3_1_size_magnitude_and_distance():
    table = ts.table_3_1()
    rows = {(row.location, row.return_period) for row in table.values()}
    assert len(rows) == 214 * 7  # 214 locations, 1/25 … 1/2500
    row = ts.site_row("wellington", 1 / 500)
    assert (row.location, row.magnitude, row.distance) == ("Wellington", 7.8, "0.0")
    assert ts.site_row("Auckland", 1 / 500).distance == ">20"


def test_table_3_1_refusals():
    with pytest.raises(Exception, match="not listed; nearest listed names: Wellington"):
        ts.location_name("Welington")
    with pytest.raises(Exception, match="1/25, 1/50, 1/100, 1/250, 1/500, 1/1000, 1/2500"):
        ts.return_period(1 / 2000)
    with pytest.raises(Exception, match="I, II, III, IV, V, VI"):
        ts.site_class_name("VII")


# ---------------------------------------------------------------------------------------
# TS 1170.5 spectrum: each branch against its closed form
# ---------------------------------------------------------------------------------------

PGA, SAS, TC, TD = 0.34 * G, 0.74 * G, 0.48, 3.0


def ts_sa(t):
    return ts.SPECTRUM(period=np.asarray(t, dtype=float), pga=PGA, sas=SAS, tc=TC, td=TD)


@pytest.mark.parametrize(
    "t, expected_g",
    [
        (0.0, 0.34),  # T = 0: PGA
        (0.05, 0.34 + 0.40 * 0.5),  # the rise
        (0.1, 0.74),  # the plateau from 0.1 s
        (0.3, 0.74),
        (0.48, 0.74),  # at Tc: Sa,s·Tc/T = Sa,s
        (1.2, 0.74 * 0.48 / 1.2),  # constant velocity
        (3.0, 0.74 * 0.48 / 3.0),  # at Td
        (6.0, 0.74 * 0.48 / 6.0 * math.sqrt(3.0 / 6.0)),  # beyond Td
    ],
)
def test_ts_spectrum_branches(t, expected_g):
    assert float(ts_sa(t)) / G == pytest.approx(expected_g, rel=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.floats(3.0, 20.0), st.floats(1.01, 4.0))
def test_ts_displacement_grows_as_root_t_beyond_td(t, factor):
    """No displacement plateau: RSD(kT)/RSD(T) = √k beyond Td."""
    rsd = lambda x: (x / TWO_PI) ** 2 * float(ts_sa(x))  # noqa: E731
    assert rsd(factor * t) / rsd(t) == pytest.approx(math.sqrt(factor), rel=1e-9)


def test_ts_spectrum_is_continuous_at_its_corners():
    for corner in (0.1, TC, TD):
        below, above = float(ts_sa(corner * (1 - 1e-9))), float(ts_sa(corner * (1 + 1e-9)))
        assert below == pytest.approx(above, rel=1e-6)


# ---------------------------------------------------------------------------------------
# EN 1998-1 spectrum: each branch against its closed form, both types, every ground type
# ---------------------------------------------------------------------------------------


def en_closed_form(t, ag, s, eta, tb, tc, td):
    """EN 1998-1:2004 Eqs (3.2)–(3.5), written out."""
    if t <= tb:
        return ag * s * (1 + t / tb * (2.5 * eta - 1))
    if t <= tc:
        return ag * s * eta * 2.5
    if t <= td:
        return ag * s * eta * 2.5 * tc / t
    return ag * s * eta * 2.5 * tc * td / t**2


@pytest.mark.parametrize("typ", [1, 2])
@pytest.mark.parametrize("ground", ["A", "B", "C", "D", "E"])
def test_en_spectrum_every_branch(typ, ground):
    p = en.ground_parameters(typ, ground)
    ag, eta = 0.25 * G, 1.0
    for t in (0.0, p.tb / 2, p.tb, (p.tb + p.tc) / 2, p.tc, (p.tc + p.td) / 2, p.td, 3.0, 4.0):
        got = en.ELASTIC_SPECTRUM(period=np.asarray(t), ag=ag, s=p.s, eta=eta, tb=p.tb, tc=p.tc, td=p.td)
        assert float(got) == pytest.approx(en_closed_form(t, ag, p.s, eta, p.tb, p.tc, p.td), rel=1e-12)


def test_en_recommended_values():
    # EN 1998-1:2004 Tables 3.2 and 3.3 (recommended values)
    assert en.ground_parameters(1, "C") == en.GroundParameters(1.15, 0.20, 0.6, 2.0)
    assert en.ground_parameters(2, "D") == en.GroundParameters(1.8, 0.10, 0.30, 1.2)
    assert en.ground_parameters(1, "E").s == 1.4 and en.ground_parameters(2, "E").s == 1.6


@pytest.mark.parametrize("xi, eta", [(0.05, 1.0), (0.02, math.sqrt(10 / 7)), (0.10, math.sqrt(10 / 15)), (0.30, 0.55)])
def test_en_damping_correction(xi, eta):
    # η = √(10/(5+ξ)) ≥ 0.55 (Eq. 3.6): at 30 % √(10/35) = 0.5345 → 0.55
    assert en.damping_correction(xi) == pytest.approx(eta, rel=1e-12)


def test_en_design_spectrum_lower_bound_and_branches():
    ag, s, q, tb, tc, td, beta = 0.3 * G, 1.15, 3.9, 0.2, 0.6, 2.0, 0.2
    args = {"ag": ag, "s": s, "q": q, "beta": beta, "tb": tb, "tc": tc, "td": td}
    sd = lambda t: float(en.DESIGN_SPECTRUM(period=np.asarray(t), **args))  # noqa: E731
    assert sd(0.0) == pytest.approx(ag * s * 2 / 3)  # Eq. (3.13) at T = 0
    assert sd(0.4) == pytest.approx(ag * s * 2.5 / q)  # Eq. (3.14)
    assert sd(0.9) == pytest.approx(ag * s * 2.5 / q * tc / 0.9)  # Eq. (3.15)
    assert sd(3.9) == pytest.approx(beta * ag)  # Eq. (3.16) floored at β·ag
    assert en.correction_factor(0.9, 0.6, 3)[0] == 0.85
    assert en.correction_factor(1.3, 0.6, 3)[0] == 1.0  # T1 > 2TC
    assert en.correction_factor(0.9, 0.6, 2)[0] == 1.0  # two storeys
    assert en.correction_factor(0.9, 0.6, None)[0] == 1.0  # not known: the conservative value


@settings(max_examples=60, deadline=None)
@given(st.sampled_from([1, 2]), st.sampled_from(list("ABCDE")), st.floats(0.0, 4.0))
def test_en_spectrum_is_the_trilinear_construct_above_tb(typ, ground, t):
    """Above TB, EN 1998-1's spectrum is the unified model's tri-linear construct exactly."""
    from actions_cli.mechanics import spectrum as avd

    p = en.ground_parameters(typ, ground)
    ag = 0.2 * G
    amax = 2.5 * ag * p.s
    tri = avd.TrilinearSpectrum(
        "en", amax, amax * p.tc / TWO_PI, 0.0, p.tc, p.td, amax, amax * p.tc, amax * p.tc * p.td
    )
    got = float(en.ELASTIC_SPECTRUM(period=np.asarray(t), ag=ag, s=p.s, eta=1.0, tb=p.tb, tc=p.tc, td=p.td))
    if t >= p.tb:
        assert got == pytest.approx(float(tri.rsa(t)), rel=1e-9)


# ---------------------------------------------------------------------------------------
# Through the command: A–V–D results, the unified view for every code
# ---------------------------------------------------------------------------------------

CASES = {
    "as1170.4": "site: {location: Melbourne, subsoil_class: Be}\n    importance_level: 2",
    "en1998-1": "code: en1998-1\n    site: {ground_type: C, reference_pga: 0.25 g0, spectrum_type: 1}",
    "ts1170.5": "code: ts1170.5\n    site: {location: Wellington, site_class: IV}\n    annual_probability: 1/500",
    "nzs1170.5": (
        "code: nzs1170.5\n    site: {location: Wellington, subsoil_class: C, fault_distance: 12 km}\n"
        "    annual_probability: 1/500"
    ),
}


def _file(body: str, structure: str = "{period: 0.9 s, seismic_weight: 10000 kN}", extra: str = "") -> str:
    text = f"command: seismic\ncases:\n  - name: c\n    {body}\n"
    if structure:
        text += f"    structure: {structure}\n"
    return text + "".join(f"    {line}\n" for line in extra.splitlines() if line)


@pytest.mark.parametrize("code", sorted(CASES))
def test_unified_view_for_every_code(code, cli, case_file, tmp_path):
    """An impact on the structure, on the same action diagram, under each code."""
    text = _file(CASES[code], extra="impact:\n  projectile: {mass: 2 t, velocity: 8 m/s, restitution: 0}")
    path = case_file(text, "case.yaml")
    out = tmp_path / "out"
    result = cli("seismic", path, "-o", out, "--format", "md", "--json")
    assert result.exit_code == 0, result.stderr
    res = json.loads(result.stdout)["cases"][0]["results"]
    # the hard projectile on M = Wt/g, T = 0.9 s: V = m·V0/(m+M), F = M·(2π/T)·V (paper Sec. 4)
    m, mass = 2000.0, 10e6 / G
    v = m * 8 / (m + mass)
    assert res["impact_reaction_force"]["value"] == pytest.approx(mass * TWO_PI / 0.9 * v / 1e3, rel=0.02)
    assert res["governing_action"] in {"earthquake", "impact"}
    svgs = [p.name for p in (out / "case_figures").glob("*.svg")]
    assert any(n.endswith("unified-action-diagram.svg") for n in svgs), svgs


def test_ts_results_have_no_max_displacement(seismic_json):
    res = seismic_json(_file(CASES["ts1170.5"]))["results"]
    assert "max_displacement" not in res
    assert res["peak_ground_acceleration"]["value"] == pytest.approx(0.77)
    assert res["max_velocity"]["value"] == pytest.approx(1.71 * G * 0.66 / TWO_PI * 1e3, rel=1e-9)
    assert res["spectral_acceleration"]["value"] == pytest.approx(1.71 * 0.66 / 0.9, rel=1e-9)
    assert "base_shear" not in res  # no equivalent static method built in


def test_en_avd_parameters_through_the_command(seismic_json):
    res = seismic_json(
        _file(CASES["en1998-1"], structure="{period: 0.9 s, behaviour_factor: 1.5, seismic_weight: 10000 kN}")
    )
    r = res["results"]
    amax = 2.5 * 0.25 * 1.15 * G
    assert r["max_acceleration"]["value"] == pytest.approx(amax / G, rel=1e-9)
    assert r["max_velocity"]["value"] == pytest.approx(amax * 0.6 / TWO_PI * 1e3, rel=1e-9)
    assert r["max_displacement"]["value"] == pytest.approx(amax * 0.6 * 2.0 / TWO_PI**2 * 1e3, rel=1e-9)
    # Fb = Sd·m·λ, λ = 1 (storeys not known), Sd = ag·S·2.5/q·TC/T
    sd = 0.25 * 1.15 * 2.5 / 1.5 * 0.6 / 0.9
    assert r["base_shear"]["value"] == pytest.approx(sd * 10000, rel=1e-9)
    assert any("National Annex" in json.dumps(s) for s in res["steps"])


def test_every_step_cites_a_listed_document(cli, case_file, tmp_path):
    for code in ("en1998-1", "ts1170.5"):
        path = case_file(_file(CASES[code]), f"{code}.yaml")
        out = tmp_path / code
        assert cli("seismic", path, "-o", out, "--format", "md", "--quiet").exit_code == 0
        md = (out / f"{code}.md").read_text()
        title = {"en1998-1": "EN 1998-1:2004, Eurocode 8", "ts1170.5": "TS 1170.5:2025, Structural design"}[code]
        assert title in md


# ---------------------------------------------------------------------------------------
# Bad input: one message with the key path, exit 2
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, fragments",
    [
        (
            _file("code: ts1170.5\n    site: {location: Wellington, site_class: IV}"),
            ["needs 'annual_probability'", "AS/NZS 1170.0"],
        ),
        (
            _file("code: ts1170.5\n    site: {location: Welington, site_class: IV}\n    annual_probability: 1/500"),
            ["site.location", "nearest listed names: Wellington"],
        ),
        (
            _file("code: ts1170.5\n    site: {location: Wellington, site_class: IV}\n    annual_probability: 1/2000"),
            ["annual_probability", "the table lists 1/25"],
        ),
        (_file("code: ts1170.5\n    site: {pga: 0.3 g0, sas: 0.7 g0, site_class: III}"), ["missing: tc, td"]),
        (
            _file(
                "code: en1998-1\n    site: {ground_type: C, reference_pga: 0.25 g0, spectrum_type: 1, subsoil_class: C}"
            ),
            ["site.subsoil_class", "unknown key"],
        ),
        (
            _file("code: en1998-1\n    site: {ground_type: F, reference_pga: 0.25 g0, spectrum_type: 1}"),
            ["site.ground_type", "A, B, C, D, E"],
        ),
        (_file(CASES["en1998-1"] + "\n    importance_level: 2"), ["importance_level: not fields of code en1998-1"]),
        (_file(CASES["en1998-1"], structure="{height: 18 m, system: other}"), ["not fields of code en1998-1"]),
        (_file(CASES["as1170.4"] + "\n    damping: 2 %"), ["damping: belong to code en1998-1"]),
        (_file("code: nzs1170.9\n    site: {location: Melbourne, subsoil_class: Be}"), ["code", "expected one of"]),
    ],
)
def test_bad_input(text, fragments, cli, case_file, tmp_path):
    path = case_file(text, "bad.yaml")
    out = tmp_path / "out"
    assert_rejected(cli("seismic", path, "-o", out), path, out, fragments)


# ---------------------------------------------------------------------------------------
# The interface and the schema
# ---------------------------------------------------------------------------------------


def test_registry_and_interface():
    for name in codes.NAMES[1:]:
        code = codes.code(name)
        assert code.name == name and code.title and code.scope and code.built_in
        for fn in (code.hazard, code.spectrum, code.period, code.equivalent_static):
            assert callable(fn)


def test_schema_covers_the_code_fields(cli):
    result = cli("schema", "seismic")
    assert result.exit_code == 0
    schema = json.loads(result.stdout)
    text = json.dumps(schema)
    for field in ("ground_type", "reference_pga", "spectrum_type", "site_class", "sas", "behaviour_factor"):
        assert f'"{field}"' in text, field
    case = schema["$defs"]["SeismicCase"]["properties"]
    assert set(case["code"]["enum"]) == {"as1170.4", "ts1170.5", "nzs1170.5", "en1998-1"}
    assert "importance_factor" in case and "damping" in case


def test_new_lists_the_code_field(cli, tmp_path):
    path = tmp_path / "s.yaml"
    assert cli("new", "seismic", path).exit_code == 0
    text = path.read_text()
    assert "# code: as1170.4" in text and "en1998-1" in text and "behaviour_factor" in text


# ---------------------------------------------------------------------------------------
# The spectrum command's site overlay under each code (the same interface)
# ---------------------------------------------------------------------------------------

PULSE = """command: spectrum
cases:
  - name: p
    pulse: {shape: ground-displacement, displacement: 25 mm, duration: 1 s}
    damping: DAMPING
    periods: {from: 0.02 s, to: 10 s, count: 60, spacing: log}
    at_periods: [0.2 s, 1 s]
"""


@pytest.mark.parametrize(
    "overlay, damping, expected_g",
    [
        # EN 1998-1 Type 1, ground C, agR 0.1 g at 5 %: plateau 2.5·0.1·1.15 = 0.2875 g (T = 0.2 s);
        # at 1 s: 0.2875·0.6/1.0 = 0.1725 g
        (
            "code: en1998-1\n    site: {ground_type: C, reference_pga: 0.1 g0, spectrum_type: 1}",
            "5 %",
            (0.2875, 0.1725),
        ),
        # the EN overlay follows the case's damping: at 10 %, η = √(10/15)
        (
            "code: en1998-1\n    site: {ground_type: C, reference_pga: 0.1 g0, spectrum_type: 1}",
            "10 %",
            (0.2875 * math.sqrt(10 / 15), 0.1725 * math.sqrt(10 / 15)),
        ),
        # TS 1170.5 Auckland class VI 1/500: Sa,s 0.53 g (0.2 s on the plateau), 0.53·0.79/1.0 at 1 s
        (
            "code: ts1170.5\n    site: {location: Auckland, site_class: VI}\n    annual_probability: 1/500",
            "5 %",
            (0.53, 0.53 * 0.79),
        ),
        # NZS 1170.5 Auckland (Z 0.13) class C, 1/500 (R 1.0), D = 30 km (N = 1): 0.2 s on the
        # plateau, 2.93·0.13; at 1 s, 2.0·(0.5/1.0)^0.75·0.13
        (
            "code: nzs1170.5\n    site: {location: Auckland, subsoil_class: C, fault_distance: 30 km}\n"
            "    annual_probability: 1/500",
            "5 %",
            (2.93 * 0.13, 2.0 * 0.5**0.75 * 0.13),
        ),
    ],
)
def test_spectrum_overlay_under_each_code(overlay, damping, expected_g, cli, case_file, tmp_path):
    text = PULSE.replace("DAMPING", damping) + f"    {overlay}\n"
    path = case_file(text, "sp.yaml")
    out = tmp_path / "o"
    result = cli("spectrum", path, "-o", out, "--format", "md", "--json")
    assert result.exit_code == 0, result.stderr
    steps = json.loads(result.stdout)["cases"][0]["steps"]
    code = [s for s in steps if s["title"].startswith("Code spectral acceleration at T")]
    assert [s["result"]["value"] for s in code] == pytest.approx(expected_g, rel=1e-9)
    assert any(s["title"].startswith("Code overlay: ") for s in steps)
    md = (out / "sp.md").read_text()
    assert "Record against the" in md


def test_spectrum_overlay_refusals(cli, case_file, tmp_path):
    text = PULSE.replace("DAMPING", "5 %") + "    code: ts1170.5\n    site: {location: Auckland, site_class: VI}\n"
    path = case_file(text, "bad.yaml")
    assert_rejected(cli("spectrum", path, "-o", tmp_path / "o"), path, tmp_path / "o", ["needs 'annual_probability'"])
    text = PULSE.replace("DAMPING", "5 %") + "    site: {location: Auckland, site_class: VI}\n"
    path = case_file(text, "bad2.yaml")
    assert_rejected(
        cli("spectrum", path, "-o", tmp_path / "o"), path, tmp_path / "o", ["site.site_class", "unknown key"]
    )


# ---------------------------------------------------------------------------------------
# AS 1170.4 edition: 2007+A2 (default) or 2024 (nothing 2024-specific built in)
# ---------------------------------------------------------------------------------------


def test_edition_2024_refuses_a_built_in_location(cli, case_file, tmp_path):
    text = _file("edition: 2024\n    site: {location: Sydney, subsoil_class: Be}\n    importance_level: 2")
    path = case_file(text, "bad.yaml")
    out = tmp_path / "o"
    assert_rejected(
        cli("seismic", path, "-o", out), path, out, ["cases[0].site", "could not be confirmed", "site.hazard_factor"]
    )


def test_edition_2024_states_what_it_applies(seismic_json):
    case = seismic_json(
        _file("edition: 2024\n    site: {hazard_factor: 0.1, subsoil_class: Be}\n    importance_level: 2")
    )
    assert any("AS 1170.4:2024 selected" in w for w in case["warnings"])
    # the values are those of the 2007 edition with Amendment 2: kpZ·Ch plateau for Be, 0.1 × 2.94
    assert case["results"]["max_acceleration"]["value"] == pytest.approx(0.294, rel=1e-9)


def test_edition_belongs_to_as1170_4(cli, case_file, tmp_path):
    path = case_file(_file(CASES["en1998-1"] + "\n    edition: 2024"), "bad.yaml")
    out = tmp_path / "o"
    assert_rejected(cli("seismic", path, "-o", out), path, out, ["edition: a field of code as1170.4"])
