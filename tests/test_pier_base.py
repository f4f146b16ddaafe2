"""`actions pier-collision`: the pier's base shear and base moment for every pier form, and the
code loads compared by base moment at their own heights.

Expected values are independent of the code under test: statics by hand (a cantilever's F·a;
a propped column's top reaction from compatibility of the cantilever deflections,
R2 = F a² (3L − a) / (2L³), and its base moment M1 = F·a − R2·L about the base), the code loads'
F·h, and one scipy.integrate.solve_ivp 2DOF run written here.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from actions_cli import runner as rn
from actions_cli import units
from actions_cli.sheet import Quantity

KIP, FT = 4448.2216152605, 0.3048


def _sheet(tmp_path: Path, pier: str, loads: str, vehicle: str = "{mass: 30 t, speed: 25 m/s, stiffness: 300 kN/m}"):
    text = textwrap.dedent(
        f"""\
        command: pier-collision
        cases:
          - name: base
            vehicle: {vehicle}
            pier: {pier}
            code_loads: {loads}
        """
    )
    path = tmp_path / "case.yaml"
    path.write_text(text, encoding="utf-8")
    (sheet,) = rn.compute(rn.load_file(path, "pier-collision"))
    return sheet


def _v(sheet, key: str, unit: str) -> float:
    q = sheet.results[key].value
    assert isinstance(q, Quantity), key
    return units.convert(q.value, q.unit, unit)


def _loading_phase_peak(m, k, M, K, v):
    """The 2DOF peak K·x of the undamped loading phase (up to the largest compression), by solve_ivp."""

    def rhs(t, y):
        xp, vp, xt, vt = y
        f = k * (xp - xt)
        return [vp, -f / m, vt, (f - K * xt) / M]

    def closing(t, y):
        return y[1] - y[3]

    closing.terminal, closing.direction = True, -1
    run = solve_ivp(
        rhs, (0, 10), [0, v, 0, 0], method="DOP853", rtol=1e-12, atol=1e-15, events=closing, dense_output=True
    )
    t = np.linspace(0, run.t[-1], 200_001)
    return K * float(run.sol(t)[2].max())


def test_lumped_pier_is_a_cantilever_from_its_base(tmp_path):
    # the reproducer: AASHTO 600 kip at 5 ft against an impact at 1.2 m
    s = _sheet(
        tmp_path, "{mass: 400 t, stiffness: 4000 MN/m, damping: 0 %, impact_height: 1.2 m}", "[aashto-lrfd-3.6.5]"
    )
    F = _loading_phase_peak(30e3, 300e3, 400e3, 4000e6, 25.0)  # independent 2DOF peak (before the largest compression)
    assert _v(s, "design_force", "N") == pytest.approx(F, rel=1e-6)
    assert _v(s, "base_shear", "N") == pytest.approx(F, rel=1e-6)
    assert _v(s, "base_moment", "N*m") == pytest.approx(1.2 * F, rel=1e-6)
    Mc = 600 * KIP * 5 * FT
    assert _v(s, "code_load_base_moment:aashto-lrfd-3.6.5", "N*m") == pytest.approx(Mc, rel=1e-12)
    assert _v(s, "moment_ratio:aashto-lrfd-3.6.5", "") == pytest.approx(1.2 * F / Mc, rel=1e-6)
    # the force ratio and the moment ratio differ by a / h_code; the force governs the covered speed here
    assert _v(s, "utilisation:aashto-lrfd-3.6.5", "") == pytest.approx(F / (600 * KIP), rel=1e-6)
    note = next(n for n in s.notes if n.startswith("Impact speed each code load covers"))
    assert "(force governs: " in note
    assert any("taken as a cantilever from its base" in n for n in s.notes)


def test_lumped_pier_without_a_height_has_no_base_actions(tmp_path):
    s = _sheet(tmp_path, "{mass: 20 t, stiffness: 100 MN/m}", "[aashto-lrfd-3.6.5]")
    assert "base_moment" not in s.results and "base_shear" not in s.results
    assert not any(k.startswith(("moment_ratio:", "code_load_base_moment:")) for k in s.results)
    assert any("give the lumped pier's `impact_height`" in n for n in s.notes)


COLUMN = (
    "{{column: {{section: {{shape: circular, diameter: 1.2 m}}, height: {L} m, impact_height: {a} m, "
    "elastic_modulus: 32 GPa, density: 2500 kg/m^3, support: {support}}}}}"
)


def test_cantilever_column_base_moment_and_range_top(tmp_path):
    s = _sheet(tmp_path, COLUMN.format(L=7, a=1.2, support="cantilever"), '["en1991-1-7-table-4.1:motorway"]')
    F = _v(s, "design_force", "N")
    assert _v(s, "base_shear", "N") == pytest.approx(F, rel=1e-12)
    assert _v(s, "base_moment", "N*m") == pytest.approx(1.2 * F, rel=1e-12)
    # EN Table 4.1 lorries: between 0.5 and 1.5 m; the top of the range gives a cantilever's largest moment
    assert _v(s, "code_load_base_moment:en1991-1-7-table-4.1:motorway", "N*m") == pytest.approx(1.5e6, rel=1e-12)
    assert _v(s, "moment_ratio:en1991-1-7-table-4.1:motorway", "") == pytest.approx(1.2 * F / 1.5e6, rel=1e-12)
    # no separate base-shear step: page 1's basis of the design force stays its own step
    assert not any(step.title.startswith("Base shear") for step in s.steps)


def test_propped_column_base_actions_from_compatibility(tmp_path):
    L, a = 3.2, 0.5
    s = _sheet(
        tmp_path,
        COLUMN.format(L=L, a=a, support="propped"),
        "[{name: Stated, force: 50 kN, height: 0.8 m, reference: Project brief}, "
        '{name: Ranged, force: 50 kN, reference: Brief}, "en1991-1-7-table-4.1:courtyard-lorries"]',
        vehicle="{preset: 'en1991-1-7:parking-car'}",
    )
    F = _v(s, "design_force", "N")

    def base(F, h):  # propped: top reaction by compatibility, then moments about the base
        R2 = F * h**2 * (3 * L - h) / (2 * L**3)
        return F - R2, F * h - R2 * L

    V, M = base(F, a)
    assert _v(s, "base_shear", "N") == pytest.approx(V, rel=1e-9)
    assert _v(s, "base_moment", "N*m") == pytest.approx(M, rel=1e-9)
    # a held top: the code load goes on the same support model at its own height (not F·h)
    _, Mc = base(50e3, 0.8)
    assert _v(s, "code_load_base_moment:stated", "N*m") == pytest.approx(Mc, rel=1e-9)
    assert _v(s, "moment_ratio:stated", "") == pytest.approx(M / Mc, rel=1e-9)
    # no height, or a range of heights on a held-top pier: compared by force only
    assert "moment_ratio:ranged" not in s.results
    assert "moment_ratio:en1991-1-7-table-4.1:courtyard-lorries" not in s.results
    assert "utilisation:en1991-1-7-table-4.1:courtyard-lorries" in s.results


def test_pinned_base_has_no_base_moment(tmp_path):
    s = _sheet(tmp_path, COLUMN.format(L=7, a=1.2, support="pinned-pinned"), "[{id: as5100.2-2004, height: 1.2 m}]")
    F = _v(s, "design_force", "N")
    assert _v(s, "base_shear", "N") == pytest.approx(F * (7 - 1.2) / 7, rel=1e-12)
    assert _v(s, "base_moment", "N*m") == 0.0
    assert "moment_ratio:as5100.2-2004" not in s.results


def test_member_pier_base_from_its_support_reactions(tmp_path):
    member = (
        "{member: {support: cantilever, length: 7 m, impact_at: 1.2 m, section: {shape: circular, diameter: 1.5 m}, "
        "material: {name: concrete, grade: 40 MPa}}}"
    )
    s = _sheet(tmp_path, member, "[aashto-lrfd-3.6.5]")
    F = _v(s, "design_force", "N")
    reactions = s.results["support_reactions"].value
    assert _v(s, "base_shear", "N") == pytest.approx(units.convert(reactions[0].value, reactions[0].unit, "N"))
    assert _v(s, "base_moment", "N*m") == pytest.approx(1.2 * F, rel=1e-12)
    titles = [step.title for step in s.steps]
    assert "Bending moment at the base of the pier (fixed)" in titles
    assert not any("hogging" in t or "sagging" in t for t in titles)


@settings(max_examples=10, deadline=None)
@given(a=st.floats(0.3, 2.0), h=st.floats(0.3, 2.0))
def test_moment_ratio_is_force_ratio_times_height_ratio(tmp_path_factory, a, h):
    # a cantilever-like pier: M_d / M_code = (F_d a) / (F_code h) = utilisation · a / h
    tmp = tmp_path_factory.mktemp("ratio")
    s = _sheet(
        tmp, f"{{mass: 20 t, stiffness: 100 MN/m, impact_height: {a!r} m}}", f"[{{id: as5100.2-2004, height: {h!r} m}}]"
    )
    u = _v(s, "utilisation:as5100.2-2004", "")
    assert _v(s, "moment_ratio:as5100.2-2004", "") == pytest.approx(u * a / h, rel=1e-12)


def test_off_scale_hard_model_is_left_out_of_the_action_diagram():
    # the motorway lorry on a 1.2 m cantilever pier: the hard model, 80.9 MN, is 34 × the design force
    from actions_cli.report.figures.pier import PierDiagramData, pier_action_diagram

    data = dict(V=1.654, T=0.05437, Tm=1.987, M=423.4e3, K=5.655e9, generalised=2215e3, en_annex_c=2372e3)
    far = pier_action_diagram(PierDiagramData(**data, hard=80.9e6, th_reaction=2374e3, governing="th"))
    assert "off scale, not plotted" in far
    near = pier_action_diagram(PierDiagramData(**data, hard=3.0e6, th_reaction=2374e3, governing="th"))
    assert "off scale" not in near and "hard model (reference only): 3000 kN" in near
