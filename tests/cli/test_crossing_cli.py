"""`cw run` on a config with a bridge and a vehicle: the coupled crossing's file layout and
its errors."""

from __future__ import annotations

import h5py
import numpy as np
import yaml
from typer.testing import CliRunner

from crosswind_cli.cli.app import app
from crosswind_cli.coupling.verification import Beam, simply_supported_beam_file


def crossing_config(tmp_path, **crossing):
    beam = simply_supported_beam_file(tmp_path, Beam(40.0, 2.06e11, 0.5, 1.0e4), n_elements=20, name="beam.yaml")
    cfg = {
        "vehicle": {"speed": "72 km/h"},
        "wind": {"mean_speed": 8.0, "gust": None},
        "road": {"kind": "line", "length": 128.0},
        "assessment": {"window": "all"},
        "simulation": {"distance": 70.0},
        "bridge": {"model": {"kind": "fe_file", "path": "beam.yaml"}, "n_modes": 10,
                   "crossing": {"approach_length": 15.0, **crossing}},
    }
    path = tmp_path / "crossing.yaml"
    path.write_text(yaml.safe_dump(cfg))
    assert beam.exists()
    return path


def test_run_a_crossing_writes_history_bridge_and_modes(tmp_path):
    out = tmp_path / "c.h5"
    res = CliRunner().invoke(app, ["run", str(crossing_config(tmp_path)), "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert "on the deck" in res.output and "midspan" in res.output
    with h5py.File(out) as f:
        h = f["history"]
        on = h["vehicle_on_deck"][:]
        assert on.dtype == bool and on.any() and not on[0] and not on[-1]
        X = h["body_X"][:]
        assert X[0] == 0.0 and X[-1] > 55.0  # the position along the road from the start
        assert 15.0 <= X[on].min() < 15.5 and 54.5 < X[on].max() <= 55.0
        g = f["bridge"]
        for name, unit in (("t", "s"), ("midspan_lateral", "m"), ("midspan_vertical", "m"), ("midspan_torsion", "rad")):
            assert g[name].attrs["units"] == unit
            assert g[name].shape == h["t"].shape
        # the iterations recorded are the run's own: every step converged within the limit
        assert 1.0 <= g.attrs["iterations_mean"] <= g.attrs["iterations_max"] <= 20
        assert np.min(g["midspan_vertical"][:]) < -1e-3  # the lorry's weight on a 40 m beam
        assert f["modes/frequency_hz"].shape == (10,)
        assert h["deck_vertical_under_vehicle"].attrs["units"] == "m"


def test_crossing_time_steps_must_agree(tmp_path):
    out = tmp_path / "c.h5"
    res = CliRunner().invoke(app, ["run", str(crossing_config(tmp_path)), "-o", str(out),
                                   "--set", "bridge.time_step=0.002"])
    assert res.exit_code == 2
    assert "bridge.time_step" in res.output and "simulation.time_step" in res.output
    assert "Traceback" not in res.output and not out.exists()


def test_crossing_must_start_on_the_approach(tmp_path):
    out = tmp_path / "c.h5"
    res = CliRunner().invoke(app, ["run", str(crossing_config(tmp_path, approach_length=2.0)), "-o", str(out)])
    assert res.exit_code == 2
    assert "bridge.crossing.approach_length" in res.output and not out.exists()


def test_non_convergence_fails_loudly_without_output(tmp_path):
    out = tmp_path / "c.h5"
    res = CliRunner().invoke(app, ["run", str(crossing_config(tmp_path, tolerance=1e-15, max_iterations=1)),
                                   "-o", str(out)])
    assert res.exit_code == 3
    assert "did not converge" in res.output and "max_iterations" in res.output
    assert "Traceback" not in res.output and not out.exists()


def test_sweep_of_crossings_is_independent_of_workers(tmp_path):
    cfg = crossing_config(tmp_path)
    data = yaml.safe_load(cfg.read_text())
    data["sweep"] = {"kind": "grid", "parameters": [{"path": "vehicle.speed", "values": ["54 km/h", "72 km/h"]}]}
    cfg.write_text(yaml.safe_dump(data))
    outs = []
    for jobs in ("1", "2"):
        out = tmp_path / f"s{jobs}.h5"
        res = CliRunner().invoke(app, ["sweep", str(cfg), "-o", str(out), "-j", jobs, "--no-progress"])
        assert res.exit_code == 0, res.output
        with h5py.File(out) as f:
            outs.append({k: f["points"][k][:] for k in ("max_abs_ltr_v", "max_lateral", "point_id")})
    for k in outs[0]:
        assert (outs[0][k] == outs[1][k]).all()
