"""The vehicle types of issue 16 (thesis 9.2, point 1): the packaged vehicle presets and their
coefficient sets.

Every preset loads, stands in static equilibrium, admits the tested RK4 step at 60-100 km/h and
drives a short windy run; the derived coefficient sets are what their derivation
(docs/assumptions.md, "Vehicle types") gives from thesis Tables 4.1 and 6.4; the static
overturning wind speeds by hand are in a plausible order; a vehicle file names its own sets,
which a config's explicit keys override, and the shipped configs keep their hash.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import yaml

from crosswind_cli import Case
from crosswind_cli.config.presets import (
    COEFFICIENT_PRESETS,
    VEHICLE_PRESETS,
    _parse_yaml,
    _preset_text,
    load_coefficient_source,
    load_vehicle_aerodynamics,
    load_vehicle_source,
)
from crosswind_cli.errors import ConfigError
from tests.conftest import CONFIGS, STUDIES

TYPES = ("car", "coach", "empty_box_lorry", "two_axle_lorry", "van")
DERIVED = ("car", "coach", "van")  # the types whose coefficient sets are derived from the lorry's

# --------------------------------------------------------------------------------------
# The derivation of the types' coefficient sets (docs/assumptions.md, "Vehicle types")
# --------------------------------------------------------------------------------------

LORRY_LENGTH = 13.45          # m, L_v of thesis Table 4.2
LORRY_WIDTH = 0.114 * 25      # m, thesis 3.2: the model's width 0.114 m at 1:25
LORRY_HEIGHT = 0.156 * 25     # m, thesis 3.2: the model's height 0.156 m at 1:25
LORRY_AREA = 10.50            # m^2, A_f of Table 4.2
NAMES = ("S", "L", "P", "Y", "R")
YAWS = (0.0, 30.0, 60.0, 90.0)  # deg, the yaws of the thesis's CFD (3.4.5.2)


def cubic(c, a):
    return c[0] + c[1] * a + c[2] * a ** 2 + c[3] * a ** 3


def lorry_arm(table, a):
    """Height [m] of the lorry's side-force centre of pressure above its cg, -C_R L_v / C_S
    (both with C(0) removed, as the kernel applies them)."""
    s = cubic(table["S"], a) - table["S"][0]
    r = cubic(table["R"], a) - table["R"][0]
    return -r * LORRY_LENGTH / s


def derive(table, length, width, height, cg_height, ground=None):
    """A type's set from the lorry's ``table`` (Table 4.1, or Table 6.4 with ``ground`` = Table
    4.1), on A_f = width x height and L_v = length [m]; ``cg_height`` is the body's cg above the
    road [m]."""
    k_s = LORRY_AREA / (LORRY_LENGTH * LORRY_HEIGHT) * length / width     # side / frontal area
    k_l = LORRY_AREA / (LORRY_LENGTH * LORRY_WIDTH) * length / height     # plan / frontal area
    out = {"S": [k_s * c for c in table["S"]], "Y": [k_s * c for c in table["Y"]],
           "L": [k_l * c for c in table["L"]], "P": [k_l * c for c in table["P"]]}
    lever = 0.5 * height - cg_height  # the centre of pressure at mid-height of the side, above the cg
    s0 = [0.0] + [k_s * c for c in table["S"][1:]]
    if ground is None:
        out["R"] = [-lever / length * c for c in s0]
    else:  # on the deck the centre of pressure rises as the lorry's does, in proportion to the height
        r = [0.0] + [-(lever + (lorry_arm(table, a) - lorry_arm(ground, a)) * height / LORRY_HEIGHT) / length
                     * cubic(s0, a) for a in YAWS[1:]]
        out["R"] = list(np.polyfit(np.array(YAWS), np.array(r), 3)[::-1])
    return out, k_s, k_l


def _file(folder: str, name: str) -> dict:
    return _parse_yaml(_preset_text(folder, name), name)


def _case(vehicle: str, **extra) -> Case:
    return Case.from_dict({"vehicle": {"source": vehicle}, **extra})


# --------------------------------------------------------------------------------------
# The presets
# --------------------------------------------------------------------------------------


def test_the_five_types_are_packaged_and_the_coefficient_presets_found():
    assert VEHICLE_PRESETS == TYPES
    assert COEFFICIENT_PRESETS[:2] == ("ground", "deck")  # the thesis's sets first
    for name in DERIVED:
        assert f"{name}_ground" in COEFFICIENT_PRESETS and f"{name}_deck" in COEFFICIENT_PRESETS
    # data/aero also holds other kinds of data: they are not coefficient sets
    assert "deck_influence" not in COEFFICIENT_PRESETS and "tower_cfd" not in COEFFICIENT_PRESETS


@pytest.mark.parametrize("name", TYPES)
def test_every_vehicle_preset_loads_with_its_own_sets(name):
    data = _file("vehicles", name)
    assert data["name"] == name and data["source"]
    config = _case(name).config
    given = {k: float(v) for k, v in data["parameters"].items()}  # (PyYAML reads 399.0e3 as text)
    dumped = config.vehicle.parameters.model_dump()
    assert {k: given[k] for k in dumped} == dumped  # (keys at their defaults are not dumped)
    for key in set(given) - set(dumped):
        assert getattr(config.vehicle.parameters, key) == given[key], key
    optional = {"rear_tyre_cornering_stiffness", "rear_tyre_friction_coefficient"}  # (absent: the front tyres')
    assert set(data["parameters"]) - optional == set(type(config.vehicle.parameters).model_fields) - optional
    own = data["aerodynamics"]
    assert config.aerodynamics.vehicle.name == own["vehicle"]
    assert config.aerodynamics.vehicle_on_deck.name == own["vehicle_on_deck"]
    for key in ("vehicle", "vehicle_on_deck"):
        assert getattr(config.aerodynamics, key).source


def test_the_lorrys_are_the_thesis_sets_and_the_empty_lorry_is_the_lorry_less_its_payload():
    assert load_vehicle_aerodynamics("two_axle_lorry") == {"vehicle": "ground", "vehicle_on_deck": "deck"}
    assert load_vehicle_aerodynamics("empty_box_lorry") == {"vehicle": "ground", "vehicle_on_deck": "deck"}
    laden, empty = ({k: float(v) for k, v in load_vehicle_source(n).items()} for n in ("two_axle_lorry", "empty_box_lorry"))
    assert laden["body_mass"] - empty["body_mass"] == pytest.approx(3000.0)  # the 7.5 t box lorry's payload
    ratio = empty["body_mass"] / laden["body_mass"]
    for key in ("pitch_inertia", "roll_inertia", "yaw_inertia", "roll_yaw_product_inertia"):
        assert empty[key] == pytest.approx(laden[key] * ratio, rel=1e-4)  # same radii of gyration
    changed = {"body_mass", "pitch_inertia", "roll_inertia", "yaw_inertia", "roll_yaw_product_inertia"}
    assert {k: v for k, v in empty.items() if k not in changed} == {k: v for k, v in laden.items() if k not in changed}


def test_the_coachs_running_gear_is_table_4_2_scaled_by_its_mass():
    lorry, coach = ({k: float(v) for k, v in load_vehicle_source(n).items()} for n in ("two_axle_lorry", "coach"))
    total = 22633 * 0.45359237  # kg, "Weight= 22633 lbs." (McHenry, after its Reference 23)
    s = total / 7500.0
    for key in ("front_wheel_mass", "rear_wheel_mass", "suspension_vertical_stiffness",
                "suspension_lateral_stiffness", "suspension_vertical_damping", "suspension_lateral_damping",
                "tyre_vertical_stiffness", "tyre_vertical_damping", "body_mass"):
        assert coach[key] == pytest.approx(lorry[key] * s, rel=2e-4), key
    mass = coach["body_mass"] + 2 * coach["front_wheel_mass"] + 2 * coach["rear_wheel_mass"]
    assert mass == pytest.approx(total, rel=1e-4)


def test_the_coachs_tyres_are_the_bus_tyre_at_their_static_loads():
    """Part 14: Pacejka's example truck tyre 315/80 R22.5 (PAC2002; PKY1 -10.289, PKY2 3.3343,
    FNOMIN 35000 N) at each tyre's static load, single in front and twin at the rear."""
    coach = {k: float(v) for k, v in load_vehicle_source("coach").items()}
    l1, l2 = coach["cg_to_front_axle"], coach["cg_to_rear_axle"]
    g = 9.81

    def k_y(fz):
        return 10.289 * 35000.0 * math.sin(2.0 * math.atan(fz / (3.3343 * 35000.0)))

    front = (coach["body_mass"] * l2 / (l1 + l2) / 2 + coach["front_wheel_mass"]) * g
    rear = (coach["body_mass"] * l1 / (l1 + l2) / 2 + coach["rear_wheel_mass"]) * g
    assert coach["front_tyres"] == 1 and coach["rear_tyres"] == 2
    assert coach["tyre_cornering_stiffness"] == pytest.approx(k_y(front), rel=1e-4)
    assert coach["rear_tyre_cornering_stiffness"] == pytest.approx(k_y(rear / 2), rel=1e-4)


@pytest.mark.parametrize("name", DERIVED)
@pytest.mark.parametrize("kind", ("ground", "deck"))
def test_the_derived_sets_are_their_derivation(name, kind):
    """The shipped set is what the stated rule gives from the thesis's table and the vehicle
    file's dimensions (a changed input or rule shows here, not in a result)."""
    data = _file("aero", f"{name}_{kind}")
    assert data["source"].startswith(f"derived from thesis Table {'4.1' if kind == 'ground' else '6.4'}")
    how = data["derivation"]
    vp = load_vehicle_source(name)
    assert how["length"] == vp["reference_length"]
    assert how["width"] * how["height"] == pytest.approx(vp["reference_area"], rel=1e-4)
    assert how["cg_height"] == pytest.approx(vp["tyre_radius"] + vp["cg_to_suspension_height"], abs=1e-9)
    ground = load_coefficient_source("ground")["coefficients"]
    table = load_coefficient_source(how["from"])["coefficients"]
    want, k_s, k_l = derive(table, how["length"], how["width"], how["height"], how["cg_height"],
                            None if kind == "ground" else ground)
    assert how["side_factor"] == pytest.approx(k_s, abs=1e-6) and how["plan_factor"] == pytest.approx(k_l, abs=1e-6)
    for n in NAMES:
        assert data["coefficients"][n] == pytest.approx(want[n], rel=1e-5, abs=1e-12), n
    assert "derivation" not in load_coefficient_source(f"{name}_{kind}")  # a record, not a field of the set


def test_the_side_force_per_side_area_is_the_lorrys():
    """The rule's one physical statement: at 90 deg each derived type has the lorry's side force
    per unit area of its side rectangle (length x height), about 1.0, the bluff-body value."""
    lorry = load_coefficient_source("ground")["coefficients"]["S"]
    per_side = (cubic(lorry, 90) - lorry[0]) * LORRY_AREA / (LORRY_LENGTH * LORRY_HEIGHT)
    assert per_side == pytest.approx(1.0, abs=0.01)
    for name in DERIVED:
        how = _file("aero", f"{name}_ground")["derivation"]
        s = load_coefficient_source(f"{name}_ground")["coefficients"]["S"]
        area = how["width"] * how["height"]
        assert (cubic(s, 90) - s[0]) * area / (how["length"] * how["height"]) == pytest.approx(per_side, rel=1e-5)


# --------------------------------------------------------------------------------------
# Physics: equilibrium, the time step, a short run, the static overturning wind speed
# --------------------------------------------------------------------------------------


SMOOTH_WINDY = {"road": {"kind": "smooth"}, "wind": {"mean_speed": 10.0, "gust": None},
                "assessment": {"window": "all"}, "driver": {"enabled": True},
                "simulation": {"duration": 5.0, "time_step": 0.001}}


@pytest.mark.parametrize("name", TYPES)
@pytest.mark.parametrize("speed", ("60 km/h", "100 km/h"))
def test_static_equilibrium_and_the_rk4_limit(name, speed):
    from crosswind_cli.vehicle import layout as L
    from crosswind_cli.vehicle.simulate import prepare
    from crosswind_cli.vehicle.stability import stable_time_step

    case = Case.from_dict({**SMOOTH_WINDY, "vehicle": {"source": name, "speed": speed}})
    p, _road_z, _geom, wind, s0 = prepare(case.config, seed=1)  # raises without a static equilibrium
    vp = case.config.vehicle.parameters
    height = s0[L.S_Z]
    assert 0.0 < height < vp.tyre_radius + vp.cg_to_suspension_height  # the cg sinks onto its springs
    assert abs(s0[L.S_ROLL]) < 1e-6  # a symmetric vehicle stands level in still air
    assert stable_time_step(p, wind) > 0.001  # the tested step is stable with margin (limit > step)


@pytest.mark.parametrize("name", TYPES)
def test_a_short_windy_run_on_the_ground_completes(name):
    """5 s in a steady 10 m/s crosswind on a smooth road with the thesis's driver, at 60 km/h.
    (At 80-100 km/h that driver, calibrated on the 8 m wheelbase lorry, does not hold the car,
    the van or the coach in its lane: docs/assumptions.md, "Vehicle types".)"""
    result = Case.from_dict({**SMOOTH_WINDY, "vehicle": {"source": name, "speed": "60 km/h"}}).simulate()
    assert result.status == "ok"
    assert np.all(np.isfinite(result.vehicle.history["body_Y"]))


def static_overturning_wind_speed(name: str, air_density: float = 1.225) -> float:
    """Wind speed [m/s] at which the wind at 90 deg yaw (the vehicle at rest) tips the vehicle
    about its leeward wheels, by hand: the aerodynamic moment about the leeward contact line,
    0.5 rho U^2 A_f (C_S h + abs(C_R) L_v + C_L b), against the weight's m g b (m the total
    mass, h the body's cg above the road, b the half track; body roll and tyre deflection
    neglected)."""
    vp = {k: float(v) for k, v in load_vehicle_source(name).items()}
    c = load_coefficient_source(load_vehicle_aerodynamics(name)["vehicle"])["coefficients"]
    side = cubic(c["S"], 90) - c["S"][0]
    roll = cubic(c["R"], 90) - c["R"][0]
    lift = cubic(c["L"], 90)
    mass = vp["body_mass"] + 2 * vp["front_wheel_mass"] + 2 * vp["rear_wheel_mass"]
    h = vp["tyre_radius"] + vp["cg_to_suspension_height"]
    b = vp["half_track"]
    arm = side * h + abs(roll) * vp["reference_length"] + lift * b  # [m], per unit 0.5 rho U^2 A_f
    return math.sqrt(mass * 9.81 * b / (0.5 * air_density * vp["reference_area"] * arm))


def test_static_overturning_wind_speeds_are_in_a_plausible_order():
    """The light, low car and the heavy coach need the strongest wind; the tall, light van less;
    the high-sided lorry less again, and the empty lorry least (the same wind load, 60 % of the
    weight: sqrt(0.6) of the laden lorry's speed). The order follows from mass, track, height and
    side area; the values are not the simulation's (which adds roll, lift and the 0.9 LTR
    threshold)."""
    u = {name: static_overturning_wind_speed(name) for name in TYPES}
    assert min(u["car"], u["coach"]) > u["van"] > u["two_axle_lorry"] > u["empty_box_lorry"]
    assert u["empty_box_lorry"] / u["two_axle_lorry"] == pytest.approx(math.sqrt(4500 / 7500), rel=1e-9)
    assert 25.0 < u["empty_box_lorry"] and u["car"] < 70.0  # m/s: gale to hurricane force, not absurd


# --------------------------------------------------------------------------------------
# A vehicle file's own coefficient sets, and what a config says
# --------------------------------------------------------------------------------------


def test_a_configs_keys_win_over_the_vehicles_sets_key_by_key():
    case = _case("car", aerodynamics={"vehicle": "ground"})
    assert case.config.aerodynamics.vehicle.name == "ground"
    assert case.config.aerodynamics.vehicle_on_deck.name == "car_deck"  # not given: the car's own
    both = _case("van", aerodynamics={"vehicle": "deck", "vehicle_on_deck": "ground"}).config.aerodynamics
    assert (both.vehicle.name, both.vehicle_on_deck.name) == ("deck", "ground")
    # a derived case follows its vehicle: the sets come with the source, unless the mapping names them
    coach = _case("car").with_values({"vehicle.source": "coach"})
    assert coach.config.aerodynamics.vehicle.name == "coach_ground"
    assert _case("car", aerodynamics={"vehicle": "ground"}).with_values(
        {"vehicle.source": "coach"}).config.aerodynamics.vehicle.name == "ground"
    # the resolved config holds the sets inline and loads again to itself
    again = Case.from_dict(yaml.safe_load(case.resolved_yaml))
    assert again.sha256 == case.sha256


def test_a_users_vehicle_file_names_its_own_sets_relative_to_itself(tmp_path):
    vehicles = tmp_path / "vehicles"
    vehicles.mkdir()
    (vehicles / "my_s.csv").write_text(
        "name,c0,c1,c2,c3\nS,0,0.1,0,0\nL,0,0,0,0\nP,0,0,0,0\nY,0,0,0,0\nR,0,-0.01,0,0\n", encoding="utf-8")
    (vehicles / "mine.yaml").write_text(yaml.safe_dump({
        "name": "mine", "source": "a test", "parameters": {"body_mass": 5000.0},
        "aerodynamics": {"vehicle": "my_s.csv", "vehicle_on_deck": "van_deck"}}), encoding="utf-8")
    (vehicles / "plain.yaml").write_text(yaml.safe_dump({"parameters": {"body_mass": 5000.0}}), encoding="utf-8")
    configs = tmp_path / "configs"
    configs.mkdir()
    case = Case.from_dict({"vehicle": {"source": "../vehicles/mine.yaml"}}, base_dir=configs)
    assert case.config.aerodynamics.vehicle.coefficients["S"] == [0.0, 0.1, 0.0, 0.0]  # found next to the vehicle
    assert case.config.aerodynamics.vehicle_on_deck.name == "van_deck"
    plain = Case.from_dict({"vehicle": {"source": "../vehicles/plain.yaml"}}, base_dir=configs).config
    assert (plain.aerodynamics.vehicle.name, plain.aerodynamics.vehicle_on_deck.name) == ("ground", "deck")
    path = configs / "c.yaml"
    path.write_text(yaml.safe_dump({"vehicle": {"source": "../vehicles/mine.yaml"},
                                    "aerodynamics": {"vehicle_on_deck": "deck"}}), encoding="utf-8")
    from_file = Case.from_file(path).config.aerodynamics
    assert from_file.vehicle.coefficients["S"] == [0.0, 0.1, 0.0, 0.0] and from_file.vehicle_on_deck.name == "deck"


def test_a_bad_aerodynamics_entry_of_a_vehicle_file_is_reported(tmp_path):
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump({"parameters": {}, "aerodynamics": {"wheels": "ground"}}),
                                       encoding="utf-8")
    with pytest.raises(ConfigError, match=r"vehicle\.source: .*bad\.yaml: 'aerodynamics' must be a mapping"):
        Case.from_dict({"vehicle": {"source": "bad.yaml"}}, base_dir=tmp_path)
    (tmp_path / "bad2.yaml").write_text(yaml.safe_dump({"parameters": {}, "aerodynamics": {"vehicle": 3}}),
                                        encoding="utf-8")
    with pytest.raises(ConfigError, match=r"aerodynamics\.vehicle: give a coefficient preset's name"):
        Case.from_dict({"vehicle": {"source": "bad2.yaml"}}, base_dir=tmp_path)
    # an unknown vehicle is reported under vehicle.source as before, a data file that is no set by name
    with pytest.raises(ConfigError, match=r"vehicle\.source: unknown vehicle preset 'bus'"):
        _case("bus")
    with pytest.raises(ConfigError, match=r"unknown coefficient preset 'deck_influence'; presets: ground, deck, car_deck"):
        _case("car", aerodynamics={"vehicle": "deck_influence"})


def _shipped_configs():
    out = [(p.name, yaml.safe_load(p.read_text(encoding="utf-8")), p.parent) for p in sorted(CONFIGS.glob("*.yaml"))]
    out += [(p.name, yaml.safe_load(p.read_text(encoding="utf-8"))["config"], p.parent)
            for p in sorted(STUDIES.glob("*.yaml"))]
    return out


@pytest.mark.parametrize("name,data,folder", _shipped_configs(), ids=[c[0] for c in _shipped_configs()])
def test_the_shipped_configs_keep_their_values_and_hash(name, data, folder):
    """A shipped config of the thesis lorry (all of them when this was written): the lorry's own
    sets are cw's old defaults, so the config validates to the same values, and the same hash,
    as with those written in."""
    vehicle = data.get("vehicle", {})
    if isinstance(vehicle, dict) and vehicle.get("source", "two_axle_lorry") != "two_axle_lorry":
        pytest.skip("another vehicle: its own sets are new, not cw's old defaults")
    case = Case.from_dict(data, base_dir=folder, where=name)
    explicit = json.loads(json.dumps(data))
    if isinstance(explicit.get("vehicle", {}), dict):
        aero = explicit.setdefault("aerodynamics", {})
        aero.setdefault("vehicle", "ground")
        aero.setdefault("vehicle_on_deck", "deck")
    old = Case.from_dict(explicit, base_dir=folder, where=name)
    assert case.config == old.config
    assert case.sha256 == old.sha256


def test_cw_vehicles_lists_the_five_types_with_their_sets_and_sources():
    from tests.cli.test_cli import invoke, ok

    listed = json.loads(ok(invoke(["vehicles", "--json"])).stdout)
    assert [v["name"] for v in listed] == list(TYPES)
    for v in listed:
        assert v["source"]
        own = _file("vehicles", v["name"])["aerodynamics"]
        for key in ("vehicle", "vehicle_on_deck"):
            entry = v["aerodynamics"][key]
            assert entry["set"] == own[key] and entry["default"] is False
            assert entry["source"] == load_coefficient_source(own[key])["source"]
    assert {v["name"]: round(v["total_mass"]) for v in listed} == {
        "car": 1093, "coach": 10266, "empty_box_lorry": 4500, "two_axle_lorry": 7500, "van": 1479}
    text = ok(invoke(["vehicles"])).stdout
    for name in (*TYPES, *COEFFICIENT_PRESETS):
        assert name in text
    text = ok(invoke(["vehicles", "--long"])).stdout  # the sources (part 15: off the default table's width)
    assert "thesis Table 4.1" in text and "derived from thesis Table 4.1 for the car" in text
