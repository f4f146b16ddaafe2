"""`actions pier-collision` with a member pier and `analysis: multi-mode`: the vehicle as the soft
projectile on the member at the impact height, the modal peaks against the independent exact
time history of the full finite-element model (tests/test_multimode.py), and the design
base shear and moment as the envelope of the equivalent static and multi-mode values.

Independent values: the full finite-element time history (every phase linear: its matrix exponential), the 2DOF peak of
the pier's Rayleigh idealisation by a separate solve_ivp of the bilinear contact law (its mass
from a hand-derived propped-cantilever shape integrated by scipy.integrate.quad, its stiffness
the closed form), and the propped column's reaction and base-moment factors by hand.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import EXAMPLES, assert_rejected, json_of
from scipy.integrate import quad, solve_ivp
from test_multimode import full_fe_reference

EXAMPLE = EXAMPLES / "pier-collision" / "multi-mode-car-on-310uc118-column.yaml"
EI = 200e9 * 277e-6  # 310UC118: I = 277e6 mm⁴, E = 200 GPa
MU = 7850.0 * 15000e-6  # A = 15000 mm², ρ = 7850 kg/m³
L, A = 4.2, 1.05  # column height, impact height
m, k, nu, zeta, v0 = 1500.0, 1.5e6, 0.2, 0.02, 4.0  # 14.4 km/h

# The propped column (fixed base, held at the top) under F at a: the top reaction by compatibility
# R2 = F a²(3L − a)/(2L³), the base shear F − R2 and the base moment F a − R2 L.
R2 = A**2 * (3 * L - A) / (2 * L**3)
BASE_SHEAR, BASE_MOMENT = 1.0 - R2, A - R2 * L


def _value(res, key):
    return res[key]["value"]


@pytest.fixture(scope="module")
def fe_reference():
    return full_fe_reference("propped", A, m, k, zeta, v0, nu=nu, EI=EI, mu=MU, L=L, elements=12, duration=0.5)


def _rayleigh_pier():
    """K (closed form) and the Rayleigh mass of the propped column's static shape (quad)."""
    b = L - A
    K = 12 * EI * L**3 / (A**3 * b**2 * (4 * L - A))

    def w(x):  # cantilever under F = 1 at a, less the prop force R2 at L (EI = 1)
        load = x**2 * (3 * A - x) / 6 if x <= A else A**2 * (3 * x - A) / 6
        return load - R2 * x**2 * (3 * L - x) / 6

    alpha = (quad(lambda x: w(x) ** 2, 0, A)[0] + quad(lambda x: w(x) ** 2, A, L)[0]) / w(A) ** 2 / L
    return K, alpha * MU * L


def _two_dof_reaction(M, K, t_end=0.5):
    """solve_ivp of the 2DOF model with the bilinear contact F = max(0, min(kδ, (k/ν²)(δ − δmax(1 − ν²))))."""
    c, ku = 2 * zeta * math.sqrt(K * M), k / nu**2

    def force(y):
        delta, dmax = y[0] - y[1], max(y[4], y[0] - y[1])
        return max(0.0, min(k * delta, ku * (delta - dmax * (1 - nu**2))))

    def rhs(t, y):
        f, rate = force(y), y[2] - y[3]
        grow = rate if (y[0] - y[1] >= y[4] and rate > 0) else 0.0
        return [y[2], y[3], -f / m, (f - K * y[1] - c * y[3]) / M, grow]

    fastest = math.sqrt(ku / min(m, M) + K / M)
    sol = solve_ivp(rhs, (0, t_end), [0, 0, v0, 0, 0], max_step=2 * math.pi / fastest / 200, rtol=1e-10, atol=1e-13)
    return float((K * sol.y[1] + c * sol.y[3]).max())


@pytest.mark.slow
def test_column_example_modal_peaks_against_the_full_finite_element_model(fe_reference):
    case = json_of("pier-collision", EXAMPLE)
    res = case["results"]
    ref = fe_reference
    assert _value(res, "modal_contact_force") == pytest.approx(ref["N"] / 1e3, rel=0.005)
    modal = [r["value"] for r in res["modal_support_reactions"]]
    np.testing.assert_allclose(modal, ref["R"] / 1e3, rtol=0.01)
    assert _value(res, "modal_max_moment") == pytest.approx(ref["M"].max() / 1e3, rel=0.005)
    assert _value(res, "modal_max_moment_at") == pytest.approx(0.0, abs=1e-9)
    assert _value(res, "modal_base_moment") == pytest.approx(ref["M"][0] / 1e3, rel=0.005)  # at x = 0
    assert _value(res, "modal_displacement") == pytest.approx(ref["w"] * 1e3, rel=0.005)


def test_column_example_design_values_are_the_envelope():
    """F_d the 2DOF reaction of the Rayleigh idealisation; base shear and moment the larger of the
    static F_d·(factor) and the multi-mode base reaction and base moment; code loads compared with them."""
    case = json_of("pier-collision", EXAMPLE)
    res = case["results"]
    K, M = _rayleigh_pier()
    assert _value(res, "pier_stiffness") == pytest.approx(K / 1e6, rel=1e-9)
    assert _value(res, "pier_mass") == pytest.approx(M / 1e3, rel=1e-6)
    F_d = _two_dof_reaction(M, K)
    assert _value(res, "design_force") == pytest.approx(F_d / 1e3, rel=2e-4)
    F = _value(res, "design_force")
    modal = [r["value"] for r in res["modal_support_reactions"]]
    static = [F * BASE_SHEAR, F * R2]
    assert [r["value"] for r in res["support_reactions"]] == pytest.approx(np.maximum(static, modal), rel=1e-9)
    assert _value(res, "base_shear") == pytest.approx(max(F * BASE_SHEAR, modal[0]), rel=1e-9)
    assert _value(res, "max_shear") == pytest.approx(max(F * BASE_SHEAR, _value(res, "modal_shear")), rel=1e-9)
    assert _value(res, "base_moment") == pytest.approx(max(F * BASE_MOMENT, _value(res, "modal_base_moment")), rel=1e-9)
    key = "en1991-1-7-table-4.1:courtyard-cars"  # 50 kN at 0.5 m: M_code = 50·(0.5 − R2(0.5)·L)
    r2 = 0.5**2 * (3 * L - 0.5) / (2 * L**3)
    M_code = 50.0 * (0.5 - r2 * L)
    assert _value(res, f"code_load_base_moment:{key}") == pytest.approx(M_code, rel=1e-9)
    assert _value(res, f"moment_ratio:{key}") == pytest.approx(_value(res, "base_moment") / M_code, rel=1e-9)
    assert _value(res, f"utilisation:{key}") == pytest.approx(F / 50.0, rel=1e-9)
    from actions_cli import runner

    (sheet,) = runner.compute(runner.load_file(EXAMPLE, None))
    assert any("Code loads against a multi-mode analysis" in n for n in sheet.notes)
    # the equivalent static top reaction is below the multi-mode one: warned, multi-mode governs there
    assert sum("below the multi-mode one" in w for w in case["warnings"]) == 1


def test_multi_mode_governs_the_base_when_the_design_force_is_lower(tmp_path):
    """With design_model: simplified (the generalised model, far below the contact force of a heavy
    car on a stiff column) the multi-mode base reaction and moment govern, each warned."""
    text = EXAMPLE.read_text(encoding="utf-8").replace(
        "    code_loads:", "    design_model: simplified\n    code_loads:"
    )
    path = tmp_path / "simplified.yaml"
    path.write_text(text, encoding="utf-8")
    case = json_of("pier-collision", path)
    res = case["results"]
    modal_V = res["modal_support_reactions"][0]["value"]
    assert _value(res, "base_shear") == modal_V > _value(res, "design_force")
    assert _value(res, "base_moment") == _value(res, "modal_base_moment")
    from actions_cli import runner

    (sheet,) = runner.compute(runner.load_file(path, None))
    notes = {s.title: s.note for s in sheet.steps}
    assert notes[
        "Design base shear of the pier: the envelope of the equivalent static and multi-mode base reactions"
    ] == ("multi-mode governs")
    assert notes[
        "Design base moment of the pier: the envelope of the equivalent static and multi-mode base moments"
    ] == ("multi-mode governs")
    assert any("equivalent static base shear" in w for w in case["warnings"])
    assert any("equivalent static base moment" in w for w in case["warnings"])


def test_pier_and_impact_multi_mode_runs_agree(cli, tmp_path):
    """The same column and car as an `actions impact` member target: the same modal peaks."""
    pier = json_of("pier-collision", EXAMPLE)["results"]
    result = cli("impact", EXAMPLES / "impact" / "multi-mode-car-on-column.yaml", "--json", "--format", "none")
    impact = json.loads(result.stdout)["cases"][0]["results"]
    for key in ("modal_contact_force", "modal_max_moment", "modal_shear", "modal_displacement", "modal_modes"):
        assert pier[key]["value"] == pytest.approx(impact[key]["value"], rel=1e-12)


def test_a_vehicle_without_a_stiffness_is_refused(tmp_path, cli):
    """A hard vehicle has no finite multi-mode answer; a pier-collision vehicle always needs its stiffness."""
    path = tmp_path / "bad.yaml"
    path.write_text(
        "command: pier-collision\ncases:\n  - name: c\n"
        "    vehicle: {preset: 'aashto:test-vehicle'}\n"
        "    pier: {member: {support: cantilever, length: 6 m, impact_at: 1.2 m, material: steel, "
        "section: {shape: circular, diameter: 900 mm}, analysis: multi-mode}}\n",
        encoding="utf-8",
    )
    out = tmp_path / "reports"
    assert_rejected(cli("pier-collision", path, "-o", out), path, out, ["cases[0].vehicle", "'stiffness'"])


def test_the_statement_of_scope_says_the_member_is_analysed_with_its_modes(cli, tmp_path):
    """A file with a multi-mode member states the multi-mode scope (and no "higher modes are not
    analysed"); a file without one keeps the command's own statement."""
    for command, path in (
        ("pier-collision", EXAMPLE),
        ("impact", EXAMPLES / "impact" / "multi-mode-car-on-column.yaml"),
    ):
        result = cli(command, path, "-o", tmp_path, "--format", "md", "--quiet")
        assert result.exit_code == 0, result.output
        text = (tmp_path / (path.stem + ".md")).read_text(encoding="utf-8")
        assert "analysis: multi-mode" in text and "analysed with its modes" in text
        assert "Higher modes are not analysed" not in text
    single = EXAMPLES / "impact" / "toolbox-on-310ub-canopy-beam.yaml"
    assert cli("impact", single, "-o", tmp_path, "--format", "md", "--quiet").exit_code == 0
    assert "Higher modes are not analysed" in (tmp_path / (single.stem + ".md")).read_text(encoding="utf-8")


def test_the_pier_figures_name_the_base_and_the_top(cli, tmp_path):
    """On a pier the first support is the base: the histories' legend and the envelopes' axis say so
    (an impact sheet keeps "support 1", "support 2" and "from the first support")."""
    out = tmp_path / "r"
    assert cli("pier-collision", EXAMPLE, "-o", out, "--format", "md").exit_code == 0
    (histories,) = out.rglob("*-pier-member-histories.svg")
    (envelopes,) = out.rglob("*-pier-member-envelopes.svg")
    assert "reaction R1 (base)" in histories.read_text() and "reaction R2 (top)" in histories.read_text()
    assert "height above the pier" in envelopes.read_text()
