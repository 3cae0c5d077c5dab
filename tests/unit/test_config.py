"""Config models: strict base, defaults from the thesis, units, presets, file formats."""

from __future__ import annotations

import re

import pytest
from pydantic import ValidationError

from crosswind_cli.config.loading import (
    ConfigError,
    check_key_path,
    load_case,
    parse_override,
    resolved_yaml,
)
from crosswind_cli.config.models import CaseConfig, CoefficientSet, VehicleParameters
from crosswind_cli.config.schema import iter_fields, json_schema
from crosswind_cli.config.units import parse_speed


def test_unknown_key_rejected():
    with pytest.raises(ValidationError, match="Extra inputs"):
        CaseConfig.model_validate({"vehicle": {"sped": 3}})


def test_defaults_are_the_thesis_case():
    c = CaseConfig()
    vp = c.vehicle.parameters
    # thesis Table 4.2
    assert (vp.body_mass, vp.roll_inertia, vp.pitch_inertia, vp.yaw_inertia, vp.roll_yaw_product_inertia) == (
        4480.0, 1349.0, 5516.0, 1.0e5, 1000.0)
    assert vp.tyre_cornering_stiffness == pytest.approx(108.9e3)
    assert (vp.cg_to_front_axle, vp.cg_to_rear_axle, vp.half_track) == (3.0, 5.0, 1.1)
    # driver (0.2, 0.7, 0.25 s), thesis 4.7.3; Class B road
    assert (c.driver.lambda1, c.driver.lambda2, c.driver.reaction_time) == (0.2, 0.7, 0.25)
    assert c.road.roughness_class == "B"
    # gust on at 5.0 s, held 0.5 s (4.6.1)
    assert (c.wind.gust.start, c.wind.gust.duration) == (5.0, 0.5)


def test_preset_file_matches_model_defaults():
    """The packaged lorry preset and the model defaults are the same numbers."""
    c = CaseConfig()
    # (the file states the rear tyres, which the defaults leave as the front ones: the same tyres)
    assert c.vehicle.parameters.model_dump() == VehicleParameters().model_dump()
    assert c.vehicle.parameters.axle_tyres() == VehicleParameters().axle_tyres()


@pytest.mark.parametrize(
    "text, expected",
    [("100 km/h", 100 / 3.6), ("27.5 m/s", 27.5), ("60kmh", 60 / 3.6), (12.0, 12.0), ("1e2 km/h", 100 / 3.6)],
)
def test_speed_units(text, expected):
    assert parse_speed(text) == pytest.approx(expected)


@pytest.mark.parametrize("text", ["fast", "100 furlongs", "km/h 100"])
def test_bad_speed(text):
    with pytest.raises(ValueError):
        parse_speed(text)


def test_vehicle_speed_in_kmh():
    c = CaseConfig.model_validate({"vehicle": {"speed": "72 km/h"}})
    assert c.vehicle.speed == pytest.approx(20.0)


def test_every_leaf_field_states_its_unit():
    from crosswind_cli.config.base import models_in as _models_in

    missing = []
    for path, info in iter_fields():
        if _models_in(info.annotation):  # a section, not a leaf
            continue
        if not info.description or not re.search(r"\[[^\[\]]+\]", info.description):
            missing.append(path)
    assert not missing, f"fields without a [unit] in their description: {missing}"


def test_every_field_has_a_default():
    # required keys only inside optional alternatives: a sweep's parameters, an inline
    # coefficient set, a user bridge file's path, the first-order admittance's decay (cw holds
    # no measured value for a road vehicle: the user's, docs/assumptions.md), an articulated
    # lorry's parameters (its file's: there is no default combination, part 18)
    required = [p for p, info in iter_fields() if info.is_required() and not p.startswith("sweep.")
                and not p.startswith(("aerodynamics.vehicle.", "aerodynamics.vehicle_on_deck.", "towers.shielding.ratios.",
                                      "aerodynamics.trailer.", "aerodynamics.trailer_on_deck.",
                                      *(f"vehicle.parameters.{unit}" for unit in ("tractor", "trailer", "coupling"))))
                and p not in ("bridge.model.path", "aerodynamics.admittance.decay")]
    assert not required


def test_overrides_merge_with_preset():
    c = CaseConfig.model_validate({"vehicle": {"parameters": {"body_mass": 5000}}})
    assert c.vehicle.parameters.body_mass == 5000
    assert c.vehicle.parameters.roll_inertia == 1349.0


def test_user_vehicle_file(tmp_path):
    f = tmp_path / "truck.yaml"
    f.write_text("parameters:\n  body_mass: 9000\n  half_track: 1.2\n")
    c = CaseConfig.model_validate({"vehicle": {"source": "truck.yaml"}}, context={"base_dir": tmp_path})
    assert c.vehicle.parameters.body_mass == 9000
    assert c.vehicle.parameters.half_track == 1.2


def test_missing_vehicle_file_named(tmp_path):
    with pytest.raises(ValidationError, match="file not found"):
        CaseConfig.model_validate({"vehicle": {"source": "nope.yaml"}}, context={"base_dir": tmp_path})


def test_coefficient_presets():
    ground = CaseConfig().aerodynamics.vehicle
    assert ground.name == "ground"
    deck = CaseConfig.model_validate({"aerodynamics": {"vehicle": "deck"}}).aerodynamics.vehicle
    assert deck.coefficients["S"][1] == pytest.approx(0.04622)  # Table 6.4


def test_coefficient_csv(tmp_path):
    f = tmp_path / "mine.csv"
    f.write_text(
        "name,c0,c1,c2,c3\nS,0,0.1,0,0\nL,0,0,0,0\nP,0,0,0,0\nY,0,-0.01,0,0\nR,0,-0.008,0,0\ndS_dbeta,0.5,0,0,0\n"
    )
    c = CaseConfig.model_validate({"aerodynamics": {"vehicle": "mine.csv"}}, context={"base_dir": tmp_path})
    cs = c.aerodynamics.vehicle
    assert cs.coefficients["S"] == [0, 0.1, 0, 0]
    assert cs.beta_derivatives["S"] == [0.5, 0, 0, 0]


def test_coefficient_set_needs_all_five():
    with pytest.raises(ValidationError, match="missing coefficients"):
        CoefficientSet(coefficients={"S": [0, 1, 0, 0]})


def test_polynomial_check_values():
    """Table 4.1 polynomials at 90 deg against the CFD spot values of Table 3.2 (aero_vehicle.yaml)."""
    from crosswind_cli.aerodynamics.coefficients import evaluate_coefficients

    ev = evaluate_coefficients(CaseConfig().aerodynamics.vehicle, 90.0)
    assert float(ev["S"]) == pytest.approx(4.997, abs=0.01)
    assert float(ev["Y"]) == pytest.approx(-0.593, abs=0.005)
    assert float(ev["R"]) == pytest.approx(-0.203, abs=0.002)


def test_reaction_time_must_be_whole_steps():
    with pytest.raises(ValidationError, match="whole number"):
        CaseConfig.model_validate({"simulation": {"time_step": 0.003}})


def test_road_length_whole_cells():
    with pytest.raises(ValidationError, match="whole number"):
        CaseConfig.model_validate({"road": {"kind": "line", "length": 100.03}})


def test_key_path_check():
    check_key_path("wind.gust.speed")
    check_key_path("road.coherence_decay")  # only on the plane variant of the union
    with pytest.raises(ConfigError, match="no 'spede'"):
        check_key_path("wind.gust.spede")


def test_parse_override():
    assert parse_override("a.b=3") == ("a.b", 3)
    assert parse_override("a=[1, 2]") == ("a", [1, 2])
    assert parse_override("a=100 km/h") == ("a", "100 km/h")
    with pytest.raises(ConfigError):
        parse_override("novalue")


def test_load_with_override_and_resolved_roundtrip(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("vehicle: {speed: 80 km/h}\n")
    case, _ = load_case(f, ["wind.gust.speed=25"])
    assert case.wind.gust.speed == 25
    text = resolved_yaml(case)
    g = tmp_path / "r.yaml"
    g.write_text(text)
    again, _ = load_case(g)
    assert again == case


def test_schema_is_json_schema():
    s = json_schema()
    assert s["type"] == "object"
    assert "vehicle" in s["properties"]
