"""The articulated lorry through ``Case`` (part 18): ``vehicle.source: articulated_laden`` and
its per-unit criteria in every run's metrics, its steady course in the wind; what a case with it
must not ask for."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from crosswind_cli import Case
from crosswind_cli.errors import ConfigError

SHORT = {"simulation": {"duration": 7.0, "time_step": 0.002}, "road": {"kind": "smooth"}}


def _case(source: str = "articulated_laden", **extra) -> Case:
    return Case.from_dict({"vehicle": {"source": source, "speed": "80 km/h"}, **SHORT, **extra})


def test_source_gives_the_combination_and_its_four_sets():
    cfg = _case().config
    assert cfg.vehicle.articulated
    assert cfg.vehicle.parameters.trailer.body_mass == 31050.0
    names = [getattr(cfg.aerodynamics, k).name for k in ("vehicle", "vehicle_on_deck", "trailer", "trailer_on_deck")]
    assert names == ["tractor_ground", "tractor_deck", "trailer_ground", "trailer_deck"]
    assert not Case.from_dict({}).config.vehicle.articulated


def test_parameters_merge_per_unit_key():
    cfg = _case(vehicle={"source": "articulated_laden", "parameters": {"trailer": {"body_mass": 20000.0}}}).config
    tr = cfg.vehicle.parameters.trailer
    assert tr.body_mass == 20000.0
    assert tr.cg_height == pytest.approx(2.2652) and len(tr.axles) == 3  # the rest of the trailer kept


def test_resolved_config_round_trips_and_rigid_configs_keep_their_hash():
    case = _case()
    again = Case.from_dict(yaml.safe_load(case.resolved_yaml))
    assert again.sha256 == case.sha256
    rigid = Case.from_dict({})
    assert "trailer" not in rigid.resolved_yaml


@pytest.mark.parametrize(("extra", "key"), [
    ({"aerodynamics": {"trailer": "trailer_ground"}, "vehicle": {"source": "two_axle_lorry"}}, "aerodynamics.trailer"),
    ({"vehicle": {"source": "articulated_laden", "parameters": {"trailer": {"bogus": 1}}}},
     "vehicle.parameters.trailer.bogus"),
    ({"aerodynamics": {"admittance": {"kind": "spatial_average"}}}, "aerodynamics.admittance"),
])
def test_refusals_name_the_key(extra, key):
    data = {"vehicle": {"source": "articulated_laden"}, **SHORT}
    for k, v in extra.items():
        data[k] = {**data.get(k, {}), **v}
    with pytest.raises(ConfigError) as exc:
        Case.from_dict(data)
    assert key in str(exc.value)
    assert "articulated." not in str(exc.value)  # the union's tag is not a key


def test_time_step_beyond_the_combinations_limit_is_refused():
    case = _case(simulation={"duration": 7.0, "time_step": 0.025})  # the limit is about 0.019 s
    with pytest.raises(ConfigError, match="simulation.time_step.*articulated lorry"):
        case.check()
    assert "no sweep" == _case().check()


def test_still_air_run_is_quiet_and_rigid_metrics_have_no_combination_fields():
    still = {"wind": {"gust": None}, "assessment": {"window": [4.0, 7.0]}}
    run = _case(**still).simulate()
    m = run.metrics
    assert run.status == "ok"
    assert m.max_abs_ltr_v < 0.05 and m.max_abs_ltr_combination < 0.05
    assert m.max_abs_articulation < math.radians(0.5) and not m.jackknife
    assert run.history["trailer_wheel_Fz"].shape[1] == 6
    rigid = Case.from_dict({**SHORT, **still}).simulate().metrics
    assert math.isnan(rigid.max_abs_ltr_combination) and not rigid.jackknife


def test_ltr_v_is_the_worse_unit_and_the_empty_trailer_goes_first():
    gust = {"gust": {"speed": 30.0}}
    laden = _case(wind=gust).simulate()
    empty = _case("articulated_empty", wind=gust).simulate()
    for run in (laden, empty):
        h, m = run.history, run.metrics
        assert np.allclose(np.abs(h["ltr_v"]), np.maximum(np.abs(h["ltr_f"]), np.abs(h["ltr_r"])))
        assert m.max_abs_ltr_v == pytest.approx(max(m.max_abs_ltr_f, m.max_abs_ltr_r))
        # all the wheels together never transfer more than the worse unit
        assert m.max_abs_ltr_combination <= m.max_abs_ltr_v + 1e-12
    assert not laden.metrics.overturning
    assert empty.metrics.overturning and empty.metrics.max_abs_ltr_r > empty.metrics.max_abs_ltr_f


def test_jackknife_is_a_criterion_a_sweep_can_search():
    case = Case.from_dict({"vehicle": {"source": "articulated_empty"}, **SHORT,
                           "sweep": {"kind": "critical", "outer": {"path": "vehicle.speed", "values": ["80 km/h"]},
                                     "search": {"path": "wind.gust.speed", "range": {"start": 10, "stop": 30,
                                                                                      "step": 10}, "resolution": 1.0},
                                     "criteria": ["overturning", "jackknife"]}})
    assert case.config.sweep.criteria == ["overturning", "jackknife"]


@pytest.mark.parametrize("source", ["articulated_laden", "articulated_empty"])
def test_steady_course_holds_in_the_mean_wind(source):
    """``simulation.start: steady_course``: both units crab into a 15 m/s crosswind at constant
    yaw and articulation, and the run on a smooth road stays on it (the preview driver's trim
    the course's steer) to rounding for 10 s; from rest the same wind moves them."""
    data = {"vehicle": {"source": source, "speed": "80 km/h"}, "driver": {"model": "preview"},
            "road": {"kind": "smooth"}, "wind": {"mean_speed": 15.0, "gust": None},
            "simulation": {"time_step": 0.002, "duration": 10.0, "start": "steady_course"},
            "assessment": {"window": [0.0, 10.0]}}
    run = Case.from_dict(data).simulate()
    h = run.history
    assert run.status == "ok"
    assert abs(h["yaw"][0]) > 1e-3 and abs(h["articulation"][0]) > 1e-4  # crabbing, articulated
    assert run.metrics.max_lateral < 1e-6 and run.metrics.max_lateral_trailer < 1e-6
    assert np.ptp(h["articulation"]) < 1e-8 and np.ptp(h["steer"]) < 1e-8
    data["simulation"]["start"] = "rest"
    moved = Case.from_dict(data).simulate().metrics
    assert moved.max_lateral > 100 * max(run.metrics.max_lateral, 1e-9)


def test_traffic_refuses_an_articulated_type():
    path = Path(__file__).resolve().parents[2] / "configs" / "bridge_traffic.yaml"
    data = yaml.safe_load(path.read_text())
    data["traffic"]["stream"]["lanes"][0]["mix"] = {"articulated_empty": 1.0}
    with pytest.raises(ConfigError, match="articulated lorry is not in traffic yet"):
        Case.from_dict(data, base_dir=path.parent)
