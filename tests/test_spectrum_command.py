"""`actions spectrum` end to end: the CLI, the JSON contract, bad input, unit invariance, the
collision pulse, and the examples' expected values against independent computations
(scipy's solve_ivp on the analytic pulses, eqsig on the real record, the 2DOF equations
integrated by solve_ivp). g = 9.80665 m/s².
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES, assert_rejected
from scipy.integrate import solve_ivp

from actions_cli import commands, expect, runner, yamlio
from actions_cli.commands import spectrum as cmd
from actions_cli.errors import CalculationError

G = 9.80665
PULSES = EXAMPLES / "spectrum" / "paper-section3-pulses.yaml"
ELCENTRO = EXAMPLES / "spectrum" / "elcentro-1979-as1170-overlay.yaml"
RECORD = EXAMPLES / "spectrum" / "records" / "elcentro-array11-140.txt"
CONTRACT_KEYS = [
    "peak_ground_acceleration",
    "peak_ground_velocity",
    "peak_ground_displacement",
    "terminal_velocity",
    "max_acceleration",
    "max_velocity",
    "max_displacement",
    "corner_period_1",
    "corner_period_2",
]
PER_PERIOD = ("spectral_acceleration", "spectral_velocity", "spectral_displacement")


def sheets_of(path: Path):
    return runner.compute(runner.load_file(path, None))


def expected(path: Path, case: int) -> dict[str, expect.Expected]:
    """The parsed expect: block of one case of an example."""
    loaded = runner.load_file(path, None)
    return loaded.expectations[case]


def within(e: expect.Expected, value_si: float) -> bool:
    """Whether an SI value satisfies an expectation (its unit: g0, mm/s, mm or s)."""
    from actions_cli.sheet import Quantity

    unit = {"g0": "m/s^2", "mm/s": "m/s", "mm": "m", "s": "s"}[e.unit]
    return e.compare(Quantity(value_si, unit))[0]


# ---------------------------------------------------------------------------------------
# CLI, reports, JSON contract
# ---------------------------------------------------------------------------------------


@pytest.mark.usefixtures("drawn_afresh")
@pytest.mark.slow
def test_cli_writes_sheets_figures_and_csv_deterministically(cli, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    assert cli("spectrum", PULSES, "-o", a, "--quiet").exit_code == 0
    assert cli("spectrum", PULSES, "-o", b, "--quiet").exit_code == 0
    stem = PULSES.stem
    files = sorted(p.relative_to(a).as_posix() for p in a.rglob("*") if p.is_file())
    assert f"{stem}.md" in files and f"{stem}.html" in files
    figures = [f.rsplit("/", 1)[-1] for f in files if f.startswith(f"{stem}_figures/")]
    for i, name in enumerate(("ground-pulse-figure-2", "collision-pulse-half-sine-figure-4")):
        for fig in ("time-history.svg", "rsa.svg", "rsv.svg", "rsd.svg", "ad.svg", "spectrum-data.csv"):
            assert f"{i + 1:02d}-{name}-{fig}" in figures, (name, fig, figures)
    # the comparison (Figure 6) on both collision sheets, not on the ground pulse's
    assert sorted(f for f in figures if f.endswith("comparison.svg")) == [
        "02-collision-pulse-half-sine-figure-4-comparison.svg",
        "03-collision-pulse-2dof-impact-figure-4-comparison.svg",
    ]
    for rel in files:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel
    md = (a / f"{stem}.md").read_text()
    assert "Nigam &amp; Jennings (1969)" in md or "Nigam & Jennings (1969)" in md
    assert "Displacement plateau rule" in md and "T^0.5" in md
    assert r"T\_c2 beyond the period range" in md  # Markdown escapes the underscore
    assert (
        "Velocity plateau over the terminal velocity" in md and "Velocity plateau over the peak ground velocity" in md
    )


def test_json_keys_units_and_the_plateau(cli):
    result = cli("spectrum", PULSES, "--json", "--format", "none")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["command"] == "spectrum"
    ground, half_sine, collision = doc["cases"]
    declared = commands.result_units(commands.load("spectrum"))
    for case in doc["cases"]:
        for key, value in case["results"].items():
            assert value["unit"] == declared.unit(key), key
            assert isinstance(value["value"], float)
        for step in case["steps"]:
            assert step["reference"] and step["title"]
    assert set(CONTRACT_KEYS) <= set(ground["results"])
    for name in PER_PERIOD:
        assert f"{name}@0.2s" in ground["results"] and f"{name}@1s" in ground["results"]
    # collision pulses: no displacement plateau, so neither Dmax nor T_c2, and the warning
    for case in (half_sine, collision):
        assert "max_displacement" not in case["results"] and "corner_period_2" not in case["results"]
        assert any("T_c2 beyond the period range" in w for w in case["warnings"])
    assert not any("T_c2" in w for w in ground["warnings"])


def test_contract_keys_and_prefixes_are_declared():
    assert list(cmd.RESULT_KEYS) == CONTRACT_KEYS
    for name in PER_PERIOD:
        assert commands.is_result_key(commands.load("spectrum"), f"{name}@0.2s")
        assert not commands.is_result_key(commands.load("spectrum"), f"{name}@")
        assert not commands.is_result_key(commands.load("spectrum"), f"{name}:0.2s")


def test_prefix_forms_are_general():
    units_ = expect.ResultUnits({"f": "kN"}, {"code_load": "kN", "ordinate@": "mm"})
    assert units_.unit("code_load:x") == "kN" and units_.unit("ordinate@0.5s") == "mm"
    for key in ("code_load@x", "ordinate:0.5s", "ordinate@", "ordinates@1s"):
        with pytest.raises(KeyError):
            units_.unit(key)


def test_json_and_help_import_no_matplotlib(tmp_path):
    code = (
        "import sys\n"
        "from actions_cli.cli import main\n"
        f"sys.argv = ['actions', 'spectrum', {str(PULSES)!r}, '--json', '--format', 'none']\n"
        "try:\n    main()\nexcept SystemExit:\n    pass\n"
        "assert 'matplotlib' not in sys.modules, 'matplotlib imported'\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    code = (
        "import sys\nfrom actions_cli.cli import app\n"
        "try:\n    app(['spectrum', '--help'])\nexcept SystemExit:\n    pass\n"
        "print('HEAVY:' + ','.join(m for m in ('matplotlib', 'numpy', 'pint') if m in sys.modules))"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and proc.stdout.strip().splitlines()[-1] == "HEAVY:", proc.stdout + proc.stderr


def test_csv_holds_every_ordinate(cli, tmp_path):
    assert cli("spectrum", ELCENTRO, "-o", tmp_path, "--quiet").exit_code == 0
    (path,) = tmp_path.rglob("*spectrum-data.csv")
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    assert header[:5] == ["set", "period_s", "rsd_m", "rsv_m_per_s", "rsa_m_per_s2"]
    assert "record_over_code" in header and "code_rsa_m_per_s2" in header
    rows = [line.split(",") for line in lines[1:]]
    assert [r[0] for r in rows].count("grid") == 200 and [r[0] for r in rows].count("at_periods") == 4
    (sheet,) = sheets_of(ELCENTRO)
    at = {float(r[1]): r for r in rows if r[0] == "at_periods"}
    for t in (0.2, 0.5, 1.0, 2.0):
        row = dict(zip(header, at[t], strict=True))
        assert float(row["rsa_m_per_s2"]) / G == pytest.approx(
            sheet.results[f"spectral_acceleration@{t:g}s"].value.value, rel=1e-9
        )
        ratio = float(row["rsa_m_per_s2"]) / float(row["code_rsa_m_per_s2"])
        assert float(row["record_over_code"]) == pytest.approx(ratio, rel=1e-9)


def test_code_overlay_is_table_6_4(cli):
    # Melbourne Z = 0.08, P = 1/500 (kp = 1), class De: Ch = 1.98/T on T_c1 < T <= 1.5 s,
    # 2.97/T² beyond (Table 6.4), so RSA(1 s) = 0.08·1.98 g and RSA(2 s) = 0.08·2.97/4 g.
    (sheet,) = sheets_of(ELCENTRO)
    code = sheet.solution.code
    assert (code.kpz, code.site_class) == (pytest.approx(0.08), "De")
    assert code.rsa_at[2] / G == pytest.approx(0.08 * 1.98, rel=1e-12)
    assert code.rsa_at[3] / G == pytest.approx(0.08 * 2.97 / 4, rel=1e-12)
    (table,) = [t for t in sheet.tables if "AS 1170.4" in t.title]
    assert [row[0] for row in table.rows] == ["0.2", "0.5", "1", "2"]


def test_record_source_is_stated(cli):
    (sheet,) = sheets_of(ELCENTRO)
    note = next(n for n in sheet.notes if n.startswith("Record:"))
    for fragment in ("records/elcentro-array11-140.txt", "Imperial Valley", "7807 samples", "Δt = 0.005 s"):
        assert fragment in note, (fragment, note)
    assert "39.03 s" in note and "values in g0, scale 1" in note


# ---------------------------------------------------------------------------------------
# Independent checks of the examples' expected values
# ---------------------------------------------------------------------------------------


def sdof_peaks(acc, td: float, periods, zeta: float) -> np.ndarray:
    """max|u| of ü + 2ζωu̇ + ω²u = −a(t) from rest at each period: solve_ivp (DOP853) of the
    uncoupled oscillators together over the pulse, then the closed-form free vibration of each
    evaluated densely over three of its periods."""
    periods = np.atleast_1d(np.asarray(periods, dtype=float))
    n, w = periods.size, 2 * math.pi / periods

    def f(t, y):
        return np.concatenate([y[n:], -acc(t) - 2 * zeta * w * y[n:] - w * w * y[:n]])

    sol = solve_ivp(
        f,
        (0, td),
        np.zeros(2 * n),
        method="DOP853",
        rtol=1e-10,
        atol=1e-14,
        dense_output=True,
        max_step=min(periods.min(), td) / 40,
    )
    peaks = np.abs(sol.sol(np.linspace(0, td, 8001))[:n]).max(axis=1)
    wd, a = w * math.sqrt(1 - zeta * zeta), zeta * w
    for i in range(n):
        u0, v0 = sol.y[i, -1], sol.y[n + i, -1]
        s = np.linspace(0, 3 * periods[i], 30001)
        free = np.exp(-a[i] * s) * (u0 * np.cos(wd[i] * s) + (v0 + a[i] * u0) / wd[i] * np.sin(wd[i] * s))
        peaks[i] = max(peaks[i], np.abs(free).max())
    return peaks


def independent_spectrum(acc, td, periods, zeta=0.05):
    """SD, PSV, PSA at the periods."""
    sd = sdof_peaks(acc, td, periods, zeta)
    w = 2 * math.pi / np.asarray(periods)
    return sd, w * sd, w * w * sd


def test_pulse_examples_against_solve_ivp():
    grid = 0.02 * (10 / 0.02) ** (np.arange(200) / 199)
    D, td = 0.025, 1.0

    def ground(t):
        return 2 * math.pi * D / td**2 * math.sin(2 * math.pi * t / td)

    def half_sine(t):
        return 0.2 * math.sin(math.pi * t / 0.5)

    for case, acc, duration in ((0, ground, td), (1, half_sine, 0.5)):
        exp = expected(PULSES, case)
        sd, psv, psa = independent_spectrum(acc, duration, grid)
        amax, vmax = np.nanmax(psa), np.nanmax(psv)
        checks = {"max_acceleration": amax, "max_velocity": vmax, "corner_period_1": 2 * math.pi * vmax / amax}
        if case == 0:
            checks |= {"max_displacement": np.nanmax(sd), "corner_period_2": 2 * math.pi * np.nanmax(sd) / vmax}
        for t in (0.2, 1.0):
            d = float(sdof_peaks(acc, duration, t, 0.05)[0])
            w = 2 * math.pi / t
            checks |= {
                f"spectral_displacement@{t:g}s": d,
                f"spectral_velocity@{t:g}s": w * d,
                f"spectral_acceleration@{t:g}s": w * w * d,
            }
        tested = 0
        for key, value in checks.items():
            if key in exp:
                assert within(exp[key], value), (case, key, value, exp[key].text)
                tested += 1
        assert tested >= 5


def test_collision_pulse_against_the_2dof_equations():
    (_, _, sheet) = sheets_of(PULSES)
    m, k, M, K, v0 = 50.0, 1880.0, 1000.0, 1000.0 * (2 * math.pi / 10) ** 2, 0.65
    u_t = two_dof_terminal_velocity_dense(m, k, M, K, v0)
    r = sheet.solution
    assert r.ground.terminal_velocity == pytest.approx(u_t[0], rel=2e-4)
    assert r.ground.pga == pytest.approx(u_t[1], rel=1e-4)
    assert r.excitation.duration == pytest.approx(u_t[2], rel=1e-6)
    # the paper's observation: Vmax is consistent with the terminal velocity; for a pulse
    # short against T, the impulse limit PSV = V_T·exp(−ζ·acos ζ/√(1 − ζ²))
    zeta = 0.05
    limit = r.ground.terminal_velocity * math.exp(-zeta * math.acos(zeta) / math.sqrt(1 - zeta**2))
    assert r.fit.vmax == pytest.approx(limit, rel=0.01)
    assert 0.060 <= r.ground.terminal_velocity <= 0.065


def two_dof_terminal_velocity_dense(m, k, M, K, v0) -> tuple[float, float, float]:
    """(impulse/M, peak force/M, contact duration) of the elastic 2DOF impact, by solve_ivp."""

    def f(t, y):
        p = max(k * (y[0] - y[1]), 0.0)
        return [y[2], y[3], -p / m, (p - K * y[1]) / M, p]

    def separated(t, y):
        return y[0] - y[1]

    separated.terminal, separated.direction = True, -1
    sol = solve_ivp(
        f, (0, 5.0), [0, 0, v0, 0, 0], method="DOP853", rtol=1e-11, atol=1e-13, events=separated, dense_output=True
    )
    t = np.linspace(0, sol.t[-1], 20001)
    y = sol.sol(t)
    return sol.y[4, -1] / M, float((k * np.maximum(0.0, y[0] - y[1])).max() / M), float(sol.t[-1])


def test_elcentro_example_against_eqsig():
    from eqsig import sdof as eqsig_sdof

    acc = np.loadtxt(RECORD) * G
    dt = 0.005
    exp = expected(ELCENTRO, 0)
    assert within(exp["peak_ground_acceleration"], np.abs(acc).max())
    v = np.concatenate([[0.0], np.cumsum(0.5 * dt * (acc[1:] + acc[:-1]))])
    d = np.concatenate([[0.0], np.cumsum(v[:-1] * dt + dt * dt * (2 * acc[:-1] + acc[1:]) / 6)])
    assert within(exp["peak_ground_velocity"], np.abs(v).max())
    assert within(exp["peak_ground_displacement"], np.abs(d).max())
    periods = np.array([0.2, 0.5, 1.0, 2.0])
    sd, psv, psa = eqsig_sdof.pseudo_response_spectra(acc, dt, periods, 0.05)
    for i, t in enumerate(periods):
        for name, values in zip(PER_PERIOD, (psa, psv, sd), strict=True):
            key = f"{name}@{t:g}s"
            if key in exp:
                assert within(exp[key], values[i]), key
    grid = 0.02 * (10 / 0.02) ** (np.arange(200) / 199)
    long = grid[grid >= 0.1]  # T ≥ 20Δt: the tool does not subdivide, eqsig's samples are its own
    sd, psv, psa = eqsig_sdof.pseudo_response_spectra(acc, dt, long, 0.05)
    assert within(exp["max_acceleration"], psa.max())
    assert within(exp["max_velocity"], psv.max())
    assert within(exp["max_displacement"], sd.max())
    (sheet,) = sheets_of(ELCENTRO)
    np.testing.assert_allclose(sheet.solution.spectrum.sd[grid >= 0.1], sd, rtol=1e-6)


# ---------------------------------------------------------------------------------------
# Closed forms through the command
# ---------------------------------------------------------------------------------------


def test_rectangular_step_and_impulse_closed_forms(case_file):
    # undamped step of A held for t_d (T = 0.5 s and 1 s divide t_d): SD = 2A/ω², PSA = 2A;
    # a short pulse of impulse I = A·t_d: SD = (I/ω)·exp(−ζ·acos ζ/√(1 − ζ²)) as t_d/T → 0
    path = case_file(
        """\
        command: spectrum
        cases:
          - name: step
            pulse: {shape: rectangular, duration: 4 s, amplitude: 0.1 m/s^2}
            damping: 0 %
            at_periods: [0.5 s, 1 s]
          - name: impulse
            pulse: {shape: rectangular, duration: 1 ms, amplitude: 10 m/s^2}
            periods: {from: 0.5 s, to: 5 s, count: 20}
            at_periods: [2 s]
        """
    )
    step, impulse = sheets_of(path)
    for t in (0.5, 1.0):
        w = 2 * math.pi / t
        sd = step.results[f"spectral_displacement@{t:g}s"].value.value
        assert sd == pytest.approx(2 * 0.1 / w**2 * 1e3, rel=1e-9)
        assert step.results[f"spectral_acceleration@{t:g}s"].value.value == pytest.approx(0.2 / G, rel=1e-9)
    assert step.results["peak_ground_velocity"].value.value == pytest.approx(400.0, rel=1e-12)
    assert step.results["peak_ground_displacement"].value.value == pytest.approx(800.0, rel=1e-12)
    w, zeta, i = math.pi, 0.05, 10 * 1e-3
    limit = i / w * math.exp(-zeta * math.acos(zeta) / math.sqrt(1 - zeta**2))
    assert impulse.results["spectral_displacement@2s"].value.value == pytest.approx(limit * 1e3, rel=1e-4)


# ---------------------------------------------------------------------------------------
# Records: unit invariance, formats, baseline
# ---------------------------------------------------------------------------------------


def record_case(folder: Path, name: str, body: str, extra: str = "") -> Path:
    path = folder / name
    path.write_text(
        "command: spectrum\ncases:\n  - name: r\n    record:\n"
        + textwrap.indent(textwrap.dedent(body), "      ")
        + "    periods: {from: 0.05 s, to: 4 s, count: 30}\n    at_periods: [0.3 s]\n"
        + extra,
        encoding="utf-8",
    )
    return path


def test_results_are_unit_invariant(tmp_path):
    _, a = np.loadtxt(Path(__file__).parent / "data" / "synthetic_record.txt").T  # m/s²
    scales = {"g0": 1 / G, "m/s^2": 1.0, "cm/s^2": 100.0}
    results = []
    for unit, factor in scales.items():
        name = unit.replace("/", "_").replace("^", "")
        (tmp_path / f"{name}.txt").write_text("# synthetic\n" + "\n".join(f"{x * factor:.17g}" for x in a) + "\n")
        path = record_case(tmp_path, f"{name}.yaml", f"file: {name}.txt\ntime_step: 0.01 s\nunits: {unit}\n")
        (sheet,) = sheets_of(path)
        results.append({k: r.value.value for k, r in sheet.results.items()})
    assert set(results[0]) >= set(CONTRACT_KEYS) - {"max_displacement", "corner_period_2"}
    for other in results[1:]:
        assert other.keys() == results[0].keys()
        for key in other:
            assert other[key] == pytest.approx(results[0][key], rel=1e-12, abs=1e-12), key


def test_at2_two_column_and_scale_agree(tmp_path):
    data = Path(__file__).parent / "data"
    (tmp_path / "rec.AT2").write_bytes((data / "synthetic_record.AT2").read_bytes())
    (tmp_path / "rec.csv").write_text(
        "\n".join(f"{t:.4f}, {x:.17g}" for t, x in np.loadtxt(data / "synthetic_record.txt")) + "\n"
    )
    at2 = record_case(tmp_path, "a.yaml", "file: rec.AT2\n")
    csv = record_case(tmp_path, "b.yaml", "file: rec.csv\ncolumn: 2\ntime_column: 1\nunits: m/s^2\nscale: 2\n")
    (s1,) = sheets_of(at2)
    (s2,) = sheets_of(csv)
    assert s1.solution.excitation.time_step == s2.solution.excitation.time_step == pytest.approx(0.01)
    for key in ("peak_ground_acceleration", "max_velocity", "spectral_displacement@0.3s"):
        assert s2.results[key].value.value == pytest.approx(2 * s1.results[key].value.value, rel=1e-5), key


def test_baseline_correction_is_stated_and_removes_the_drift(tmp_path):
    t = np.arange(501) * 0.01
    a = 0.01 + 0.5 * np.cos(2 * np.pi * t)  # an offset: the velocity drifts by 0.01 m/s² · t
    (tmp_path / "drift.txt").write_text("\n".join(f"{x:.17g}" for x in a) + "\n")
    plain = record_case(tmp_path, "p.yaml", "file: drift.txt\ntime_step: 0.01 s\nunits: m/s^2\n")
    fixed = record_case(
        tmp_path, "f.yaml", "file: drift.txt\ntime_step: 0.01 s\nunits: m/s^2\n", "    baseline: linear\n"
    )
    ((before,), (after,)) = sheets_of(plain), sheets_of(fixed)
    assert any("baseline correction" in w for w in before.warnings)
    assert any(s.title.startswith("Baseline correction (linear)") for s in after.steps)
    assert abs(after.solution.ground.terminal_velocity) < 0.2 * abs(before.solution.ground.terminal_velocity)


def test_a_record_that_is_all_drift_is_refused(tmp_path):
    (tmp_path / "offset.txt").write_text("0.01\n" * 101)
    path = record_case(
        tmp_path, "o.yaml", "file: offset.txt\ntime_step: 0.01 s\nunits: m/s^2\n", "    baseline: linear\n"
    )
    with pytest.raises(CalculationError, match="zero throughout"):
        sheets_of(path)


# ---------------------------------------------------------------------------------------
# Bad input: exit 2, FILE:LINE: key: message, no traceback, no report files
# ---------------------------------------------------------------------------------------

BAD_CASES = [
    (
        "cases:\n  - name: x\n    pulse: {shape: half-sine, duration: 1 s, amplitude: 1 m/s^2}\n"
        "    record: {file: r.txt, time_step: 0.01 s, units: g0}\n",
        ["case.yaml:3: cases[0]:", "give either 'record' or 'pulse', not both"],
    ),
    ("cases:\n  - name: x\n    damping: 5 %\n", ["case.yaml:3: cases[0]:", "give 'record' or 'pulse'"]),
    (
        "cases:\n  - name: x\n    pulse: {shape: half-sine, duration: 1 s}\n",
        ["cases[0].pulse:", "give 'amplitude' or 'terminal_velocity'"],
    ),
    (
        "cases:\n  - name: x\n    pulse: {shape: rectangular, duration: 1 s, amplitude: 1 m/s^2, displacement: 1 mm}\n",
        ["cases[0].pulse:", "'displacement': not a field of shape 'rectangular'"],
    ),
    (
        "cases:\n  - name: x\n    pulse: {shape: half-sine, duration: 1 s, amplitude: 0.3 g}\n",
        ["cases[0].pulse.amplitude:", "'g' is grams"],
    ),
    (
        "cases:\n  - name: x\n    pulse: {shape: ground-displacement, displacement: 25 mm, duration: 1 s}\n"
        "    periods: {from: 1 s, to: 1.5 s}\n",
        ["cases[0].periods:", "at least one octave"],
    ),
    (
        "cases:\n  - name: x\n    pulse: {shape: ground-displacement, displacement: 25 mm, duration: 1 s}\n"
        "    at_periods: [0.2 s]\n    expect:\n      spectral_velocity@0.3s: 1 mm/s\n",
        ["cases[0]:", "'spectral_velocity@0.3s' names the period '0.3s', which is not in at_periods (listed: 0.2s"],
    ),
    (
        "cases:\n  - name: x\n    pulse: {shape: ground-displacement, displacement: 25 mm, duration: 1 s}\n"
        "    expect:\n      spectral_speed@1s: 1 mm/s\n",
        ["case.yaml:6: cases[0].expect.spectral_speed@1s:", "unknown result key"],
    ),
    (
        "cases:\n  - name: x\n    pulse:\n      shape: collision\n"
        "      projectile: {mass: 1 kg, velocity: 1 m/s, restitution: 1}\n      target: {mass: 10 kg, period: 1 s}\n",
        ["cases[0].pulse:", "needs a soft projectile"],
    ),
    (
        "cases:\n  - name: x\n    pulse: {shape: ground-displacement, displacement: 25 mm, duration: 1 s}\n"
        "    annual_probability: 1/500\n",
        ["cases[0]:", "give 'site' too"],
    ),
]


@pytest.mark.parametrize("body, fragments", BAD_CASES)
def test_bad_cases_exit_2_with_file_line_key(cli, tmp_path, case_file, body, fragments):
    (tmp_path / "r.txt").write_text("0\n1\n0\n")
    path = case_file("command: spectrum\n" + body)
    out = tmp_path / "out"
    result = cli("spectrum", path, "-o", out)
    assert_rejected(result, path, out, fragments)


BAD_RECORDS = [  # (file text, record block, key path under cases[0], message)
    (
        "0.0\n0.1\nabc\n",
        "file: r.txt\ntime_step: 0.01 s\nunits: g0\n",
        "record",
        "record file r.txt:3: column 1: 'abc' is not a number",
    ),
    (
        "0.0\n0.1\nnan\n",
        "file: r.txt\ntime_step: 0.01 s\nunits: g0\n",
        "record",
        "r.txt:3: column 1: 'nan' is not a finite number",
    ),
    (
        "0 0\n0.01 1\n0.025 0\n0.03 1\n",
        "file: r.txt\ncolumn: 2\ntime_column: 1\nunits: g0\n",
        "record",
        "record file r.txt:3: time 0.025 s is off the uniform grid",
    ),
    ("# h\n0\n1\n0\n", "file: r.txt\nunits: g0\n", "record", "give 'time_step'"),
    ("0\n1\n0\n", "file: r.txt\ntime_step: 0.01 s\n", "record", "give 'units'"),
    ("0\n1\n0\n", "file: r.txt\ntime_step: 0.01 s\nunits: g\n", "record.units", "'g' is grams"),
    ("0\n1\n0\n", "file: r.txt\ntime_step: 0.01 s\nunits: 1 g0\n", "record.units", "expected a unit alone"),
    ("0\n1\n0\n", "file: r.txt\ntime_step: 0.01 s\nunits: g0\nscale: 0\n", "record.scale", "scale must not be 0"),
    (
        "0\n1\n0\n",
        "file: r.txt\ntime_step: 0.01 s\nunits: g0\ncolumn: true\n",
        "record.column",
        "expected a whole number",
    ),
    (
        "0\n1\n0\n",
        "file: ../outside.txt\ntime_step: 0.01 s\nunits: g0\n",
        "record",
        "must be inside the case file's folder",
    ),
    (
        "0\n1\n0\n",
        "file: missing.txt\ntime_step: 0.01 s\nunits: g0\n",
        "record",
        "record file missing.txt: cannot read",
    ),
    (
        "0 0\n0.01 1\n0.02 0\n",
        "file: r.txt\ncolumn: 2\ntime_column: 1\ntime_step: 0.01 s\nunits: g0\n",
        "record",
        "remove 'time_step'",
    ),
]


@pytest.mark.parametrize("text, record, key, fragment", BAD_RECORDS)
def test_bad_records_exit_2_with_their_line(cli, tmp_path, text, record, key, fragment):
    case_dir = tmp_path / "cases"
    case_dir.mkdir()
    (case_dir / "r.txt").write_text(text)
    (tmp_path / "outside.txt").write_text(text)
    path = record_case(case_dir, "case.yaml", record)
    out = tmp_path / "out"
    result = cli("spectrum", path, "-o", out)
    line = yamlio.load(path)[1][("cases", 0, *key.split("."))]
    assert_rejected(result, path, out, [f"case.yaml:{line}: cases[0].{key}: ", fragment])


def test_no_report_when_another_file_is_bad(cli, tmp_path, case_file):
    good = case_file(PULSES.read_text(), "good.yaml")
    bad = case_file("command: spectrum\ncases:\n  - name: x\n    pulse: {shape: square}\n", "bad.yaml")
    out = tmp_path / "out"
    result = cli("spectrum", good, bad, "-o", out)
    assert_rejected(result, bad, out, ["bad.yaml:4: cases[0].pulse.shape", "expected one of"])


def test_a_zero_record_fails_the_calculation_without_reports(cli, tmp_path):
    (tmp_path / "zero.txt").write_text("0\n0\n0\n0\n")
    path = record_case(tmp_path, "z.yaml", "file: zero.txt\ntime_step: 0.01 s\nunits: g0\n")
    out = tmp_path / "out"
    result = cli("spectrum", path, "-o", out)
    assert result.exit_code == 1 and "zero throughout" in result.stderr and "Traceback" not in result.output
    assert not out.exists() or not any(out.rglob("*"))


def test_check_covers_the_spectrum_examples(cli):
    result = cli("check", EXAMPLES / "spectrum")
    assert result.exit_code == 0, result.stdout + result.stderr
    assert " 0 not met" in result.stdout


def test_a_calculation_beyond_the_work_limit_is_bad_input(cli, tmp_path):
    (tmp_path / "long.txt").write_text("0.1\n-0.1\n" * 100_000)
    path = tmp_path / "long.yaml"
    path.write_text(
        "command: spectrum\ncases:\n  - name: long\n    record: {file: long.txt, time_step: 0.01 s, units: g0}\n"
        "    periods: {from: 0.001 s, to: 10 s, count: 2000}\n"
    )
    out = tmp_path / "out"
    result = cli("spectrum", path, "-o", out)
    assert_rejected(result, path, out, ["long.yaml:3: cases[0]:", "oscillator steps, more than the 2e+09 computed"])


# --- hostile records, pulses and hashes ---------------------------------------------------


def test_a_decimal_comma_export_is_bad_input_with_its_line(cli, tmp_path):
    (tmp_path / "r.txt").write_text("# acc (g), decimal commas\n12,5\n-30,25\n41,0\n-7,75\n", encoding="utf-8")
    out = tmp_path / "out"
    path = record_case(tmp_path, "a.yaml", "file: r.txt\ntime_step: 0.01 s\nunits: g0\n")
    result = cli("spectrum", path, "-o", out)
    assert_rejected(result, path, out, ["a.yaml:4: cases[0].record: record file r.txt:2: has 2 columns", "'column'"])
    path = record_case(tmp_path, "b.yaml", "file: r.txt\ncolumn: 1\ntime_step: 0.01 s\nunits: g0\n")
    result = cli("spectrum", path, "-o", out)
    assert_rejected(result, path, out, ["record file r.txt:2: every line is two whole numbers separated by a comma"])


@pytest.mark.parametrize("big", ["1e400", "1D999"])
def test_an_overflowing_record_value_is_bad_input_without_numpy_warnings(cli, tmp_path, big):
    (tmp_path / "r.txt").write_text(f"0 0.1\n0.01 0.2\n{big} 0.3\n0.03 0.1\n", encoding="utf-8")
    out = tmp_path / "out"
    path = record_case(tmp_path, "a.yaml", "file: r.txt\ncolumn: 2\ntime_column: 1\nunits: g0\n")
    result = cli("spectrum", path, "-o", out)
    assert_rejected(result, path, out, [f"record file r.txt:3: column 1: '{big}' overflows"])
    assert "RuntimeWarning" not in result.stderr and "internal error" not in result.stderr


def test_extreme_time_steps_are_refused_or_computed_never_an_internal_error(cli, tmp_path):
    header = "t\ne\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    4, DT=   1E20 SEC\n 0.1 0.2 0.0 -0.1\n"
    (tmp_path / "r.at2").write_text(header, encoding="utf-8")
    out = tmp_path / "out"
    path = record_case(tmp_path, "a.yaml", "file: r.at2\n")
    result = cli("spectrum", path, "-o", out)
    assert_rejected(result, path, out, ["the record's time step (from the file) '1e+20 s' is outside the range"])
    # Δt = 1e15 s (the largest duration read) with periods from 1e-6 s: 64 subdivisions, computed
    (tmp_path / "r.txt").write_text("0\n1\n-1\n0.5\n0\n", encoding="utf-8")
    path = tmp_path / "b.yaml"
    path.write_text(
        "command: spectrum\ncases:\n  - name: r\n    record: {file: r.txt, time_step: 1e15 s, units: g0}\n"
        "    periods: {from: 1e-6 s, to: 1e-5 s, count: 5}\n",
        encoding="utf-8",
    )
    result = cli("spectrum", path, "--format", "none", "--json")
    assert result.exit_code == 0, result.stderr
    assert "numerical warning" not in result.stderr


def test_the_work_limit_and_its_message_apply_to_pulses(cli, tmp_path):
    out = tmp_path / "out"
    path = tmp_path / "p.yaml"
    path.write_text(
        "command: spectrum\ncases:\n  - name: p\n    pulse: {shape: half-sine, duration: 1 s, amplitude: 1 m/s^2}\n"
        "    periods: {from: 1e-9 s, to: 1e-8 s, count: 5}\n",
        encoding="utf-8",
    )
    result = cli("spectrum", path, "-o", out)
    assert_rejected(result, path, out, ["p.yaml:3: cases[0]: the pulse (", "more than the 2e+09 computed"])


def test_a_collision_pulse_beyond_the_work_limit_stops_before_it_is_sampled(tmp_path):
    text = (
        "command: spectrum\ncases:\n  - name: c\n    pulse:\n      shape: collision\n"
        "      projectile: {mass: 1000 kg, velocity: 10 m/s, stiffness: 1000 kN/m, restitution: 0.5}\n"
        "      target: {mass: 5000 kg, period: 0.5 s}\n"
        "    periods: {from: 1e-9 s, to: 1e-8 s, count: 50}\n"
    )
    path = tmp_path / "c.yaml"
    path.write_text(text, encoding="utf-8")
    loaded = runner.load_file(path, None)
    with pytest.raises(CalculationError, match=r"the pulse \(\d+ samples at .* more than the 2e\+09 computed"):
        runner.compute(loaded)


def test_a_record_is_read_once_and_the_worker_computes_the_samples_validated(tmp_path, monkeypatch):
    from actions_cli import records

    record = tmp_path / "r.txt"
    record.write_text("".join(f"{math.sin(i / 7):.6f}\n" for i in range(400)), encoding="utf-8")
    path = record_case(tmp_path, "a.yaml", "file: r.txt\ntime_step: 0.01 s\nunits: g0\n")
    reads = []
    real = records.read_record
    monkeypatch.setattr(records, "read_record", lambda *a, **k: reads.append(a) or real(*a, **k))
    loaded = runner.load_file(path, None)
    assert len(reads) == 1
    expected = runner.compute(loaded)[0].results["peak_ground_acceleration"].value
    # the file changes after validation: the work item carries the parsed samples, not the file
    record.write_text("not a record\n", encoding="utf-8")
    result = runner.process((str(path), loaded.command, loaded.source, loaded.records, ()))
    assert result.error is None and len(reads) == 1
    assert result.sheets[0].results["peak_ground_acceleration"].value == expected


def test_the_input_hash_covers_the_record_file(tmp_path):
    import hashlib

    for name, scale in (("one", 1.0), ("two", 2.0)):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "r.txt").write_text("".join(f"{scale * math.sin(i / 7):.6f}\n" for i in range(50)))
        record_case(folder, "a.yaml", "file: r.txt\ntime_step: 0.01 s\nunits: g0\n")
    one, two = (runner.load_file(tmp_path / n / "a.yaml", None) for n in ("one", "two"))
    assert one.source == two.source and one.input_sha256 != two.input_sha256
    # sha256sum a.yaml r.txt | cut -c1-64 | sha256sum
    lines = "".join(hashlib.sha256((tmp_path / "one" / f).read_bytes()).hexdigest() + "\n" for f in ("a.yaml", "r.txt"))
    assert one.input_sha256 == hashlib.sha256(lines.encode()).hexdigest()
    assert [name for name, _, _ in one.inputs()] == [str(tmp_path / "one" / "a.yaml"), "r.txt"]
    pulses = runner.load_file(PULSES, None)  # a file that reads no other: its own SHA-256, as before
    assert pulses.input_sha256 == hashlib.sha256(PULSES.read_bytes()).hexdigest()


def test_the_package_lists_the_record_file_in_appendix_a(cli, tmp_path):
    import hashlib

    folder = tmp_path / "job"
    folder.mkdir()
    (folder / "r.txt").write_text("".join(f"{math.sin(i / 7):.6f}\n" for i in range(50)))
    path = record_case(folder, "a.yaml", "file: r.txt\ntime_step: 0.01 s\nunits: g0\n")
    out = tmp_path / "job.html"
    result = cli("package", path, "-o", out)
    assert result.exit_code == 0, result.stderr
    html = out.read_text(encoding="utf-8")
    sha = hashlib.sha256((folder / "r.txt").read_bytes()).hexdigest()
    assert f"Reads <code>r.txt</code> ({(folder / 'r.txt').stat().st_size} bytes), SHA-256 <code>{sha}</code>" in html
    assert runner.load_file(path, None).input_sha256 in html
