"""Benchmark: Table 6.4 Ch(T) and the tri-linear RSA on 10^5 periods in one call.

Run by hand (not collected by pytest):

    python tests/benchmarks/bench_spectrum.py

Prints the best-of-N time of each call and its ratio to a baseline (np.sqrt on the same
array) measured in the same process, so the ratio is comparable between machines. The
target is < 50 ms for Ch(T) on 10^5 periods; nothing here asserts on absolute time.
"""

from __future__ import annotations

import timeit

import numpy as np

from actions_cli.provisions import as1170_4

N = 100_000
REPEAT = 7
NUMBER = 20
TARGET_MS = 50.0


def best_ms(func) -> float:
    """Best time of one call in ms over REPEAT rounds of NUMBER calls."""
    return min(timeit.repeat(func, repeat=REPEAT, number=NUMBER)) / NUMBER * 1e3


def main() -> None:
    periods = np.linspace(0.0, 5.0, N)
    tri = as1170_4.standard_spectrum(0.08, "Be")

    baseline = best_ms(lambda: np.sqrt(periods))
    cases = {
        "Ch(T) Be, ramp (modal)": lambda: as1170_4.spectral_shape_factor(periods, "Be"),
        "Ch(T) De, no ramp (ESA)": lambda: as1170_4.spectral_shape_factor(periods, "De", ramp=False),
        "tri-linear RSA (Eq. 1a-1c)": lambda: tri.rsa(periods),
        "tri-linear RSD (Eq. 1 + 2c)": lambda: tri.rsd(periods),
    }
    print(f"{N} periods, best of {REPEAT} x {NUMBER} calls")
    print(f"{'baseline np.sqrt':32s} {baseline:9.3f} ms   ratio  1.0")
    for name, func in cases.items():
        ms = best_ms(func)
        flag = ""
        if name.startswith("Ch"):
            flag = "  (< 50 ms target: ok)" if ms < TARGET_MS else "  (ABOVE 50 ms target)"
        print(f"{name:32s} {ms:9.3f} ms   ratio {ms / baseline:5.1f}{flag}")


if __name__ == "__main__":
    main()
