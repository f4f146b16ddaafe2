"""Write the synthetic ground-acceleration record used by the response-spectrum tests.

    python tests/data/make_synthetic_record.py

Filtered white noise with a fixed seed, so the files are reproducible and free of any licence:
Gaussian white noise (numpy PCG64, seed 20260611) shaped in the frequency domain by a
Kanai–Tajimi filter (f_g = 2.5 Hz, ζ_g = 0.6) times a Clough–Penzien high-pass
(f_f = 0.25 Hz, ζ_f = 0.6), multiplied by a trapezoidal envelope (quadratic rise over 0–2 s,
strong motion 2–8 s, exponential decay e^(−0.35 (t − 8 s)) after), scaled to a peak ground
acceleration of 3.0 m/s². 2001 samples at Δt = 0.01 s (20 s).

Writes ``synthetic_record.txt`` (two columns: time in s, acceleration in m/s²; ``#`` header)
and ``synthetic_record.AT2`` (the same record in the PEER NGA .AT2 layout, in g with
g = 9.80665 m/s², 5 values per line, 7 significant digits).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
SEED = 20260611
DT = 0.01
NPTS = 2001
PGA = 3.0  # m/s²
G = 9.80665


def record() -> np.ndarray:
    rng = np.random.default_rng(SEED)
    noise = rng.standard_normal(NPTS)
    f = np.fft.rfftfreq(NPTS, DT)
    rg, rf = f / 2.5, f / 0.25
    kanai_tajimi = (1 + 4 * 0.36 * rg**2) / ((1 - rg**2) ** 2 + 4 * 0.36 * rg**2)
    high_pass = rf**4 / ((1 - rf**2) ** 2 + 4 * 0.36 * rf**2)
    shaped = np.fft.irfft(np.fft.rfft(noise) * np.sqrt(kanai_tajimi * high_pass), NPTS)
    t = np.arange(NPTS) * DT
    envelope = np.where(t < 2.0, (t / 2.0) ** 2, np.where(t <= 8.0, 1.0, np.exp(-0.35 * (t - 8.0))))
    acc = shaped * envelope
    return acc * (PGA / np.max(np.abs(acc))) + 0.0  # + 0.0: no negative zeros


def main() -> None:
    acc = record()
    t = np.arange(NPTS) * DT
    header = (
        "# Synthetic ground acceleration (tests/data/make_synthetic_record.py): filtered white noise,\n"
        f"# seed {SEED}, Kanai-Tajimi 2.5 Hz / 0.6 x Clough-Penzien 0.25 Hz / 0.6, trapezoidal envelope,\n"
        f"# PGA {PGA} m/s^2, {NPTS} samples at dt = {DT} s.\n"
        "# columns: time (s), acceleration (m/s^2)\n"
    )
    lines = [f"{ti:.2f} {ai: .10e}" for ti, ai in zip(t, acc, strict=True)]
    (HERE / "synthetic_record.txt").write_text(header + "\n".join(lines) + "\n", encoding="utf-8")
    values = acc / G
    rows = ["".join(f"{v:15.7E}" for v in values[i : i + 5]) for i in range(0, NPTS, 5)]
    at2 = [
        "PEER NGA STRONG MOTION DATABASE RECORD",
        "SYNTHETIC, filtered white noise, tests/data/make_synthetic_record.py",
        "ACCELERATION TIME SERIES IN UNITS OF G",
        f"NPTS= {NPTS:5d}, DT= {DT:.4f} SEC",
        *rows,
    ]
    (HERE / "synthetic_record.AT2").write_text("\n".join(at2) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
