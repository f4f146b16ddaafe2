"""The Python API (actions_cli.api): the README's example runs, and a case from Python is
validated and computed as the same case from a file."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from actions_cli import api, registry, runner

ROOT = Path(__file__).resolve().parents[1]


def _readme_example() -> str:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## Python API") :]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_runs(capsys):
    exec(compile(_readme_example(), "README.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    assert (
        out[0] == "4.080 kN"
    )  # paper Section 4 example: F = 4.08 kN (as examples/impact/section4-hard-projectile.yaml)
    assert out[1].startswith("4.07999") and out[1].endswith("kN")


def test_the_readme_sweep_example_runs():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## Python API") : text.index("## Case files")]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 2
    scope: dict = {}
    exec(compile(blocks[1], "README.md", "exec"), scope)
    ratio = scope["ratio"]
    assert ratio.shape == (2, 40) and (ratio > 0).all()


def test_every_command_is_in_the_api():
    for entry in registry.ENTRIES:
        command = getattr(api, entry.name.replace("-", "_"))
        assert command.name == entry.name and entry.name.replace("-", "_") in api.__all__


def test_importing_the_package_loads_no_command():
    code = "import sys, actions_cli; assert not [m for m in sys.modules if m.startswith('actions_cli.')]"
    subprocess.run([sys.executable, "-c", code], check=True)


def test_a_case_from_python_gives_the_file_s_sheet():
    from actions_cli import yamlio

    path = ROOT / "examples" / "impact" / "section5-two-dof.yaml"
    from_file = runner.compute(runner.load_file(path, "impact"))[0]
    raw, _ = yamlio.load(path)
    values = {k: v for k, v in raw["cases"][0].items() if k != "expect"}
    sheet = api.impact.sheet(values)
    assert sheet.to_dict()["cases"][0] == from_file.to_json()
    assert sheet.results["reaction_force"].to("N").magnitude == pytest.approx(from_file.solution.design.F, rel=1e-12)
    assert "<html" in sheet._repr_html_() and sheet.to_markdown().startswith("#")


def test_bad_values_give_the_case_file_messages():
    with pytest.raises(api.InputError) as caught:
        api.impact.solve({"projectile": {"mass": "10 m", "velocity": 1.0, "restitution": 1}, "target": {"mass": 1.0}})
    lines = str(caught.value).splitlines()
    assert lines[0].startswith("(python): projectile.mass: expected a mass")
    assert "(python): target: give 'period' or 'stiffness'" in lines


def test_a_record_from_numbers_is_the_record_from_its_file(monkeypatch):
    import numpy as np

    rec = ROOT / "tests" / "data" / "synthetic_record.txt"
    monkeypatch.chdir(rec.parent)  # a record file is read relative to the working directory
    t, a = np.loadtxt(rec, comments="#", unpack=True)
    common = {"name": "r", "periods": {"from": "0.05 s", "to": "2 s", "count": 12}, "at_periods": ["0.5 s"]}
    from_file = api.spectrum.sheet(
        {**common, "record": {"file": str(rec), "time_column": 1, "column": 2, "units": "m/s^2"}}
    )
    from_numbers = api.spectrum.sheet({**common, "record": {"acceleration": a, "time": t, "units": "m/s^2"}})
    assert from_numbers.to_dict()["cases"][0]["results"] == from_file.to_dict()["cases"][0]["results"]
    dt = api.spectrum.sheet({**common, "record": {"acceleration": a, "time_step": 0.01, "units": "m/s^2"}})
    assert dt.results["peak_ground_acceleration"] == from_file.results["peak_ground_acceleration"]


SWEEP_CASE = {
    "projectile": {"mass": "10 kg", "velocity": "10 m/s", "restitution": 1, "period": "0.05 s"},
    "target": {"mass": "100 kg", "period": "0.28 s", "damping": "2 %"},
}


def _two_dof_peak_reaction(m, v0, k, M, K, c, t_end):
    """An independent integration (scipy solve_ivp, DOP853) of the projectile on its contact spring
    (compression only, ν = 1) against the damped target: the largest |K·x + c·ẋ| of its dense
    output sampled every 2 µs."""
    import math

    import numpy as np
    from scipy.integrate import solve_ivp

    def rhs(t, y):
        x1, v1, x2, v2 = y
        f = max(0.0, k * (x1 - x2))
        return [v1, -f / m, v2, (f - K * x2 - c * v2) / M]

    fastest = 2 * math.pi / math.sqrt(k / m + k / M + K / M)  # shorter than either period of the pair
    sol = solve_ivp(
        rhs,
        (0.0, t_end),
        [0.0, v0, 0.0, 0.0],
        method="DOP853",
        max_step=fastest / 50,
        rtol=1e-10,
        atol=1e-13,
        dense_output=True,
    )
    y = sol.sol(np.linspace(0.0, t_end, int(t_end / 2e-6) + 1))
    return float(np.max(np.abs(K * y[2] + c * y[3])))


def test_a_sweep_from_arrays_gives_the_peaks_of_an_independent_integration():
    import math

    import numpy as np

    from actions_cli import units

    T = np.array([0.1, 0.28])
    data = api.impact.sweep(SWEEP_CASE, target_period=T, projectile_period=np.array([0.02, 0.05]))
    assert data.reaction.shape == (2, 2) and np.all(data.T == T)
    m, v0, M, zeta = 10.0, 10.0, 100.0, 0.02
    for i, Tm in enumerate((0.02, 0.05)):
        for j, Tj in enumerate(T):
            K = M * (2 * math.pi / Tj) ** 2
            k = m * (2 * math.pi / Tm) ** 2
            c = 2 * zeta * math.sqrt(K * M)
            expected = _two_dof_peak_reaction(m, v0, k, M, K, c, 3 * Tj)
            assert data.reaction[i, j] == pytest.approx(expected, rel=1e-5), (Tm, Tj)
    # the same sweep in pint Quantities (ms, kN/m) gives the same SI arrays
    q = units.registry().Quantity
    k_si = data.k
    again = api.impact.sweep(SWEEP_CASE, target_period=q(T * 1000, "ms"), projectile_stiffness=q(k_si / 1000, "kN/m"))
    np.testing.assert_allclose(again.reaction, data.reaction, rtol=1e-12)
    np.testing.assert_allclose(again.Tm, [0.02, 0.05], rtol=1e-12)


def test_a_sweep_point_is_the_case_s_own_time_history():
    """The sweep's point at the case's own periods is the case's 2DOF design reaction."""
    import numpy as np

    data = api.impact.sweep(SWEEP_CASE, target_period=np.array([0.28]))  # the case's projectile (Tm = 0.05 s)
    result = api.impact.solve(SWEEP_CASE)
    assert data.Tm == pytest.approx([0.05], rel=1e-12)
    assert data.reaction[0, 0] == pytest.approx(result.run.reaction_force, rel=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "path", "message"),
    [
        ({"target_period": [0.1, -1.0]}, "target_period", "finite and positive"),
        ({"target_period": [[0.1]]}, "target_period", "1-D"),
        ({"target_period": "0.1 s"}, "target_period", "numbers in s"),
        (
            {"target_period": [0.1], "projectile_period": [0.1], "projectile_stiffness": [1e5]},
            "projectile_period",
            "not both",
        ),
    ],
)
def test_bad_sweep_arrays_are_refused_with_their_name(kwargs, path, message):
    with pytest.raises(api.InputError) as caught:
        api.impact.sweep(SWEEP_CASE, **kwargs)
    assert path in str(caught.value) and message in str(caught.value)


def test_a_sweep_array_in_the_wrong_unit_is_refused():
    from actions_cli import units

    with pytest.raises(api.InputError, match="expected a quantity in s"):
        api.impact.sweep(SWEEP_CASE, target_period=units.registry().Quantity([1.0], "m"))
