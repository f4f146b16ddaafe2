"""Built-in code collision loads and design-vehicle presets (actions_cli.provisions.code_loads,
.vehicles, .aashto_lrfd, .as5100_2). Expected numbers from the codes cited or hand conversion."""

from __future__ import annotations

import pytest

from actions_cli.errors import ProvisionLookupError
from actions_cli.provisions import aashto_lrfd, as5100_2, en1991_1_7
from actions_cli.provisions.code_loads import CodeLoad, code_load, code_load_ids
from actions_cli.provisions.vehicles import Vehicle, vehicle_preset, vehicle_preset_ids

IDS = [
    "aashto-lrfd-3.6.5",
    "aashto-lrfd-3.6.5-2007",
    "en1991-1-7-table-4.1:motorway",
    "en1991-1-7-table-4.1:country",
    "en1991-1-7-table-4.1:urban",
    "en1991-1-7-table-4.1:courtyard-cars",
    "en1991-1-7-table-4.1:courtyard-lorries",
    "en1991-1-7-table-4.1:motorway:fdy",
    "en1991-1-7-table-4.1:country:fdy",
    "en1991-1-7-table-4.1:urban:fdy",
    "en1991-1-7-table-4.1:courtyard-cars:fdy",
    "en1991-1-7-table-4.1:courtyard-lorries:fdy",
    "as5100.2-2004",
]


def test_code_load_ids_exact():
    assert code_load_ids() == IDS


def test_aashto_600_kip():
    # 600 kip × 4448.2216152605 N = 2 668 932.97 N = 2668.9 kN; 5 ft = 1.524 m
    load = code_load("aashto-lrfd-3.6.5")
    assert isinstance(load, CodeLoad)
    assert load.force == pytest.approx(2_668_932.97, abs=0.01)
    assert load.force / 1e3 == pytest.approx(2668.9, abs=0.05)
    assert load.height == pytest.approx(1.524)
    assert load.confidence == "High" and load.height_confidence == "Medium"
    assert "3.6.5" in load.reference


def test_aashto_2007_400_kip():
    # 400 kip = 1 779 288.65 N; 4 ft = 1.2192 m
    load = code_load("aashto-lrfd-3.6.5-2007")
    assert load.force == pytest.approx(1_779_288.65, abs=0.01)
    assert load.height == pytest.approx(1.2192)
    assert load.confidence == "High"


def test_en_table_4_1_loads_use_fdx():
    expected = {
        "motorway": (1000e3, 500e3),
        "country": (750e3, 375e3),
        "urban": (500e3, 250e3),
        "courtyard-cars": (50e3, 25e3),
        "courtyard-lorries": (150e3, 75e3),
    }
    for key, (fdx, fdy) in expected.items():
        load = code_load(f"en1991-1-7-table-4.1:{key}")
        assert load.force == fdx
        assert load.perpendicular_force == fdy
        assert f"{fdy / 1e3:g} kN" in load.note
        assert load.confidence == "Medium"
        assert "Table 4.1" in load.reference


def test_en_table_4_1_heights():
    # cars at 0.5 m; lorries within 0.5–1.5 m (range carried with the load)
    cars = code_load("en1991-1-7-table-4.1:courtyard-cars")
    assert cars.height == 0.5 and cars.height_range is None
    for key in ("motorway", "country", "urban", "courtyard-lorries"):
        load = code_load(f"en1991-1-7-table-4.1:{key}")
        assert load.height_range == (0.5, 1.5)
        assert load.height is None  # no single height verified: the range is carried


def test_as5100_2004():
    load = code_load("as5100.2-2004")
    assert load.force == 2000e3
    assert load.height is None  # not verified: the user must state it
    assert load.confidence == "Medium"
    assert "10.2" in load.reference
    assert as5100_2.COLLISION_HEIGHT is None


def test_unknown_code_load_lists_valid_ids():
    with pytest.raises(ProvisionLookupError) as exc:
        code_load("as5100.2-2017")
    for i in IDS:
        assert i in str(exc.value)


def test_aashto_unit_conversions():
    assert aashto_lrfd.KIP == 4448.2216152605
    assert aashto_lrfd.FOOT == 0.3048


VEHICLE_IDS = [
    "en1991-1-7:motorway-lorry",
    "en1991-1-7:urban-lorry",
    "en1991-1-7:courtyard-car",
    "en1991-1-7:parking-car",
    "aashto:test-vehicle",
]


def test_vehicle_ids():
    assert vehicle_preset_ids() == VEHICLE_IDS


def test_en_vehicle_presets():
    # Table C.1 masses and speeds; k = 300 kN/m (Annex C) for all four
    expected = {
        "motorway-lorry": (30_000, 90),
        "urban-lorry": (30_000, 50),
        "courtyard-car": (1500, 20),
        "parking-car": (1500, 10),
    }
    for key, (m, kmh) in expected.items():
        v = vehicle_preset(f"en1991-1-7:{key}")
        assert isinstance(v, Vehicle)
        assert v.mass == m
        assert v.speed == pytest.approx(kmh / 3.6)
        assert v.stiffness == 300e3
        assert v.deceleration == 3.0
        assert "Table C.1" in v.reference


def test_courtyard_car_preset_gives_worked_force():
    # 1500 kg at 20 km/h, 300 kN/m → (20/3.6)·√(300e3·1500) = 117.9 kN (Annex C, Eq. (C.1))
    v = vehicle_preset("en1991-1-7:courtyard-car")
    assert en1991_1_7.annex_c_force(v.speed, v.stiffness, v.mass) / 1e3 == pytest.approx(117.9, abs=0.05)


def test_aashto_test_vehicle():
    # 80 000 lb × 0.45359237 = 36 287.39 kg; 50 mph × 1609.344/3600 = 22.352 m/s
    v = vehicle_preset("aashto:test-vehicle")
    assert v.mass == pytest.approx(36_287.39, abs=0.01)
    assert v.speed == pytest.approx(22.352, abs=1e-9)
    assert v.stiffness is None  # not published with Art. 3.6.5: the user must state it


def test_unknown_vehicle_lists_valid_ids():
    with pytest.raises(ProvisionLookupError) as exc:
        vehicle_preset("en1991-1-7:bus")
    for i in VEHICLE_IDS:
        assert i in str(exc.value)
