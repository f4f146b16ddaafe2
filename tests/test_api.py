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
