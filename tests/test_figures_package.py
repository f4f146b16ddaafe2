"""The figures package (report/figures/): its public names, deterministic SVG, the house style
taken from style.py only, typed figure inputs, and the physics it draws taken from mechanics."""

from __future__ import annotations

import ast
import dataclasses
import inspect
import math
from pathlib import Path

import numpy as np
import pytest

from actions_cli.constants import STANDARD_GRAVITY
from actions_cli.mechanics import impact as mech
from actions_cli.report import figures
from actions_cli.report.figures import impact, member, pier, style, sweep


def test_capacity_line_acceleration_against_a_hand_value():
    # T = 0.5 s: (2π/T)² = 4π²/0.25 = 157.9137 s⁻²; at Δ = 10 mm, A = 1.579137 m/s²
    assert mech.capacity_acceleration(0.5, 0.010) == pytest.approx(1.579137, rel=1e-6)
    assert 4 * math.pi**2 / 0.25 * 0.010 == pytest.approx(1.579137, rel=1e-6)


def test_capacity_line_meets_the_demand_hyperbola_at_the_hard_model_point():
    # Section 4: the line A = (2π/T)²Δ meets A·Δ = V² at Δ = VT/2π, A = 2πV/T
    V, T = 3.0, 0.28
    D = mech.hard_displacement(V, T)
    assert mech.capacity_acceleration(T, D) == pytest.approx(mech.hard_acceleration(V, T), rel=1e-12)
    assert mech.capacity_acceleration(T, D) * D == pytest.approx(V**2, rel=1e-12)


# --------------------------------------------------------------------------- the package's layout

PACKAGE = Path(figures.__file__).parent
FIGURE_MODULES = (impact, sweep, pier, member)
SEISMIC = PACKAGE / "seismic.py"

#: The figure functions of each module and the typed input each takes.
FIGURES = {
    impact: {"impact_action_diagram": "ActionDiagramData", "time_history_figure": "TimeHistoryData"},
    pier: {"pier_action_diagram": "PierDiagramData", "design_chart": "DesignChartData"},
    member: {"member_shapes_figure": "MemberShapesData"},
    sweep: dict.fromkeys(
        ("action_diagram", "acceleration_spectrum", "force_ratio", "displacement_spectrum"), "SweepData"
    ),
}


def test_the_names_used_before_the_package_are_still_importable_from_it():
    # the seismic figures, the commands and tests imported these from report/figures.py
    old = ["CAPACITY", "DEMAND", "GREY", "SOFT", "STYLE", "FigureRangeError", "G", "add_g_axis", "demand_curve"]
    old += ["impact_action_diagram", "label_point", "new_figure", "set_limits", "styled", "time_history_figure"]
    old += ["to_svg"]
    assert set(old) <= set(figures.__all__)
    for name in old:
        home = style if hasattr(style, name) else impact
        assert getattr(figures, name) is getattr(home, name, STANDARD_GRAVITY), name
    assert figures.G == STANDARD_GRAVITY == 9.80665


def test_each_module_has_its_figures_and_their_typed_inputs():
    for module, funcs in FIGURES.items():
        for name, data_type in funcs.items():
            params = list(inspect.signature(getattr(module, name)).parameters.values())
            assert len(params) == 1 and params[0].annotation == data_type, (module.__name__, name)
    for cls in (impact.ActionDiagramData, impact.TimeHistoryData, pier.PierDiagramData, pier.DesignChartData):
        assert dataclasses.is_dataclass(cls) and cls.__dataclass_params__.frozen, cls
        source = inspect.getsource(cls)
        for f in dataclasses.fields(cls):  # every field has its docstring (meaning and SI unit)
            assert f"    {f.name}: " in source and '"""' in source.split(f"    {f.name}: ", 1)[1].split("\n")[1], f.name


def _tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(encoding="utf-8"))


def _imports(tree: ast.Module):
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            yield node.module or "", [a.name for a in node.names]
        elif isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, []


STYLE_NAMES = {
    n
    for n in vars(style)
    if not n.startswith("_") and getattr(getattr(style, n), "__module__", style.__name__) == style.__name__
}


def test_every_figure_module_takes_its_style_from_style_py_only():
    assert {"STYLE", "DEMAND", "new_figure", "to_svg", "label_point", "set_limits"} <= STYLE_NAMES
    for path in [Path(m.__file__) for m in FIGURE_MODULES] + [SEISMIC]:
        tree = _tree(path)
        for module, names in _imports(tree):
            if module.startswith("actions_cli.report.figures"):
                wrong = set(names) & STYLE_NAMES if module != "actions_cli.report.figures.style" else set()
                assert not wrong, f"{path.name} imports {sorted(wrong)} from {module}, not from style.py"
            assert module not in ("cycler", "matplotlib.backends.backend_svg"), f"{path.name} imports {module}"
            assert "rc_context" not in names and "rcParams" not in names, path.name
        calls = {n.func.attr for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Attribute)}
        assert not calls & {"savefig", "rc_context", "update"}, path.name  # output and settings: style.py only
    for module in FIGURE_MODULES:  # colours are the style's (the seismic module keeps its own IMPACT colour)
        literals = [n.value for n in ast.walk(_tree(Path(module.__file__))) if isinstance(n, ast.Constant)]
        assert not [v for v in literals if isinstance(v, str) and v.startswith("#")], module.__name__


def test_figure_modules_draw_physics_through_mechanics():
    # no 2π, g or V² of their own: the hyperbola, the caps and the lines come from mechanics
    for module in FIGURE_MODULES:
        tree = _tree(Path(module.__file__))
        names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
        attrs = {n.attr for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
        powers = [n for n in ast.walk(tree) if isinstance(n, ast.BinOp) and isinstance(n.op, ast.Pow)]
        floats = {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, float)}
        assert not ({"pi", "TWO_PI", "G"} & (names | attrs)), module.__name__
        assert not powers and not floats & {9.80665, 9.81}, module.__name__
        mods = {m for m, _ in _imports(tree)}
        assert module in (pier, member) or "actions_cli.mechanics.spectrum" in mods, module.__name__


# --------------------------------------------------------------------------- deterministic SVG

T = np.linspace(0.0, 0.1, 51)
REACTION = 2e4 * np.sin(np.pi * T / 0.1)
INPUTS = [
    (
        impact.impact_action_diagram,
        impact.ActionDiagramData(V=2.0, T=0.28, Tm=0.5, M=100.0, design=(0.02, 25.0), hard=(0.089, 44.9)),
    ),
    (
        impact.time_history_figure,
        impact.TimeHistoryData(
            t=T,
            contact_force=1.2 * REACTION,
            reaction_force=REACTION,
            displacement=REACTION / 1e6,
            peak_reaction=(0.05, 2e4),
            peak_contact=(0.05, 2.4e4),
        ),
    ),
    (
        pier.pier_action_diagram,
        pier.PierDiagramData(
            V=5.0,
            T=0.05,
            Tm=0.3,
            M=2e4,
            K=3e8,
            hard=1.3e7,
            generalised=2.1e6,
            en_annex_c=1.9e6,
            th_reaction=1.7e6,
            governing="generalised",
        ),
    ),
    (
        pier.design_chart,
        pier.DesignChartData(
            masses=np.array([1.5e3, 1e4]),
            speeds=np.array([5.0, 10.0, 15.0]),
            forces=np.array([[1e5, 2e5, 3e5], [4e5, 8e5, 1.2e6]]),
            case_mass=1e4,
            case_point=(10.0, 8e5),
            code_loads=[("code load", 5e5)],
            covered=[(6.25, 5e5)],
        ),
    ),
]


def _sweep_data():
    from actions_cli.commands.impact.sweep import SweepData

    grid = np.array([[1e3, 1.5e3, 1.2e3], [8e2, 1e3, 9e2]])
    return SweepData(
        m=10.0, M=100.0, v0=10.0, V=1.8, zeta=0.005, T=np.array([0.05, 0.2, 0.8]), Tm=np.array([0.1, 0.3]),
        k=np.array([4e4, 4.4e3]), reaction=grid, contact=1.1 * grid, displacement=grid / 1e5, time_of_peak=grid / 1e4,
        generalised_force=1.2 * grid, generalised_displacement=1.2 * grid / 1e5,
    )  # fmt: skip


@pytest.mark.usefixtures("drawn_afresh")
@pytest.mark.parametrize("i", range(len(INPUTS) + len(FIGURES[sweep])))
def test_two_renders_give_identical_bytes_without_a_date(i):
    if i < len(INPUTS):
        draw, data = INPUTS[i]
    else:
        draw, data = getattr(sweep, list(FIGURES[sweep])[i - len(INPUTS)]), _sweep_data()
    first, second = draw(data), draw(data)
    assert first.startswith("<?xml") and first.encode() == second.encode()
    assert "<dc:date>" not in first and "actions-cli" in first  # no date metadata; creator named


def test_the_soft_cap_drawn_is_2_pi_v_over_tm():
    # V = 2 m/s, Tm = 0.5 s: 2π × 2 / 0.5 = 25.13 m/s² (legend to 3 figures)
    svg = impact.impact_action_diagram(INPUTS[0][1])
    assert "= 25.1 m/s²" in svg and "radial line for" in svg


def test_typed_inputs_are_immutable():
    data = INPUTS[0][1]
    with pytest.raises(dataclasses.FrozenInstanceError):
        data.V = 3.0  # type: ignore[misc]


def test_the_pier_diagram_and_the_sweep_use_the_axis_guard():
    # a stiffness of 1e-300 N/m puts the forces at displacements beyond the float range
    far = dataclasses.replace(INPUTS[2][1], K=1e-300)
    with (
        pytest.raises(style.FigureRangeError, match="horizontal axis would run from 0 to inf"),
        np.errstate(all="ignore"),
    ):
        pier.pier_action_diagram(far)  # (the curves drawn before the limits overflow to inf)
    wide = dataclasses.replace(
        _sweep_data(), displacement=np.full((2, 3), 1e308), generalised_displacement=np.full((2, 3), 1e308)
    )
    with pytest.raises(style.FigureRangeError, match="horizontal axis"), np.errstate(all="ignore"):
        sweep.action_diagram(wide)


def _mathtext_figure() -> str:
    """A figure with tick labels, a legend and mathtext (log-axis labels and a label)."""
    with style.styled():
        fig = style.new_figure()
        ax = fig.add_subplot()
        ax.loglog([0.01, 1.0], [1.0, 100.0], label=r"$T_m$ line")
        ax.set_xlabel(r"period $T$ (s)")
        ax.legend()
        return style.to_svg(fig)


def test_shared_text_metrics_draw_the_same_svg(monkeypatch):
    """The drawing renderer taking the measuring renderer's text metrics and mathtext parses
    (layout.shared_text_metrics) changes no byte of a figure, and the hook is restored."""
    import contextlib

    import matplotlib.text

    from actions_cli.report.figures import layout

    original = matplotlib.text._get_text_metrics_function
    shared = [_mathtext_figure(), _mathtext_figure()]
    assert matplotlib.text._get_text_metrics_function is original
    monkeypatch.setattr(layout, "shared_text_metrics", contextlib.nullcontext)
    alone = [_mathtext_figure(), _mathtext_figure()]
    assert shared == alone and shared[0] == shared[1]
