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


def test_a_site_with_an_articulated_class_reads_back_from_its_sweep_and_its_shards(tmp_path):
    """A site whose fleet holds a rigid and an articulated class (the rigid one's trailer set
    stored as '' in the sweep file): `cw warnings --from` the single sweep and from two merged
    shards gives the single run's table."""
    import yaml

    from tests.cli.test_warnings_cli import SITE, _arrays

    site = {**SITE, "fleet": [{"vehicle": "two_axle_lorry", "share": 0.5, "legal_speed": "80 km/h"},
                              {"vehicle": "articulated_empty", "share": 0.5, "legal_speed": "80 km/h"}]}
    path = tmp_path / "site.yaml"
    path.write_text(yaml.safe_dump(site))
    done = run_cw(["warnings", path, "-o", tmp_path / "w.h5", "--sweep-output", tmp_path / "s.h5", "-q"], tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    for i in (1, 2):
        shard = run_cw(["warnings", path, "--shard", f"{i}/2", "--sweep-output", tmp_path / f"s{i}.h5", "-q"],
                       tmp_path)
        assert shard.returncode == 0, shard.stderr[-2000:]
    merged = run_cw(["merge", tmp_path / "s1.h5", tmp_path / "s2.h5", "-o", tmp_path / "m.h5"], tmp_path)
    assert merged.returncode == 0, merged.stderr[-2000:]
    single = _arrays(tmp_path / "w.h5")
    for source in ("s.h5", "m.h5"):
        out = tmp_path / f"from_{source}"
        back = run_cw(["warnings", path, "--from", tmp_path / source, "-o", out, "-q"], tmp_path)
        assert back.returncode == 0, back.stderr[-2000:]
        again = _arrays(out)
        for k, v in single.items():
            if v.dtype.kind == "f":
                np.testing.assert_array_equal(v, again[k], err_msg=k)
            else:
                assert (v == again[k]).all(), k
