"""Design-chart sweeps of the 2DOF model (paper Figures 12, 14, 15) through the command."""

from __future__ import annotations

import csv

import numpy as np
import pytest
from conftest import EXAMPLES

from actions_cli import runner
from actions_cli.commands.impact import sweep as impact_sweep


@pytest.fixture(scope="module")
def sweep():
    loaded = runner.load_file(EXAMPLES / "impact" / "section5-sweep.yaml", None)
    case = loaded.data.cases[0]
    return impact_sweep.compute(case, case.projectile.velocity)


def test_grid(sweep):
    assert sweep.reaction.shape == (3, 40)
    assert sweep.T[0] == pytest.approx(0.02) and sweep.T[-1] == pytest.approx(1.0)
    assert np.allclose(np.diff(np.log(sweep.T)), np.log(50) / 39)  # log spacing


def test_reaction_below_generalised_cap_when_m_much_less_than_M(sweep):
    # paper Section 5: the 2DOF reactions "cannot exceed a certain limit" close to the point
    # where the radial line for Tm meets the hyperbola (m/M = 0.1 here)
    cap = sweep.M * 2 * np.pi * sweep.V / sweep.Tm
    assert np.all(sweep.reaction.max(axis=1) <= cap * 1.001)


def test_t_much_greater_than_tm_approaches_hard_model(sweep):
    hard = sweep.M * 2 * np.pi * sweep.V / sweep.T[-1]
    # T/Tm = 20 for Tm = 0.05 s: within 3 % of the hard model
    assert sweep.reaction[0, -1] == pytest.approx(hard, rel=0.03)


def test_force_ratio_collapses_on_t_over_tm(sweep):
    """Figure 14b: reaction/contact force depends (nearly) on T/Tm alone when m ≪ M."""
    ratio = sweep.reaction / sweep.contact
    x = sweep.T[None, :] / sweep.Tm[:, None]
    common = np.linspace(0.5, 3.0, 10)  # inside every curve (T/Tm reaches 3.3 for Tm = 0.3 s)
    curves = [np.interp(common, x[i], ratio[i]) for i in range(3)]
    assert np.allclose(curves[0], curves[1], rtol=0.05) and np.allclose(curves[1], curves[2], rtol=0.05)
    # a half-sine-like pulse: the largest amplification is about 1.7–1.8 near T/Tm ≈ 0.6
    assert 1.6 < ratio.max() < 1.85


def test_sweep_files(tmp_path, cli):
    result = cli("impact", EXAMPLES / "impact" / "section5-sweep.yaml", "-o", tmp_path)
    assert result.exit_code == 0, result.output
    figs = tmp_path / "section5-sweep_figures"
    names = sorted(p.name for p in figs.iterdir())
    assert len([n for n in names if n.endswith(".svg")]) == 6
    data = next(figs.glob("*.csv"))
    rows = list(csv.DictReader(data.open()))
    assert len(rows) == 120
    assert float(rows[0]["target_period_s"]) == pytest.approx(0.02)
    md = (tmp_path / "section5-sweep.md").read_text()
    assert "Sweep summary (2DOF model)" in md and ".csv" in md


def test_sweep_of_hard_projectile_needs_periods(tmp_path, cli, case_file):
    path = case_file(
        "command: impact\ncases:\n  - name: s\n"
        "    projectile: {mass: 10 kg, velocity: 10 m/s, restitution: 1}\n"
        "    target: {mass: 100 kg, period: 0.28 s}\n"
        "    sweep: {target_period: {from: 0.1 s, to: 1 s}}\n"
    )
    result = cli("impact", path, "-o", tmp_path / "r")
    assert result.exit_code == 2 and "sweep.projectile_period" in result.stderr


def test_sweep_range_must_increase(tmp_path, cli, case_file):
    path = case_file(
        "command: impact\ncases:\n  - name: s\n"
        "    projectile: {mass: 10 kg, velocity: 10 m/s, restitution: 1, stiffness: 25 kN/m}\n"
        "    target: {mass: 100 kg, period: 0.28 s}\n"
        "    sweep: {target_period: {from: 1 s, to: 0.1 s}}\n"
    )
    result = cli("impact", path, "-o", tmp_path / "r")
    assert result.exit_code == 2 and "cases[0].sweep.target_period" in result.stderr
