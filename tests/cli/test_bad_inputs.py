"""Every bad input a user may give gets exit code 2 (an unwritable output 4), a message naming
the file, key or argument, no traceback, and no file left behind (part 8).

One table, one row per class of mistake; the rows run the real command line in-process."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from typer.testing import CliRunner

from crosswind_cli.cli.app import app
from tests.conftest import CONFIGS

GROUND = str(CONFIGS / "ground.yaml")
FRAGILITY = str(CONFIGS / "fragility_tower.yaml")


def _write(path: Path, text: str) -> str:
    path.write_text(text)
    return str(path)


def _journal(tmp: Path, text: str | None = None, folder: bool = False) -> None:
    target = tmp / "out" / "g.h5.journal"
    target.parent.mkdir(exist_ok=True)
    if folder:
        target.mkdir()
    else:
        target.write_text(text)


def _real_header() -> str:
    from crosswind_cli.config.loading import config_sha256, load_case, resolved_yaml

    case, _ = load_case(GROUND)
    return json.dumps({"cw_journal": 1, "config_sha256": config_sha256(resolved_yaml(case))}) + "\n"


SWEEP_OUT = ["-o", "{out}/g.h5", "--no-progress"]

# id: (setup(tmp) -> argv, expected exit code, words the message must hold)
CASES = {
    "empty_config": (lambda t: ["validate", _write(t / "e.yaml", "# nothing\n")], 2, ["e.yaml", "empty"]),
    "duplicate_key": (lambda t: ["validate", _write(t / "d.yaml", "seed: 1\nroad: {kind: line}\nseed: 2\n")], 2,
                      ["d.yaml", "line 3", "'seed'", "twice"]),
    "malformed_yaml": (lambda t: ["validate", _write(t / "m.yaml", "seed: [1, 2\n")], 2, ["m.yaml", "malformed"]),
    "missing_file": (lambda t: ["validate", str(t / "nope.yaml")], 2, ["nope.yaml", "not found"]),
    "unknown_key": (lambda t: ["validate", _write(t / "u.yaml", "vehicle: {sped: 3}\n")], 2,
                    ["u.yaml", "vehicle.sped", "unknown key"]),
    "time_step_over_duration": (lambda t: ["validate", _write(t / "s.yaml", "simulation: {time_step: 0.002, "
                                                                           "duration: 0.001}\nwind: {gust: null}\n"
                                                                           "assessment: {window: all}\n")], 2,
                                ["s.yaml", "simulation.time_step", "not shorter than the run"]),
    "time_step_unstable": (lambda t: ["run", GROUND, "--set", "simulation.time_step=0.01", "-o", f"{t}/out/r.h5"], 2,
                           ["ground.yaml", "simulation.time_step", "stability limit 0.009"]),
    "nan_step": (lambda t: ["validate", GROUND, "--set", "sweep.vehicle_speed.step=.nan"], 2,
                 ["ground.yaml", "sweep.vehicle_speed.step", "finite"]),
    "inf_stop": (lambda t: ["validate", GROUND, "--set", "sweep.vehicle_speed.stop=.inf"], 2,
                 ["sweep.vehicle_speed.stop", "finite"]),
    # a YAML yes/no is never read as a number (part 15: true was 1 realisation, 1 s, 1 kg)
    # a repeated swept value was computed twice under one point id (part 15)
    "repeated_outer_value": (lambda t: ["validate", GROUND, "--set", "sweep.outer.values=[30, 30]"], 2,
                             ["ground.yaml", "sweep.outer.values[1]", "repeats values[0]"]),
    "repeated_as_text": (lambda t: ["validate", GROUND, "--set", 'sweep.outer.values=["10", 10]'], 2,
                         ["sweep.outer.values[1]", "repeats values[0]", "wind.gust.speed=10"]),
    "comparison_sets_the_sweep": (lambda t: ["validate", _write(t / "c.yaml", "sweep:\n  kind: critical\n  outer: "
                                                              "{path: wind.gust.speed, values: [20]}\n  comparisons:"
                                                              "\n  - {group: critical_b, set: {sweep.comparisons: []}}"
                                                              "\n")], 2,
                                  ["c.yaml", "sweep.comparisons[0]", "no comparisons of its own"]),
    "deeply_nested_set": (lambda t: ["validate", GROUND, "--set", "seed=" + "[" * 5000 + "]" * 5000], 2,
                          ["nested too deeply"]),
    "yes_no_realisations": (lambda t: ["validate", GROUND, "--set", "sweep.realisations=true"], 2,
                            ["ground.yaml", "realisations", "yes/no, not a number"]),
    "yes_no_seed": (lambda t: ["validate", GROUND, "--set", "seed=true"], 2, ["seed", "yes/no, not a number"]),
    "yes_no_duration": (lambda t: ["validate", GROUND, "--set", "simulation.duration=false"], 2,
                        ["duration", "false is a yes/no"]),
    "yes_no_mass": (lambda t: ["validate", GROUND, "--set", "vehicle.parameters.body_mass=true"], 2,
                    ["body_mass", "yes/no, not a number"]),
    "inf_gust_duration": (lambda t: ["validate", GROUND, "--set", "wind.gust.duration=.inf"], 2,
                          ["wind.gust.duration", "finite"]),
    "inf_body_mass": (lambda t: ["run", GROUND, "--set", "vehicle.parameters.body_mass=.inf", "-o", f"{t}/out/r.h5"],
                      2, ["vehicle.parameters.body_mass", "finite"]),
    "negative_step": (lambda t: ["validate", GROUND, "--set", "sweep.vehicle_speed.step=-5"], 2,
                      ["sweep.vehicle_speed.step", "positive"]),
    "tiny_step": (lambda t: ["validate", GROUND, "--set", "sweep.vehicle_speed.step=0.0001 km/h"], 2,
                  ["ground.yaml", "sweep.max_points = 20000", "1300001 vehicle speeds"]),
    "step_1e-9": (lambda t: ["validate", GROUND, "--set", "sweep.vehicle_speed.step=1e-9"], 2,
                  ["ground.yaml", "sweep.max_points"]),
    "huge_grid": (lambda t: ["validate", GROUND, "--set", "sweep={kind: grid, parameters: ["
                             "{path: wind.gust.speed, range: {start: 1, stop: 1000, step: 1}}, "
                             "{path: vehicle.speed, range: {start: 1, stop: 1000, step: 1}}, "
                             "{path: wind.gust.start, range: {start: 1, stop: 1000, step: 1}}]}"], 2,
                  ["1000 x 1000 x 1000 values", "sweep.max_points"]),
    "huge_fragility": (lambda t: ["validate", FRAGILITY, "--set", "sweep.realisations=100000"], 2,
                       ["fragility_tower.yaml", "100000 realisations", "sweep.max_points"]),
    "critical_realisations_limit": (lambda t: ["validate", GROUND, "--set", "sweep.realisations=500"], 2,
                                    ["sweep.realisations", "200"]),
    "jobs_far_negative": (lambda t: ["sweep", GROUND, "-j", "-100", *SWEEP_OUT], 2, ["-j/--jobs", "-100"]),
    "slurm_task_not_a_number": (lambda t: ["sweep", GROUND, "--shard", "auto", *SWEEP_OUT], 2,
                                ["SLURM_ARRAY_TASK_ID", "'abc'"]),
    "shard_beyond_outer_values": (lambda t: ["sweep", GROUND, "--shard", "6/6", *SWEEP_OUT], 2,
                                  ["--shard 6/6", "only 5 outer values"]),
    "shard_malformed": (lambda t: ["sweep", GROUND, "--shard", "2of3", *SWEEP_OUT], 2, ["--shard", "I/N"]),
    "scheduler_file_without_address": (lambda t: ["sweep", GROUND, "--backend", "dask", "--scheduler-file",
                                                  _write(t / "sched.json", "{}"), *SWEEP_OUT], 2,
                                       ["--scheduler-file", "sched.json", "not a usable dask scheduler"]),
    "journal_garbage": (lambda t: (_journal(t, "this is not json\n"), ["sweep", GROUND, "--resume", *SWEEP_OUT])[1],
                        2, ["g.h5.journal", "not a cw journal"]),
    "journal_empty": (lambda t: (_journal(t, ""), ["sweep", GROUND, "--resume", *SWEEP_OUT])[1], 2,
                      ["g.h5.journal", "empty"]),
    "journal_record_without_id": (lambda t: (_journal(t, _real_header() + '{"seed": 1, "metrics": {}}\n'
                                                      '{"id": "x", "seed": 1, "metrics": {}}\n'),
                                             ["sweep", GROUND, "--resume", *SWEEP_OUT])[1], 2,
                                  ["g.h5.journal", "line 2", "point id"]),
    "journal_is_a_folder": (lambda t: (_journal(t, folder=True), ["sweep", GROUND, "--resume", *SWEEP_OUT])[1], 2,
                            ["g.h5.journal", "folder"]),
    "journal_of_another_config": (lambda t: (_journal(t, '{"cw_journal": 1, "config_sha256": "abc"}\n'),
                                             ["sweep", GROUND, "--resume", *SWEEP_OUT])[1], 2,
                                  ["another config", "--fresh"]),
    "journal_left_without_resume": (lambda t: (_journal(t, _real_header() + '{"id": "x", "seed": 1, "metrics": {}}\n'),
                                               ["sweep", GROUND, *SWEEP_OUT])[1], 2,
                                    ["g.h5.journal", "interrupted sweep", "1 finished points", "--resume", "--fresh"]),
    "resume_and_fresh": (lambda t: ["sweep", GROUND, "--resume", "--fresh", *SWEEP_OUT], 2, ["--resume and --fresh"]),
    "output_is_the_config": (lambda t: ["run", _write(t / "c.yaml", "seed: 3\n"), "-o", str(t / "c.yaml")], 2,
                             ["c.yaml", "overwrite an input"]),
    "sweep_output_is_the_config": (lambda t: ["sweep", _write(t / "c.yaml", Path(GROUND).read_text()), "-o",
                                              str(t / "c.yaml"), "--no-progress"], 2, ["overwrite an input"]),
    "output_is_a_device": (lambda t: ["run", GROUND, "-o", "/dev/null"], 2, ["/dev/null", "not a regular file"]),
    "output_is_a_folder": (lambda t: ["run", GROUND, "-o", str(t)], 2, ["output path is a folder"]),
    # a trailing separator names a folder: it was written as a file of the folder's name (part 15)
    "output_ends_in_a_separator": (lambda t: ["run", GROUND, "-o", f"{t}/new/"], 2,
                                   ["new/: output path names a folder, not a file"]),
    "sweep_output_ends_in_a_separator": (lambda t: ["sweep", GROUND, "-o", f"{t}/out/", "--no-progress"], 2,
                                         ["out/", "names a folder"]),
    "merge_output_is_a_part": (lambda t: ["merge", _write(t / "p.h5", "x"), "-o", str(t / "p.h5")], 2,
                               ["overwrite an input"]),
    "set_without_equals": (lambda t: ["validate", GROUND, "--set", "vehicle.speed"], 2, ["--set", "dotted.path=value"]),
    "set_unknown_key": (lambda t: ["validate", GROUND, "--set", "vehicle.sped=3"], 2, ["'vehicle.sped' is not a config key"]),
    "backend_unknown": (lambda t: ["sweep", GROUND, "--backend", "mpi", *SWEEP_OUT], 2, ["--backend", "mpi"]),
    "config_is_a_folder": (lambda t: ["validate", str(t / "out")], 2, ["is a folder"]),
    "unknown_vehicle_preset": (lambda t: ["validate", GROUND, "--set", "vehicle.source=bus_9000"], 2,
                               ["vehicle.source", "bus_9000"]),
    "bad_speed_unit": (lambda t: ["validate", GROUND, "--set", "vehicle.speed=80 knots"], 2,
                       ["vehicle.speed", "knots"]),
    "gust_window_without_gust": (lambda t: ["validate", GROUND, "--set", "wind.gust=null"], 2,
                                 ["assessment.window", "wind.gust is null"]),
    "negative_duration": (lambda t: ["validate", GROUND, "--set", "simulation.duration=-1"], 2,
                          ["simulation.duration", "greater than 0"]),
    "show_missing_file": (lambda t: ["show", str(t / "none.h5")], 2, ["none.h5", "not found"]),
    "show_not_hdf5": (lambda t: ["show", _write(t / "x.h5", "plain text")], 2, ["x.h5", "not an HDF5 file"]),
    "merge_not_a_shard": (lambda t: ["merge", _write(t / "x.h5", "plain text"), "-o", f"{t}/out/m.h5"], 2,
                          ["x.h5"]),
    "sweep_without_sweep_section": (lambda t: ["sweep", _write(t / "n.yaml", "seed: 3\n"), *SWEEP_OUT], 2,
                                    ["n.yaml", "no 'sweep:' section"]),
    "deviation_reference_unknown": (lambda t: ["validate", GROUND, "--set", "assessment.deviation_reference=tower"], 2,
                                    ["assessment.deviation_reference"]),
    "band_inverted": (lambda t: ["validate", GROUND, "--set", "sweep.band=[0.9, 0.1]"], 2, ["band"]),
    "trim_gain_negative": (lambda t: ["validate", GROUND, "--set", "driver.trim_gain=-1"], 2, ["driver.trim_gain"]),
}


@pytest.mark.parametrize("case", sorted(CASES), ids=sorted(CASES))
def test_bad_input(case, tmp_path, monkeypatch):
    setup, code, words = CASES[case]
    (tmp_path / "out").mkdir(exist_ok=True)
    if case == "slurm_task_not_a_number":
        monkeypatch.setenv("SLURM_ARRAY_TASK_ID", "abc")
    argv = [a.replace("{out}", str(tmp_path / "out")) for a in setup(tmp_path)]
    before = {p for p in tmp_path.rglob("*")}
    res = CliRunner().invoke(app, argv)
    assert res.exit_code == code, (case, res.exit_code, res.output)
    assert isinstance(res.exception, SystemExit), f"{case}: an exception escaped: {res.exception!r}"
    assert "Traceback" not in res.output, res.output
    for w in words:
        assert w in res.output, (case, w, res.output)
    # no output, no journal, no temporary file left behind
    after = {p for p in tmp_path.rglob("*")}
    assert after == before, f"{case}: left {sorted(map(str, after - before))}"


def test_bad_input_table_covers_every_class():
    assert len(CASES) >= 45


def test_switching_a_union_kind_drops_the_other_kinds_keys(tmp_path):
    res = CliRunner().invoke(app, ["validate", GROUND, "--set", "road.kind=smooth"])
    assert res.exit_code == 0, res.output
    res = CliRunner().invoke(app, ["config", "show", GROUND, "--set", "road.kind=plane", "--set", "road.width=4.0"])
    assert res.exit_code == 0, res.output
    assert "kind: plane" in res.output and "width: 4.0" in res.output


def test_more_jobs_than_cores_warns(tmp_path):
    n = (os.cpu_count() or 1) + 2
    res = CliRunner().invoke(app, ["sweep", GROUND, "-j", str(n), "--set", "sweep.outer.values=[30]", "--set",
                                   "sweep.realisations=1", "--set",
                                   "sweep.vehicle_speed={start: 60 km/h, stop: 80 km/h, step: 20 km/h}",
                                   "-o", str(tmp_path / "g.h5"), "--no-progress"])
    assert res.exit_code == 0, res.output
    assert "more workers than the" in res.output


def test_resume_without_a_journal_says_so(tmp_path):
    res = CliRunner().invoke(app, ["sweep", GROUND, "--resume", "--set", "sweep.outer.values=[30]", "--set",
                                   "sweep.realisations=1", "--set",
                                   "sweep.vehicle_speed={start: 60 km/h, stop: 80 km/h, step: 20 km/h}",
                                   "-o", str(tmp_path / "g.h5"), "--no-progress"])
    assert res.exit_code == 0, res.output
    assert "no journal at" in res.output and "resumed 0 points" not in res.output


def test_a_bad_numba_thread_count_is_named_not_a_traceback():
    """NUMBA_NUM_THREADS=0 ended every kernel command in Numba's traceback (part 15)."""
    import subprocess
    import sys

    for value in ("0", "two", "-1"):
        res = subprocess.run([sys.executable, "-m", "crosswind_cli.cli", "validate", GROUND], capture_output=True,
                             text=True, env=dict(os.environ, NUMBA_NUM_THREADS=value), timeout=120)
        assert res.returncode == 2, res.stderr
        assert "NUMBA_NUM_THREADS" in res.stderr and "Traceback" not in res.stderr
