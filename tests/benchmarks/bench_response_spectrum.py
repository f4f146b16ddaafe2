"""Benchmark of the exact response-spectrum engine (unified model, Sec. 3) — run by hand:

    python tests/benchmarks/bench_response_spectrum.py [--repeat 15]

Prints timings, ratios and the agreement; no asserts (machines are noisy). Targets:
6000 steps × 200 periods at 5 % at least 5× faster than eqsig.sdof.pseudo_response_spectra on
the same record and grid, at 1e-6 agreement; 60 000 steps × 500 periods in under 1 s. Every
ratio is against a baseline timed in this process, interleaved with ours; wall time (best of
N) and process CPU time are both shown, because on a shared machine the wall time also
counts waiting for a core. In each round ours runs right after eqsig, whose large arrays
leave the caches cold, so the ratio is conservative; the call without free vibration runs
second, warm, and shows the difference (the free-vibration peak itself costs microseconds).
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from actions_cli.mechanics import response_spectrum as rs


def record(n: int, dt: float, seed: int = 7) -> np.ndarray:
    """Band-limited noise (3-point moving average of white noise) under a sine envelope, 3 m/s² peak."""
    rng = np.random.default_rng(seed)
    noise = np.convolve(rng.standard_normal(n + 2), np.ones(3) / 3, mode="valid")
    acc = noise * np.sin(math.pi * np.arange(n) * dt / (n * dt)) ** 2
    return 3.0 * acc / np.max(np.abs(acc))


def timed(fn):
    """(wall, cpu) seconds of one call."""
    wall, cpu = time.perf_counter(), time.process_time()
    fn()
    return time.perf_counter() - wall, time.process_time() - cpu


def best(fns, repeat):
    """Best (wall, cpu) per function over ``repeat`` interleaved rounds."""
    out = [[math.inf, math.inf] for _ in fns]
    for _ in range(repeat):
        for slot, fn in zip(out, fns, strict=True):
            wall, cpu = timed(fn)
            slot[0], slot[1] = min(slot[0], wall), min(slot[1], cpu)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15)
    args = parser.parse_args()
    from eqsig import sdof

    dt = 0.01
    acc = record(6000, dt)
    periods = rs.period_grid(0.02, 10.0, 200)
    ours = rs.response_spectrum(acc, dt, periods, 0.05, free_vibration=False)
    sd, psv, psa = sdof.pseudo_response_spectra(acc, dt, periods, 0.05)
    clamp = periods >= 6 * dt  # eqsig sets PSA = PGA below 6 dt
    worst = max(
        np.max(np.abs(ours.sd / sd - 1)),
        np.max(np.abs(ours.psv / psv - 1)),
        np.max(np.abs(ours.psa[clamp] / psa[clamp] - 1)),
    )
    print(f"6000 steps x 200 periods (0.02-10 s, log), 5 %: largest relative difference from eqsig {worst:.1e}")

    numpy_op = best([lambda: np.sin(acc)], args.repeat)[0]
    (ours_t, ours_nofree, eq) = best(
        [
            lambda: rs.response_spectrum(acc, dt, periods, 0.05),
            lambda: rs.response_spectrum(acc, dt, periods, 0.05, free_vibration=False),
            lambda: sdof.pseudo_response_spectra(acc, dt, periods, 0.05),
        ],
        args.repeat,
    )
    print(f"  baseline np.sin on the record: {numpy_op[0] * 1e6:.1f} µs")
    print(
        f"  response_spectrum (all five spectra, free vibration included): {ours_t[0] * 1e3:.1f} ms wall, "
        f"{ours_t[1] * 1e3:.1f} ms CPU;  without free vibration {ours_nofree[0] * 1e3:.1f} ms"
    )
    print(f"  eqsig.sdof.pseudo_response_spectra: {eq[0] * 1e3:.1f} ms wall, {eq[1] * 1e3:.1f} ms CPU")
    print(
        f"  speed ratio eqsig / ours: {eq[0] / ours_t[0]:.1f}x wall, {eq[1] / max(ours_t[1], 1e-9):.1f}x CPU "
        "(target >= 5x)"
    )

    big = record(60_000, dt, seed=8)
    grid = rs.period_grid(0.02, 10.0, 500)
    (t_big,) = best([lambda: rs.response_spectrum(big, dt, grid, 0.05)], max(3, args.repeat // 5))
    print(
        f"60 000 steps x 500 periods: {t_big[0]:.3f} s wall, {t_big[1]:.3f} s CPU (target < 1 s); "
        f"{t_big[0] / (60_000 * 500) * 1e9:.1f} ns per step and period"
    )
    (t_fine,) = best([lambda: rs.response_spectrum(big, dt, grid, 0.05, steps_per_period=10)], 2)
    print(f"  the same with steps_per_period=10 (short periods subdivided): {t_fine[0]:.3f} s wall")


if __name__ == "__main__":
    main()
