"""Sweep machinery: point ids and seeds, the accident-speed search, job independence."""

from __future__ import annotations

import math

import pytest

import crosswind_cli.sweep.kinds as studies
from crosswind_cli.case import Case
from crosswind_cli.errors import ConfigError
from crosswind_cli.seeds import point_seed, stream_rng
from crosswind_cli.sweep.points import point_id


def test_point_ids_are_readable_and_stable():
    pid = point_id((("wind.gust.speed", 30.0), ("vehicle.speed", 100 / 3.6)))
    assert pid == "wind.gust.speed=30;vehicle.speed=100 km/h"


def test_a_null_value_is_not_part_of_a_points_id():
    # a rigid class's aerodynamics.trailer in a fleet with an articulated lorry (part 18)
    pid = point_id((("vehicle.source", "van"), ("aerodynamics.trailer", None), ("vehicle.speed", 100 / 3.6)))
    assert pid == point_id((("vehicle.source", "van"), ("vehicle.speed", 100 / 3.6)))
    assert pid != point_id((("vehicle.source", "van"), ("aerodynamics.trailer", "trailer_deck"),
                            ("vehicle.speed", 100 / 3.6)))


def test_point_seed_depends_on_id_not_order():
    a = point_seed(7, "x=1")
    assert a == point_seed(7, "x=1")
    assert a != point_seed(7, "x=2")
    assert a != point_seed(8, "x=1")
    assert 0 <= a < 2**63


def test_streams_are_independent():
    r1 = stream_rng(5, 1).random(4)
    r2 = stream_rng(5, 2).random(4)
    assert not (r1 == r2).all()
    assert (stream_rng(5, 1).random(4) == r1).all()


def _critical_raw(criteria=("overturning",), start="20 km/h", stop="150 km/h", step="5 km/h"):
    return {
        "road": {"kind": "smooth"},
        "driver": {"enabled": False},
        "sweep": {
            "kind": "critical",
            "outer": {"path": "wind.gust.speed", "values": [10, 20]},
            "vehicle_speed": {"start": start, "stop": stop, "step": step},
            "resolution": "1 km/h",
            "criteria": list(criteria),
        },
    }


def _fake_runner(rule):
    """Replace the simulation: metrics from a rule of (gust, speed_kmh)."""

    def run_points(points, jobs=None, progress=None, backend="threads", **_):
        out = []
        for pt in points:
            values = dict(pt.values)
            # the synthetic vehicle holds in still air (the baseline points)
            fails = values.get("baseline") != "no_wind" and rule(values["wind.gust.speed"],
                                                                values["vehicle.speed"] * 3.6)
            out.append({c: fails for c in ("overturning", "axle_overturning", "wheel_unloading",
                                           "course_deviation", "rotation")})
        return out

    return run_points


def _run(raw, monkeypatch, rule):
    monkeypatch.setattr(studies, "run_points", _fake_runner(rule))
    return studies.run_sweep(Case.from_dict(raw, where="test"))


def test_bisection_finds_threshold_to_resolution(monkeypatch):
    # fails from 87 km/h (gust 10) and from 43.5 km/h (gust 20)
    thresholds = {10: 87.0, 20: 43.5}
    out = _run(_critical_raw(), monkeypatch, lambda g, v: v >= thresholds[g] - 1e-9)
    acc = out.critical["accident_vehicle_speed_overturning"]
    assert acc[0] == pytest.approx(87.0)
    assert acc[1] == pytest.approx(44.0)  # the lowest failing speed on the 1 km/h grid
    assert out.critical["status_overturning"] == ["found", "found"]
    assert list(out.critical["non_monotone_overturning"]) == [0, 0]
    assert "bisection" in out.stages


def test_no_failure_and_failure_at_start(monkeypatch):
    out = _run(_critical_raw(), monkeypatch, lambda g, v: g > 15)
    assert math.isnan(out.critical["accident_vehicle_speed_overturning"][0])
    assert out.critical["status_overturning"] == ["none_in_range", "at_range_start"]
    assert out.critical["accident_vehicle_speed_overturning"][1] == pytest.approx(20.0)


def test_non_monotone_is_reported(monkeypatch):
    # fails in 60..70 km/h and again above 120 km/h
    out = _run(_critical_raw(), monkeypatch, lambda g, v: 60 - 1e-6 <= v <= 70 + 1e-6 or v >= 120 - 1e-6)
    assert out.critical["accident_vehicle_speed_overturning"][0] == pytest.approx(60.0)
    assert out.critical["non_monotone_overturning"][0] > 0


def test_each_speed_simulated_once(monkeypatch):
    out = _run(_critical_raw(criteria=("overturning", "course_deviation")), monkeypatch, lambda g, v: v >= 77)
    ids = [p.id for p in out.points]
    assert len(ids) == len(set(ids))


def test_sweep_over_unknown_key_is_a_config_error():
    raw = {"sweep": {"kind": "grid", "parameters": [{"path": "vehicle.sped", "values": [1]}]}}
    case = Case.from_dict(raw, where="f.yaml")
    with pytest.raises(ConfigError, match=r"f\.yaml: sweep\.parameters\[0\]\.path: 'vehicle\.sped'"):
        case.sweep()


def test_grid_product_and_zip():
    raw = {"sweep": {"kind": "grid", "combine": "product", "parameters": [
        {"path": "wind.gust.speed", "values": [10, 20]}, {"path": "vehicle.speed", "values": ["50 km/h", "60 km/h", "70 km/h"]}]}}
    assert len(studies.plan_grid(Case.from_dict(raw, where="f"))) == 6
    raw["sweep"]["combine"] = "zip"
    with pytest.raises(ConfigError, match="differ in length"):
        Case.from_dict(raw, where="f").plan()


def test_a_null_among_text_values_is_stored_as_empty_text(tmp_path):
    import h5py
    import numpy as np

    from crosswind_cli.results.hdf5 import write_dataset

    with h5py.File(tmp_path / "t.h5", "w") as f:
        write_dataset(f, "aerodynamics.trailer", np.array(["trailer_deck", None], dtype=object), "1")
    with h5py.File(tmp_path / "t.h5", "r") as f:
        stored = [v.decode() for v in f[next(iter(f))][()]]
    assert stored == ["trailer_deck", ""]
