"""Benchmark: `actions seismic` end to end, and a seismic spectrum on 10^5 periods.

Run by hand (not collected by pytest):

    python tests/benchmarks/bench_seismic.py

Prints best-of-N times and their ratios to baselines measured in the same process, so the
ratios are comparable between machines; nothing here asserts on absolute time. Targets:

* one seismic case to Markdown + HTML with four figures (the Melbourne example) in < 2 s of
  wall time for the whole command (a fresh process, as a user runs it);
* RSA, RSV and RSD of the Table 6.4 spectrum on 10^5 periods, each in one numpy call, < 50 ms.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

from actions_cli.mechanics import spectrum as avd
from actions_cli.provisions import as1170_4

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "seismic" / "melbourne-office.yaml"
N = 100_000
CLI_TARGET_S = 2.0
SPECTRUM_TARGET_MS = 50.0


def best_ms(func, repeat: int = 7, number: int = 20) -> float:
    """Best time of one call in ms over ``repeat`` rounds of ``number`` calls."""
    return min(timeit.repeat(func, repeat=repeat, number=number)) / number * 1e3


def wall_s(argv: list[str], repeat: int = 5) -> float:
    """Best wall time (s) of a fresh process running ``argv``."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run(argv, check=True, capture_output=True, cwd=ROOT)
        best = min(best, time.perf_counter() - start)
    return best


def bench_cli() -> None:
    out = Path(tempfile.mkdtemp(prefix="bench-seismic-"))
    try:
        baseline = wall_s([sys.executable, "-c", "import actions_cli.cli"])
        full = wall_s([sys.executable, "-m", "actions_cli", "seismic", str(EXAMPLE), "-o", str(out), "--quiet"])
        json_only = wall_s([sys.executable, "-m", "actions_cli", "seismic", str(EXAMPLE), "--json", "--format", "none"])
        svgs = len(list(out.rglob("*.svg")))
    finally:
        shutil.rmtree(out, ignore_errors=True)
    flag = "ok" if full < CLI_TARGET_S else "ABOVE TARGET"
    print(f"fresh process, best of 5 ({EXAMPLE.name})")
    print(f"{'baseline: import actions_cli.cli':44s} {baseline:7.3f} s   ratio  1.0")
    print(f"{'actions seismic --json --format none':44s} {json_only:7.3f} s   ratio {json_only / baseline:5.1f}")
    print(
        f"{'actions seismic -o DIR (md+html, ' + str(svgs) + ' svg)':44s} {full:7.3f} s   ratio "
        f"{full / baseline:5.1f}  (< {CLI_TARGET_S:g} s target: {flag})"
    )

    # in process: where the time goes
    from actions_cli import runner

    loaded = runner.load_file(EXAMPLE, None)
    sheets = runner.compute(loaded)
    runner.render(loaded, sheets, ("md", "html"))  # warm: imports, registry, templates
    load = best_ms(lambda: runner.load_file(EXAMPLE, None), repeat=5, number=5)
    compute = best_ms(lambda: runner.compute(loaded), repeat=5, number=5)
    render = best_ms(lambda: runner.render(loaded, runner.compute(loaded), ("md", "html")), repeat=3, number=2)
    print("in process (warm), best of rounds")
    print(f"{'load + validate':44s} {load:9.1f} ms")
    print(f"{'compute (build the sheet)':44s} {compute:9.1f} ms")
    print(f"{'compute + render md+html + 4 figures':44s} {render:9.1f} ms")


def bench_spectrum() -> None:
    periods = np.linspace(0.0, 5.0, N)
    kpz = 0.08
    baseline = best_ms(lambda: np.sqrt(periods))

    def rsa():
        return kpz * as1170_4.spectral_shape_factor(periods, "Be", ramp=True)

    a = rsa()
    cases = {
        "RSA = kpZ·Ch(T), Be, with ramp": rsa,
        "RSV from RSA (Eq. 2a)": lambda: avd.rsv_from_rsa(a, periods),
        "RSD from RSA (Eq. 2c)": lambda: avd.rsd_from_rsa(a, periods),
        "RSA+RSV+RSD together": lambda: (avd.rsv_from_rsa(rsa(), periods), avd.rsd_from_rsa(a, periods)),
        "paper's construct RSA (Eq. 1a-1c)": lambda: avd.paper_spectrum(0.08, 1.25, 3.5).rsa(periods),
    }
    print(f"{N} periods, best of 7 x 20 calls")
    print(f"{'baseline np.sqrt':44s} {baseline:9.3f} ms   ratio  1.0")
    for name, func in cases.items():
        ms = best_ms(func)
        flag = "ok" if ms < SPECTRUM_TARGET_MS else "ABOVE TARGET"
        print(f"{name:44s} {ms:9.3f} ms   ratio {ms / baseline:5.1f}  (< {SPECTRUM_TARGET_MS:g} ms: {flag})")


def main() -> None:
    bench_spectrum()
    print()
    bench_cli()


if __name__ == "__main__":
    main()
