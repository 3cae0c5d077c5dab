"""The articulated lorry from the command line (part 18), as a user runs it: ``cw run`` with
``vehicle.source: articulated_empty`` in a real process writes the trailer's histories and the
per-unit verdicts, the default output path included; a rigid vehicle given a trailer's set exits
2 naming the key, with nothing written; ``cw vehicles`` says how to use the combinations."""

from __future__ import annotations

import h5py
import numpy as np

from tests.cli.test_cli import run_cw, write_cfg

CASE = {"vehicle": {"source": "articulated_empty", "speed": "80 km/h"}, "driver": {"model": "preview"},
        "road": {"kind": "smooth"}, "wind": {"gust": {"speed": 30.0}},
        "simulation": {"time_step": 0.002, "duration": 6.0}}


def test_cw_run_writes_the_trailers_histories_and_verdicts(tmp_path):
    cfg = write_cfg(tmp_path, "empty.yaml", CASE)
    done = run_cw(["run", cfg], tmp_path)  # the default output, results/run.h5
    assert done.returncode == 0, done.stderr
    assert "articulated: max|LTR| tractor" in done.stdout and "overturning" in done.stdout
    with h5py.File(tmp_path / "results" / "run.h5", "r") as f:
        hist = f["history"]
        assert hist["trailer_wheel_Fz"].shape[1] == 6 and hist["articulation"].attrs["units"] == "rad"
        m = {k: f["assessment"][k][()] for k in f["assessment"]}
    assert bool(m["overturning"]) and float(m["max_abs_ltr_r"]) > float(m["max_abs_ltr_f"])
    assert np.isfinite(float(m["max_abs_ltr_combination"])) and not bool(m["jackknife"])


def test_a_trailer_set_on_a_rigid_vehicle_exits_2_and_writes_nothing(tmp_path):
    cfg = write_cfg(tmp_path, "bad.yaml", {"vehicle": {"source": "two_axle_lorry"},
                                           "aerodynamics": {"trailer": "trailer_ground"}})
    done = run_cw(["run", cfg, "-o", tmp_path / "out.h5"], tmp_path)
    assert done.returncode == 2
    assert "bad.yaml" in done.stderr and "aerodynamics.trailer" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "out.h5").exists()


def test_cw_vehicles_says_how_to_use_the_combinations(tmp_path):
    done = run_cw(["vehicles"], tmp_path)
    assert done.returncode == 0
    text = " ".join(done.stdout.split())
    assert "articulated_laden" in text and "aerodynamics.trailer" in text and "not yet in traffic" in text
