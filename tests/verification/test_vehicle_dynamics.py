"""Verification of the lorry model against closed-form properties: straight running,
mirror symmetry, RK4's fourth-order convergence, and the interpreted kernel."""

from __future__ import annotations

import numpy as np
import pytest

from crosswind_cli.config.models import CaseConfig
from crosswind_cli.simulation import simulate
from tests.conftest import interpreted_and_jitted


@pytest.mark.parametrize("speed, driver", [("100 km/h", False), ("100 km/h", True), ("60 km/h", True)])
def test_smooth_road_no_wind_runs_straight_and_level(speed, driver):
    """No drift over 20 s: the symmetric vehicle on a smooth road in still air, with and
    without the (0.2, 0.7) driver; round-off must not grow."""
    case = CaseConfig.model_validate(
        {
            "road": {"kind": "smooth"},
            "wind": {"gust": None, "mean_speed": 0.0},
            "assessment": {"window": [0.0, 20.0]},
            "simulation": {"duration": 20.0},
            "vehicle": {"speed": speed},
            "driver": {"enabled": driver},
        }
    )
    r = simulate(case)
    h = r.history
    assert np.max(np.abs(h["body_Y"])) < 1e-9
    assert np.max(np.abs(h["yaw"])) < 1e-12
    assert np.max(np.abs(h["roll"])) < 1e-12
    assert np.max(np.abs(h["steer"])) < 1e-12
    assert np.ptp(h["body_Z"]) < 1e-6
    assert np.ptp(h["pitch"]) < 1e-7
    # forward distance = speed x time
    assert h["body_X"][-1] == pytest.approx(case.vehicle.speed * 20.0, rel=1e-5)


@pytest.mark.parametrize("road", ["smooth", "line"])
def test_gust_from_the_other_side_mirrors(road):
    base = {
        "road": {"kind": road},
        "simulation": {"duration": 6.5},
        "vehicle": {"speed": "80 km/h"},
        "wind": {"gust": {"speed": 25.0}},
        "driver": {"enabled": True},
    }
    right = simulate(CaseConfig.model_validate(base))
    left = simulate(CaseConfig.model_validate({**base, "wind": {**base["wind"], "from_side": "left"}}))
    hr, hl = right.history, left.history
    scale_y = np.max(np.abs(hr["body_Y"]))
    assert scale_y > 0.1  # the gust does push the vehicle
    np.testing.assert_allclose(hl["body_Y"], -hr["body_Y"], atol=1e-9 * scale_y + 1e-12)
    np.testing.assert_allclose(hl["roll"], -hr["roll"], atol=1e-10)
    np.testing.assert_allclose(hl["yaw"], -hr["yaw"], atol=1e-10)
    np.testing.assert_allclose(hl["steer"], -hr["steer"], atol=1e-10)
    np.testing.assert_allclose(hl["body_Z"], hr["body_Z"], atol=1e-10)
    np.testing.assert_allclose(hl["wheel_Fz"], hr["wheel_Fz"][:, [2, 3, 0, 1]], rtol=1e-8, atol=1e-5)
    np.testing.assert_allclose(hl["ltr_v"], -hr["ltr_v"], atol=1e-9)


def _steady_wind_case(dt):
    return CaseConfig.model_validate(
        {
            "road": {"kind": "smooth"},
            "driver": {"enabled": False},
            "wind": {"gust": None, "mean_speed": 12.0},
            "assessment": {"window": [0.0, 2.0]},
            "simulation": {"duration": 2.0, "time_step": dt},
            "vehicle": {"speed": "90 km/h"},
        }
    )


def test_rk4_fourth_order_convergence():
    """Halving the step cuts the error about 16 times (smooth case, no lift-off, no driver)."""
    ref = simulate(_steady_wind_case(0.000125)).history
    assert ref["wheel_Fz"].min() > 0  # no lift-off
    errors = []
    for dt in (0.002, 0.001, 0.0005):
        h = simulate(_steady_wind_case(dt)).history
        stride = int(round(dt / 0.000125))
        y_ref = ref["body_Y"][::stride]
        roll_ref = ref["roll"][::stride]
        err = max(np.max(np.abs(h["body_Y"] - y_ref)) / np.max(np.abs(y_ref)),
                  np.max(np.abs(h["roll"] - roll_ref)) / np.max(np.abs(roll_ref)))
        errors.append(err)
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    for r in ratios:
        assert 13.0 < r < 19.0, (errors, ratios)


def test_kernel_interpreted_equals_jitted():
    """The kernel run with NUMBA_DISABLE_JIT=1 (pure Python, so coverage and tracebacks
    reach its body) gives the jitted result."""
    code = r"""
import json, sys
import numpy as np
from crosswind_cli.config.models import CaseConfig
from crosswind_cli.simulation import simulate
case = CaseConfig.model_validate({"road": {"kind": "plane", "length": 128.0, "width": 3.0},
    "simulation": {"duration": 5.06, "time_step": 0.002}, "wind": {"gust": {"start": 5.0, "speed": 30}},
    "driver": {"reaction_time": 0.02}})
import crosswind_cli.vehicle.simulate as sim
from crosswind_cli.vehicle.kernel import integrate_vehicle
p, rz, rg, wind, s0 = sim.prepare(case, case.seed)
s0 = s0.copy(); s0[3] = 0.01; s0[6] = 0.05
out, s, _end = integrate_vehicle(s0, p, rz, wind.field_u, wind.field_w, 30, 0.002)
json.dump({"out": out.tolist(), "s": s.tolist()}, sys.stdout)
"""
    results = interpreted_and_jitted(code, timeout=300)
    np.testing.assert_allclose(np.array(results[0]["out"]), np.array(results[1]["out"]), rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(results[0]["s"], results[1]["s"], rtol=1e-10, atol=1e-12)
