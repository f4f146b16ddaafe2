"""The vectorised hysteretic contact engine against the scalar engine, case by case.

The scalar engine (:func:`contact.hysteretic_contact`) is checked against numerical
integration in tests/validation/test_independent_solvers_contact.py; the batch engine runs
the same phases on the same grid, so its peaks must agree with it to round-off (1e-9 asked).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from actions_cli.mechanics import contact, hysteretic

TWO_PI = 2.0 * math.pi


def _grid():
    """Cases across restitution, damping, mass and period ratios (target 100 kg at 10 m/s)."""
    cases = []
    for nu, zeta, ratio, T, Tm in itertools.product(
        (0.0, 0.1, 0.5, 0.9, 1.0), (0.0, 0.02, 0.4, 0.95), (0.05, 1.0, 8.0), (0.03, 0.3), (0.01, 0.1, 1.0)
    ):
        M = 100.0
        m = ratio * M
        cases.append((m, m * (TWO_PI / Tm) ** 2, M, M * (TWO_PI / T) ** 2, zeta, 10.0, nu))
    return np.array(cases)


CASES = _grid()


@pytest.fixture(scope="module")
def batch():
    return hysteretic.peaks(*CASES.T)


@pytest.mark.slow
def test_every_case_of_the_grid_is_taken_and_completes(batch):
    assert batch.taken.all() and batch.complete.all()


@pytest.mark.parametrize("i", range(0, len(CASES), 7))
def test_peaks_agree_with_the_scalar_engine(batch, i):
    run = contact.hysteretic_contact(*CASES[i])
    for name in ("reaction_force", "contact_force", "displacement"):
        assert getattr(batch, name)[i] == pytest.approx(getattr(run, name), rel=1e-9), name
    assert batch.reaction_force_min[i] == pytest.approx(run.reaction_force_min, rel=1e-9, abs=1e-9 * run.reaction_force)
    # the time of the peak: the scalar run's reaction there is the peak (an undamped target
    # repeats its peak every cycle after the last separation: either engine may name any of them)
    at = run.time_history(np.array([batch.time_of_peak_reaction[i]]))["reaction_force"][0]
    assert at == pytest.approx(run.reaction_force, rel=1e-9)
    if CASES[i, 4] > 0:  # damped: one peak, one time
        assert batch.time_of_peak_reaction[i] == pytest.approx(run.time_of_peak_reaction, rel=1e-9)


def test_cases_it_does_not_take_are_left_to_the_scalar_engine():
    # ζ ≥ 1 (overdamped), and bad arguments (reported by the scalar engine)
    args = np.array(
        [
            (10.0, 25e3, 100.0, 5e5, 2.0, 10.0, 0.3),
            (10.0, 25e3, 100.0, 5e5, 1.0, 10.0, 0.5),
            (10.0, 25e3, 100.0, 5e5, 1.5, 10.0, 0.5),
            (-1.0, 25e3, 100.0, 5e5, 0.02, 10.0, 0.5),
            (10.0, 25e3, 100.0, 5e5, 0.02, 10.0, 0.5),
        ]
    )
    out = hysteretic.peaks(*args.T)
    assert out.taken.tolist() == [False, False, False, False, True]
    assert hysteretic.peaks(10.0, 25e3, 100.0, 5e5, 0.02, 10.0, 0.0).taken.all()  # ν = 0 is taken
    assert np.isnan(out.reaction_force[:4]).all()
    mixed = contact.soft_peaks(*args[[0, 1, 2, 4]].T)
    for j, i in enumerate((0, 1, 2, 4)):
        assert mixed.reaction_force[j] == pytest.approx(contact.hysteretic_contact(*args[i]).reaction_force, rel=1e-9)
    with pytest.raises(ValueError, match="must be positive"):
        contact.soft_peaks(*args.T)


def test_soft_peaks_of_a_sweep_runs_the_batch_engine(monkeypatch):
    """A ν < 1 sweep is not run case by case (the scalar engine is not called)."""
    m, M, zeta, v0 = 10.0, 100.0, 0.005, 10.0
    K = M * (TWO_PI / np.geomspace(0.02, 1.0, 12)) ** 2
    k = m * (TWO_PI / np.array([0.05, 0.3])) ** 2
    expected = [contact.hysteretic_contact(m, ki, M, Ki, zeta, v0, 0.5) for ki in k for Ki in K]

    def refuse(*args, **kwargs):
        raise AssertionError("the scalar engine was called")

    monkeypatch.setattr(contact, "hysteretic_contact", refuse)
    out = contact.soft_peaks(m, k[:, None], M, K[None, :], zeta, v0, 0.5)
    assert out.reaction_force.shape == (2, 12) and out.complete.all()
    got = out.reaction_force.ravel()
    for g, run in zip(got, expected, strict=True):
        assert g == pytest.approx(run.reaction_force, rel=1e-9)


def test_a_run_that_cannot_finish_is_marked_and_nan(monkeypatch):
    monkeypatch.setattr(hysteretic, "MAX_WINDOWS", 2)
    out = hysteretic.peaks(1200.0, 1e8, 80.0, 2.4e6, 0.0, 3.0, 0.5)
    assert out.taken[0] and not out.complete[0] and math.isnan(out.reaction_force[0])


def test_a_run_of_too_many_phases_is_marked(monkeypatch):
    # a heavy projectile chattering on a light target needs many contact phases
    args = (1817.0, 6.7e7, 19.3, 2.9e4, 0.05, 10.0, 0.5)
    assert len(contact.hysteretic_contact(*args).phases) > 20
    monkeypatch.setattr(contact, "_MAX_PHASES", 20)
    monkeypatch.setattr(hysteretic, "MAX_PHASES", 20)
    with pytest.raises(contact.IncompleteRunError):
        contact.hysteretic_contact(*args)
    out = hysteretic.peaks(*args)
    assert not out.complete[0] and math.isnan(out.displacement[0])


def test_a_batch_larger_than_a_chunk_runs_in_chunks_with_the_same_peaks(monkeypatch):
    whole = hysteretic.peaks(*CASES[:40].T)
    monkeypatch.setattr(hysteretic, "CHUNK", 7)
    chunked = hysteretic.peaks(*CASES[:40].T)
    for name in ("reaction_force", "contact_force", "displacement", "reaction_force_min", "complete", "taken"):
        assert np.array_equal(getattr(chunked, name), getattr(whole, name)), name
