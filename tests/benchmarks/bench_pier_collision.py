"""Benchmarks for `actions pier-collision` (run by hand: `python tests/benchmarks/bench_pier_collision.py`).

Prints medians / best times and ratios against baselines measured in the same process,
because these machines are noisy; nothing here asserts on absolute time.

1. The design chart's curves: design force for 5 vehicle masses × 100 speeds (500 2DOF runs
   in one vectorised ``twodof.peaks`` call, plus the closed forms) — target under 0.5 s —
   against a baseline of the same 500 runs made one scalar call at a time.
2. One pier case (2DOF run and three figures) to MD+HTML: wall time of
   `actions pier-collision examples/pier-collision/motorway-lorry-cantilever-pier.yaml -o DIR`
   — target under 2 s — against `actions --help` (interpreter start and CLI import) and the
   same case with `--format none` (no figures, no matplotlib).
3. In process: load + compute against load + compute + render (figures, templates), to show
   where the time goes.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "pier-collision" / "motorway-lorry-cantilever-pier.yaml"
CHART_TARGET_S = 0.5
CASE_TARGET_S = 2.0


def best(func, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        func()
        times.append(time.perf_counter() - t)
    return min(times)


def wall(cmd: list[str], runs: int) -> float:
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def chart_one(label: str, M: float, K: float, repeat: int) -> None:
    from actions_cli.commands import pier_collision as pc
    from actions_cli.mechanics import twodof

    args = {"m": 30e3, "k": 300e3, "nu": 0.0, "M": M, "K": K, "zeta": 0.05, "v_max": 37.5}
    masses, speeds, forces = pc.chart_data(**args)
    runs = forces.size
    vec = best(lambda: pc.chart_data(**args), repeat)
    mm, vv = np.meshgrid(masses, speeds, indexing="ij")

    def scalar_loop():
        for mi, vi in zip(mm.ravel(), vv.ravel(), strict=True):
            twodof.peaks(mi, 300e3, M, K, 0.05, vi)

    loop = best(scalar_loop, 1)
    flag = "ok" if vec < CHART_TARGET_S else "OVER TARGET"
    print(
        f"design chart, {label}: {runs} 2DOF runs in one call  best {vec * 1e3:7.1f} ms "
        f"({flag}, target < {CHART_TARGET_S * 1e3:.0f} ms)"
    )
    print(
        f"   baseline: the same {runs} runs, one scalar call each   {loop * 1e3:7.1f} ms   "
        f"ratio {loop / vec:5.1f}x faster vectorised"
    )


def chart_benchmark(repeat: int) -> None:
    # The lorry example's pier: 1.2 m cantilever struck at 1.2 m (M = 423.4 t, K = 5655 MN/m),
    # and the applicability example's pier (20 t, 100 MN/m).
    chart_one("lorry example pier", 423_418.58, 5.654867e9, repeat)
    chart_one("20 t, 100 MN/m pier", 20e3, 100e6, repeat)


def case_benchmark(runs: int) -> None:
    py = sys.executable
    with tempfile.TemporaryDirectory() as out:
        full = wall([py, "-m", "actions_cli", "pier-collision", str(EXAMPLE), "-o", out, "--quiet"], runs)
        bare = wall(
            [py, "-m", "actions_cli", "pier-collision", str(EXAMPLE), "-o", out, "--quiet", "--format", "none"], runs
        )
    helpt = wall([py, "-m", "actions_cli", "--help"], runs)
    flag = "ok" if full < CASE_TARGET_S else "OVER TARGET"
    print(
        f"actions pier-collision {EXAMPLE.name} -o DIR (MD+HTML, 3 figures)  median {full:6.3f} s "
        f"({flag}, target < {CASE_TARGET_S:.0f} s)"
    )
    print(
        f"   same case, --format none (no figures)                            median {bare:6.3f} s   "
        f"ratio {full / bare:4.2f}x"
    )
    print(
        f"   actions --help (start-up baseline)                               median {helpt:6.3f} s   "
        f"ratio {full / helpt:4.2f}x"
    )


def in_process_benchmark(repeat: int) -> None:
    from actions_cli import runner

    loaded = runner.load_file(EXAMPLE, None)
    sheets = runner.compute(loaded)
    runner.render(loaded, sheets, ("md", "html"))  # warm: imports, font cache
    compute = best(lambda: runner.compute(runner.load_file(EXAMPLE, None)), repeat)
    full = best(lambda: runner.render(loaded, runner.compute(loaded), ("md", "html")), repeat)
    print(f"in process: load + compute (2DOF run)         best {compute * 1e3:7.1f} ms")
    print(
        f"in process: compute + 3 figures + MD + HTML   best {full * 1e3:7.1f} ms   "
        f"ratio {full / compute:5.1f}x the computation"
    )


def main() -> None:
    runs = int(os.environ.get("RUNS", "5"))
    chart_benchmark(repeat=max(3, runs))
    case_benchmark(runs)
    in_process_benchmark(repeat=max(3, runs))


if __name__ == "__main__":
    main()
