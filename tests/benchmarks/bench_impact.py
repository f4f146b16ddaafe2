"""Benchmarks for `actions impact` (run by hand: `python tests/benchmarks/bench_impact.py`).

Prints medians and ratios against baselines measured in the same process, because these
machines are noisy; nothing here asserts on absolute time.

1. `actions --help` wall time against `python -c "import typer"` (target: under 1.5×).
2. One impact case to MD+HTML+SVG: wall time, and where it goes (import costs).
3. 10⁶ hard/generalised-model evaluations in one numpy call (target: under 0.5 s),
   against a baseline of 10⁶ np.sqrt calls.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "impact" / "nonlinear-target.yaml"


def wall(cmd: list[str], runs: int) -> float:
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def import_cost(module: str) -> float:
    code = f"import time; t = time.perf_counter(); import {module}; print(time.perf_counter() - t)"
    return float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)


def main() -> None:
    py = sys.executable
    runs = int(os.environ.get("RUNS", "9"))
    base = wall([py, "-c", "import typer"], runs)
    helpt = wall([py, "-m", "actions_cli", "--help"], runs)
    print(f"python -c 'import typer'        median {base * 1e3:7.1f} ms")
    print(f"actions --help                  median {helpt * 1e3:7.1f} ms   ratio {helpt / base:4.2f}x (target < 1.5x)")

    with tempfile.TemporaryDirectory() as out:
        case = wall([py, "-m", "actions_cli", "impact", str(EXAMPLE), "-o", out, "--quiet"], max(3, runs // 2))
        jsont = wall([py, "-m", "actions_cli", "impact", str(EXAMPLE), "--json", "--format", "none"], max(3, runs // 2))
    print(
        f"one impact case to MD+HTML+SVG  median {case * 1e3:7.1f} ms   ratio to import typer {case / base:4.1f}x "
        "(target < 1.5 s)"
    )
    print(f"same case, --json only          median {jsont * 1e3:7.1f} ms   (no figures, no templates)")
    for mod in ("typer", "numpy", "pint", "pydantic", "jinja2", "matplotlib.figure", "latex2mathml.converter"):
        print(f"  import {mod:24s} {import_cost(mod) * 1e3:7.1f} ms")

    import numpy as np

    from actions_cli.mechanics import impact as mech

    n = 1_000_000
    rng = np.random.default_rng(0)
    m, M = rng.uniform(1, 100, n), rng.uniform(10, 1000, n)
    v0, nu = rng.uniform(1, 30, n), rng.uniform(0, 1, n)
    T, Tm = rng.uniform(0.02, 2, n), rng.uniform(0.01, 1, n)

    def baseline():
        return np.sqrt(T)

    def evaluate():
        V = mech.target_velocity(m, nu, v0, M)
        A, D = mech.generalised_response(V, T, Tm)
        return M * A, D

    def best(fn, k=7):
        ts = []
        for _ in range(k):
            t = time.perf_counter()
            fn()
            ts.append(time.perf_counter() - t)
        return min(ts)

    b, e = best(baseline), best(evaluate)
    print(f"10^6 np.sqrt (baseline)          {b * 1e3:7.2f} ms")
    print(f"10^6 Eq.4a + generalised model   {e * 1e3:7.2f} ms   ratio {e / b:5.1f}x (target < 500 ms)")


if __name__ == "__main__":
    main()
