"""Benchmark of the exact 2DOF impact engine (paper Section 5) — run by hand:

    python tests/benchmarks/bench_twodof.py [--cases 10000] [--ivp-cases 200]

Prints timings and ratios; no asserts (machines are noisy). Targets: one analysis < 1 ms,
10^4 analyses in one vectorised call < 1 s, and ≥ 100× faster than solve_ivp (RK45,
rtol 1e-8) on the same cases; the contact engines that honour ν (``contact``): the
rigid-contact limit < 1 ms a case. Every ratio is against a baseline timed in this process.
solve_ivp is timed on a subsample (``--ivp-cases``) and scaled per case.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "validation"))

from test_independent_solvers_twodof import case_from_ratios, reference_peaks

from actions_cli.mechanics import contact, twodof

PAPER = (10.0, 25.0e3, 100.0, 100.0 * (2.0 * math.pi / 0.28) ** 2, 0.005, 10.0)


def best_time(fn, repeat=7, number=1):
    """Best wall time of ``fn`` over ``repeat`` rounds of ``number`` calls, per call [s]."""
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - start) / number)
    return best


def sweep(n, seed=1):
    """n cases spanning T/Tm = 0.05…20, m/M = 0.01…3, ζ = 0…10 %."""
    rng = np.random.default_rng(seed)
    ratios = 10 ** rng.uniform(math.log10(0.05), math.log10(20.0), n)
    masses = 10 ** rng.uniform(-2.0, math.log10(3.0), n)
    zetas = rng.uniform(0.0, 0.1, n)
    cases = [case_from_ratios(r, q, z) for r, q, z in zip(ratios, masses, zetas, strict=True)]
    return cases, [np.array(column) for column in zip(*cases, strict=True)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=10_000)
    parser.add_argument("--ivp-cases", type=int, default=200)
    args = parser.parse_args()

    numpy_op = best_time(lambda: np.sin(np.arange(4.0)), repeat=7, number=2000)
    print(f"baseline: one small numpy call {numpy_op * 1e6:.2f} µs")

    single = best_time(lambda: twodof.peaks(*PAPER), repeat=7, number=50)
    ivp_single = best_time(lambda: reference_peaks(*PAPER, 0.0999137, method="RK45", rtol=1e-8), repeat=3)
    print(
        f"one analysis (paper Section 5 case): {single * 1e3:.3f} ms  (target < 1 ms)"
        f"  = {single / numpy_op:.0f} small numpy calls;"
        f"  solve_ivp RK45 rtol 1e-8: {ivp_single * 1e3:.2f} ms, ratio {ivp_single / single:.0f}×"
    )

    elastic = best_time(lambda: contact.hysteretic_contact(*PAPER, 1.0), repeat=7, number=20)
    plastic = best_time(lambda: contact.hysteretic_contact(*PAPER, 0.5), repeat=7, number=20)
    bollard = (1200.0, 80.0, 2.4e6, 0.0, 12.0 / 3.6, 0.0)
    rigid = best_time(lambda: contact.rigid_contact(*bollard), repeat=7, number=50)
    section4 = (10.0, 100.0, 100.0 * (2.0 * math.pi / 0.28) ** 2, 0.005, 10.0, 1.0)
    rigid4 = best_time(lambda: contact.rigid_contact(*section4), repeat=7, number=50)
    print(
        f"contact engines, one case: hysteretic ν = 1 {elastic * 1e3:.3f} ms ({elastic / single:.1f}× the "
        f"vectorised engine's single call), ν = 0.5 {plastic * 1e3:.3f} ms; rigid contact (target < 1 ms): "
        f"bollard ν = 0 {rigid * 1e3:.3f} ms, Section 4 ν = 1 {rigid4 * 1e3:.3f} ms "
        f"= {rigid4 / numpy_op:.0f} small numpy calls"
    )

    cases, columns = sweep(args.cases)
    result = twodof.peaks(*columns)
    batch = best_time(lambda: twodof.peaks(*columns), repeat=3)
    per_case = batch / args.cases
    print(
        f"{args.cases} analyses in one vectorised call: {batch:.3f} s  (target < 1 s), "
        f"{per_case * 1e6:.1f} µs per case, {single / per_case:.0f}× faster per case than one call;"
        f" contact phases per case: {np.bincount(result.contacts)[1:].tolist()}"
    )

    picks = np.linspace(0, args.cases - 1, min(args.ivp_cases, args.cases)).astype(int)
    start = time.perf_counter()
    worst, nfev = 0.0, 0
    for i in picks:
        M, K = cases[i][2], cases[i][3]
        t_end = float(result.end_time[i]) + 2.0 * 2.0 * math.pi * math.sqrt(M / K)
        ref = reference_peaks(*cases[i], t_end, method="RK45", rtol=1e-8)
        nfev += ref["nfev"]
        worst = max(
            worst,
            abs(ref["reaction"] / result.reaction_force[i] - 1.0),
            abs(ref["contact"] / result.contact_force[i] - 1.0),
        )
    ivp_per_case = (time.perf_counter() - start) / picks.size
    print(
        f"solve_ivp RK45 rtol 1e-8 with events, {picks.size} of the cases: {ivp_per_case * 1e3:.2f} ms per case "
        f"({nfev / picks.size:.0f} rhs evaluations), largest peak difference from the exact engine {worst:.1e}"
    )
    print(
        f"speed ratio solve_ivp / exact engine (vectorised): {ivp_per_case / per_case:.0f}×  (target ≥ 100×); "
        f"estimated solve_ivp time for all {args.cases}: {ivp_per_case * args.cases:.0f} s"
    )


if __name__ == "__main__":
    main()
