"""The same case in US customary units gives the same SI answer."""

from __future__ import annotations


import pytest
from hypothesis import HealthCheck, given, settings
from conftest import json_of
from hypothesis import strategies as st

LB = 0.45359237  # kg
FT = 0.3048  # m
MPH = 0.44704  # m/s
LBF_PER_FT = 4.4482216152605 / 0.3048  # N/m


def _case(m, v, k, M, T, h=None):
    speed = f"drop_height: {h}" if h else f"velocity: {v}"
    return (
        f"command: impact\ncases:\n  - name: c\n    projectile: {{mass: {m}, {speed}, restitution: 0.3,"
        f" stiffness: {k}}}\n    target: {{mass: {M}, period: {T}}}\n"
    )


@pytest.mark.slow
@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(m=st.floats(1, 1000), v=st.floats(1, 40), k=st.floats(1e3, 1e7), M=st.floats(10, 1e5), T=st.floats(0.02, 3))
def test_customary_units_give_the_same_si_answer(tmp_path, m, v, k, M, T):
    si = tmp_path / "si.yaml"
    us = tmp_path / "us.yaml"
    si.write_text(_case(f"{m!r} kg", f"{v!r} m/s", f"{k!r} N/m", f"{M!r} kg", f"{T!r} s"))
    us.write_text(
        _case(f"{m / LB!r} lb", f"{v / MPH!r} mph", f"{k / LBF_PER_FT!r} lbf/ft", f"{M / LB!r} lb", f"{T * 1000!r} ms")
    )
    a, b = json_of("impact", si)["results"], json_of("impact", us)["results"]
    assert a.keys() == b.keys()
    for key in a:
        if isinstance(a[key], str):  # a text result (the governing model)
            assert a[key] == b[key], key
            continue
        assert a[key]["unit"] == b[key]["unit"]
        # 1e-9 for closed forms; a time history with many impacts (a heavy projectile chattering
        # on a light target) amplifies input round-off, so its values agree to 1e-6
        rel = 1e-6 if key.startswith("th_") or key in ("reaction_force", "displacement", "acceleration") else 1e-9
        assert b[key]["value"] == pytest.approx(a[key]["value"], rel=rel), key


def test_drop_height_in_feet(tmp_path):
    si = tmp_path / "si.yaml"
    us = tmp_path / "us.yaml"
    si.write_text(_case("10 kg", None, "25 kN/m", "100 kg", "0.28 s", h="3.048 m"))
    us.write_text(_case("22.0462262185 lb", None, "1713.0 lbf/ft", "220.462262185 lb", "0.28 s", h="10 ft"))
    a, b = json_of("impact", si)["results"], json_of("impact", us)["results"]
    assert b["impact_velocity"]["value"] == pytest.approx(a["impact_velocity"]["value"], rel=1e-9)
    assert b["reaction_force"]["value"] == pytest.approx(a["reaction_force"]["value"], rel=1e-3)
