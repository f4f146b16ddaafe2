"""The figure cache: a figure drawn before from the same data by the same code is read back, byte
for byte what drawing it again gives; anything that cannot be keyed exactly is drawn every time."""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import pytest
from conftest import EXAMPLES

from actions_cli.report.figures import cache as fc

CALLS: list[object] = []


@dataclass(frozen=True, eq=False)
class Data:
    x: float
    curve: np.ndarray
    label: str = "a"


@fc.kept
def drawing(data: Data) -> str:
    """A stand-in figure function: its text names its data, and each call is counted."""
    CALLS.append(data)
    return f"<svg>{data.x!r} {data.curve.tolist()!r} {data.label}</svg>"


@fc.kept
def warning_drawing(data: Data, category: str) -> str:
    CALLS.append(data)
    warnings.warn(
        "overflow in the curve",
        {"RuntimeWarning": RuntimeWarning, "DeprecationWarning": DeprecationWarning}[category],
        stacklevel=1,
    )
    return "<svg>w</svg>"


@fc.kept
def failing_drawing(data: Data) -> str:
    CALLS.append(data)
    warnings.warn("overflow in the curve", RuntimeWarning, stacklevel=1)
    raise ValueError("the axis limits are not finite")


@pytest.fixture
def cache_home(tmp_path, monkeypatch):
    """A fresh user cache, the figure cache on, the call count reset."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.delenv(fc.SWITCH, raising=False)
    CALLS.clear()
    return tmp_path / "cache" / "actions-cli" / "figures"


def _key(value) -> bytes:
    out: list[bytes] = []
    fc.encode(value, out)
    return b"".join(out)


def test_the_key_tells_apart_what_drawing_could_tell_apart():
    distinct = [
        0.0,
        -0.0,
        1.0,
        1,
        True,
        np.float64(1.0),
        np.float32(1.0),
        "1.0",
        None,
        (1.0, 2.0),
        [1.0, 2.0],
        np.array([1.0, 2.0]),
        np.array([[1.0, 2.0]]),
        np.array([1.0, 2.0], dtype=np.float32),
        np.nextafter(1.0, 2.0),
        float("nan"),
        Data(1.0, np.zeros(2)),
        Data(1.0, np.zeros(2), "b"),
    ]
    keys = [_key(v) for v in distinct]
    assert len(set(keys)) == len(keys)
    assert _key({"a": 1.0, "b": 2.0}) == _key({"b": 2.0, "a": 1.0})  # a mapping's order is not data
    assert _key(Data(1.0, np.arange(3.0))) == _key(Data(1.0, np.arange(3.0)))


@pytest.mark.parametrize("value", [lambda: 1, object(), np.array([object()]), {1, 2}, b"bytes"])
def test_data_that_cannot_be_keyed_exactly_is_refused(value):
    with pytest.raises(fc._NotKeyable):
        fc.encode(value, [])


def test_a_figure_is_drawn_once_and_read_back_byte_for_byte(cache_home):
    data = Data(2.5, np.linspace(0.0, 1.0, 5))
    first = drawing(data)
    second = drawing(Data(2.5, np.linspace(0.0, 1.0, 5)))
    assert first == second and len(CALLS) == 1
    assert len(list(cache_home.glob("*.svg"))) == 1
    drawing(Data(np.nextafter(2.5, 3.0), np.linspace(0.0, 1.0, 5)))  # one ulp: another figure
    drawing(Data(2.5, np.linspace(0.0, 1.0, 5), "b"))
    assert len(CALLS) == 3 and len(list(cache_home.glob("*.svg"))) == 3


def test_another_tool_code_or_environment_draws_again(cache_home, monkeypatch):
    data = Data(1.0, np.ones(3))
    drawing(data)
    monkeypatch.setattr(fc, "_code", lambda: "edited")
    drawing(data)
    monkeypatch.setattr(fc, "_environment", lambda: "another matplotlib")
    drawing(data)
    assert len(CALLS) == 3


def test_matplotlib_settings_changed_in_the_process_draw_again(cache_home):
    import matplotlib

    data = Data(1.0, np.ones(3))
    drawing(data)
    with matplotlib.rc_context({"lines.linewidth": 3.0}):  # as a notebook might set it
        drawing(data)
        drawing(data)
    drawing(data)  # the settings as read again: the first drawing's
    assert len(CALLS) == 2


def test_an_entry_that_does_not_match_its_checksum_is_drawn_again(cache_home):
    data = Data(1.0, np.ones(3))
    text = drawing(data)
    (entry,) = cache_home.glob("*.svg")
    entry.write_bytes(entry.read_bytes().replace(b"1.0", b"9.0"))  # a changed number, same length
    assert drawing(data) == text and len(CALLS) == 2
    assert entry.read_bytes().endswith(text.encode())  # kept again, right


def test_a_figure_that_warned_warns_again_and_is_not_kept(cache_home):
    data = Data(1.0, np.ones(3))
    for _ in range(2):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            warning_drawing(data, "RuntimeWarning")
        assert [str(w.message) for w in caught] == ["overflow in the curve"]
    assert len(CALLS) == 2 and not list(cache_home.glob("*.svg"))
    with warnings.catch_warnings(record=True):  # a library's notice says nothing of the figure
        warnings.simplefilter("always")
        warning_drawing(data, "DeprecationWarning")
        warning_drawing(data, "DeprecationWarning")
    assert len(CALLS) == 3


def test_a_figure_that_fails_passes_on_its_warnings_and_is_not_kept(cache_home):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with pytest.raises(ValueError, match="not finite"):
            failing_drawing(Data(1.0, np.ones(3)))
    assert [str(w.message) for w in caught] == ["overflow in the curve"]
    assert not cache_home.exists()


def test_the_switch_turns_the_cache_off(cache_home, monkeypatch):
    monkeypatch.setenv(fc.SWITCH, "off")
    data = Data(1.0, np.ones(3))
    drawing(data)
    drawing(data)
    assert len(CALLS) == 2 and not cache_home.exists()


def test_a_cache_that_cannot_be_written_only_costs_time(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder", encoding="utf-8")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    monkeypatch.delenv(fc.SWITCH, raising=False)
    CALLS.clear()
    data = Data(1.0, np.ones(3))
    assert drawing(data) == drawing(data) and len(CALLS) == 2


def test_pruning_removes_the_entries_used_longest_ago(tmp_path):
    import os

    for i in range(5):
        path = tmp_path / f"{i}.svg"
        path.write_bytes(b"x" * 100)
        os.utime(path, ns=(i * 10**9, i * 10**9))
    fc.prune(tmp_path, limit=250)
    assert sorted(p.name for p in tmp_path.glob("*.svg")) == ["3.svg", "4.svg"]


@pytest.mark.parametrize(
    ("command", "example"),
    [
        ("impact", "impact/section5-two-dof.yaml"),
        ("pier-collision", "pier-collision/car-park-column.yaml"),
        ("seismic", "seismic/melbourne-office.yaml"),
        ("spectrum", "spectrum/paper-section3-pulses.yaml"),
    ],
)
def test_reports_from_kept_figures_are_the_reports_drawn(cli, tmp_path, monkeypatch, command, example):
    """An example written with an empty cache (every figure drawn, and kept), then again with
    nothing drawn (matplotlib's layout made to fail): the same bytes, every file."""
    from actions_cli.report.figures import layout

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.delenv(fc.SWITCH, raising=False)
    trees = []
    for run in ("drawn", "read"):
        out = tmp_path / run
        assert cli(command, EXAMPLES / example, "-o", out, "--quiet").exit_code == 0
        trees.append({p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()})

        def not_drawn(fig):
            raise AssertionError("a figure was drawn, not read from the cache")

        monkeypatch.setattr(layout, "fit", not_drawn)
    assert trees[0] == trees[1]
    svgs = {name for name in trees[0] if name.endswith(".svg")}
    assert len(svgs) >= 2
    assert len(list((tmp_path / "cache" / "actions-cli" / "figures").glob("*.svg"))) == len(svgs)


def test_a_report_whose_figures_are_all_kept_imports_no_matplotlib(tmp_path):
    """The figure modules import matplotlib only to draw: a run that reads every figure from
    the cache (the second run below, in a new matplotlib configuration folder: the first run
    makes its font list) does not load it."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path / "cache"), "MPLCONFIGDIR": str(tmp_path / "mpl")}
    env.pop(fc.SWITCH, None)
    code = (
        "import sys\n"
        "from actions_cli.cli import main\n"
        f"sys.argv = ['actions', 'impact', {str(EXAMPLES / 'impact' / 'section4-hard-projectile.yaml')!r}, "
        f"'-o', {str(tmp_path / 'out')!r}, '--quiet']\n"
        "try:\n    main()\nexcept SystemExit as exc:\n    assert not exc.code, exc.code\n"
        "print(sorted(m for m in ('matplotlib', 'pint') if m in sys.modules))\n"
    )
    runs = [subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True) for _ in range(2)]
    assert [r.returncode for r in runs] == [0, 0], runs[-1].stderr
    assert [r.stdout.strip() for r in runs] == ["['matplotlib', 'pint']", "[]"]


def test_font_lists_key_by_the_fonts_they_name_in_any_order(tmp_path):
    import json

    a = {"ttflist": [{"fname": "a.ttf", "name": "A"}, {"fname": "b.ttf", "name": "B"}], "afmlist": [], "version": 1}
    b = {**a, "ttflist": a["ttflist"][::-1]}  # as two processes that made the list at once write it
    c = {**a, "ttflist": [*a["ttflist"], {"fname": "c.ttf", "name": "C"}]}
    digests = []
    for name, fonts in (("a", a), ("b", b), ("c", c)):
        path = tmp_path / f"fontlist-{name}.json"
        path.write_text(json.dumps(fonts), encoding="utf-8")
        digests.append(fc._font_list_digest(path))
    assert digests[0] == digests[1] != digests[2]


def test_runs_from_other_folders_share_their_figures_and_a_matplotlibrc_there_does_not(
    cache_home, monkeypatch, tmp_path
):
    data = Data(1.0, np.ones(3))
    for name in ("a", "b"):
        (tmp_path / name).mkdir()
        monkeypatch.chdir(tmp_path / name)
        fc._environment.cache_clear()
        drawing(data)
    assert len(CALLS) == 1
    (tmp_path / "b" / "matplotlibrc").write_text("lines.linewidth: 3\n", encoding="utf-8")
    fc._environment.cache_clear()
    drawing(data)
    assert len(CALLS) == 2
    fc._environment.cache_clear()
