"""Traffic checked before it runs (part 15): everything a traffic config decides is refused by
`cw validate` and at the start of `cw run` (exit 2, one message naming the file and the key, no
traceback, no output), before any bridge mode is solved, wind field or road generated; a
traffic type's own coefficient sets validated as `vehicle.source`'s are; impossible traffic
(two vehicles in one place, one driving through another, overlapping lanes, a lane off the
deck) refused; mix shares normalised without overflow; and `cw run`'s progress on stderr.

The configs are tiny (the 40 m beam of the traffic CLI tests, 10 modes, a few seconds); the
"no expensive work" guarantee is tested by sentinels in the process (the bridge's modes, the
wind field, the roads and the bridge's arrays raise if reached), not by timing."""

from __future__ import annotations

import copy
import io
import os
import re
import subprocess
import sys
import warnings
from datetime import UTC, datetime, timedelta
from pathlib import Path

import numpy as np
import pytest
import yaml

from tests.cli.test_traffic_cli import beam_traffic
from tests.conftest import CONFIGS

CW = [sys.executable, "-m", "crosswind_cli.cli"]
TRAFFIC = CONFIGS / "bridge_traffic.yaml"
EXPENSIVE = "expensive work before the checks"

NAN_CSV = ("name,c0,c1,c2,c3\nS,0.0028,0.066,nan,0\nL,-0.15,0.09,-0.0019,1e-5\nP,-0.068,0.0059,-7.9e-5,2.2e-7\n"
           "Y,0,-0.0064,7.4e-5,-4.9e-7\nR,0,-0.0011,5.4e-6,1.3e-8\n")


def _sentinel_script(argv: list[str]) -> list[str]:
    """A cw process in which solving the bridge's modes, generating a wind field or a road and
    building the bridge's arrays raise: a config refused there was refused before any work."""
    script = (
        "import sys\n"
        "def expensive(*a, **k):\n"
        f"    raise SystemError({EXPENSIVE!r})\n"
        "import crosswind_cli.bridge.modes as m, crosswind_cli.bridge.buffeting as b\n"
        "import crosswind_cli.coupling.traffic as t, crosswind_cli.vehicle.simulate as s\n"
        "m.solve_modes = b.bridge_modes = t.modes_for = t.cached_wind_field = t.road_for = expensive\n"
        "t.bridge_arrays = s.cached_wind_field = s.build_road = expensive\n"
        "from crosswind_cli.cli.app import main\n"
        f"sys.argv = ['cw'] + {list(map(str, argv))!r}\n"
        "main()\n"
    )
    return [sys.executable, "-c", script]


def _run(cmd, env=None, stderr_file: Path | None = None) -> subprocess.CompletedProcess:
    if stderr_file is None:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=dict(os.environ, **(env or {})))
    with stderr_file.open("w") as err:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=err, text=True, timeout=600,
                              env=dict(os.environ, **(env or {})))
    proc.stderr = stderr_file.read_text()
    return proc


def _beam_config(folder: Path) -> dict:
    """The 40 m beam (deck 10 m wide) with two lanes 4 m apart and three vehicles, 5 s; beside
    it a car whose coefficient CSV holds a NaN and one whose CSV is missing."""
    car = yaml.safe_load((Path(__file__).resolve().parents[2] / "crosswind_cli/data/vehicles/car.yaml").read_text())
    (folder / "nan.csv").write_text(NAN_CSV)
    (folder / "nancar.yaml").write_text(yaml.safe_dump({**car, "aerodynamics": {"vehicle": "nan.csv"}}))
    (folder / "misscar.yaml").write_text(yaml.safe_dump({**car, "aerodynamics": {"vehicle_on_deck": "missing.csv"}}))
    return beam_traffic(folder, comfort=False)


def _stream(**lane) -> dict:
    return {"lanes": [{"lane": 1, "flow": 1500, "mix": {"car": 1.0},
                       "speed": {"mean": "72 km/h", "std": "5 km/h", "min": "60 km/h", "max": "90 km/h"}, **lane}]}


def _set(path: str, value):
    def change(cfg):
        node = cfg
        keys = path.split(".")
        for k in keys[:-1]:
            node = node.setdefault(k, {})
        node[keys[-1]] = value
    return change


def _vehicles(*vehicles):
    return _set("traffic.vehicles", list(vehicles))


# id: (change of the beam config, words the message must hold)
BAD = {
    # 1. decided from the config, formerly only at run time (or after minutes)
    "speed_without_mass": (_set("traffic.stream", _stream(speed={"mean": "80 km/h", "std": "1 km/h", "min": "100 km/h",
                                                                  "max": "110 km/h"})),
                           ["traffic.stream.lanes[0].speed", "almost no mass", "[100, 110] km/h"]),
    "memory_too_small": (_set("traffic.max_memory_gb", 1e-5), ["traffic.max_memory_gb", "GB at once", "3 vehicles"]),
    "too_many_vehicles": (lambda c: (_set("traffic.stream", _stream(flow=2500, min_headway=1.0))(c),
                                     _set("traffic.max_vehicles", 3)(c)),
                          ["traffic.max_vehicles is 3", "vehicles enter within the run"]),
    "start_after_the_run": (_vehicles({"type": "car", "lane": 1, "start_time": 5.0}),
                            ["traffic.vehicles[0].start_time", "not within the run"]),
    "bridge_time_step": (_set("bridge.time_step", 0.002), ["bridge.time_step", "must equal simulation.time_step"]),
    "approach_too_short": (_set("bridge.crossing.approach_length", 3.0),
                           ["bridge.crossing.approach_length", "shorter than the reach"]),
    "road_too_short": (_set("road.length", 64.0), ["road.length", "lengthen road.length"]),
    "wind_field_too_short": (_set("wind.turbulence", {"length": 50.0}), ["wind.turbulence", "does not cover"]),
    "time_step_unstable": (lambda c: (_set("simulation.time_step", 0.01)(c), _set("bridge.time_step", 0.01)(c)),
                           ["traffic.vehicles[0]", "simulation.time_step", "stability limit"]),
    # 2. a type's own coefficient sets, wherever the type is named
    "nan_coefficient_listed": (_vehicles({"type": "nancar.yaml", "lane": 1}),
                               ["traffic.vehicles[0].type", "nancar.yaml", "aerodynamics.vehicle.coefficients.S[2]",
                                "finite"]),
    "nan_coefficient_in_a_mix": (_set("traffic.stream", _stream(mix={"car": 1.0, "nancar.yaml": 1.0})),
                                 ["traffic.stream.lanes[0].mix", "nancar.yaml", "finite"]),
    "nan_coefficient_of_a_driver": (_set("traffic.drivers", {"nancar.yaml": {"lambda1": 0.2}}),
                                    ["traffic.drivers", "nancar.yaml", "finite"]),
    "missing_coefficient_csv": (_vehicles({"type": "misscar.yaml", "lane": 1}),
                                ["traffic.vehicles[0].type", "misscar.yaml", "aerodynamics.vehicle_on_deck",
                                 "file not found", "missing.csv"]),
    # 3. mix shares
    "infinite_share": (_set("traffic.stream", _stream(mix={"car": float("inf")})), ["mix.car", "finite"]),
    "yes_no_share": (_set("traffic.stream", _stream(mix={"car": True})), ["traffic.stream.lanes[0].mix", "yes/no"]),
    # 4. impossible traffic
    "same_start_same_speed": (_vehicles({"type": "car", "lane": 1, "speed": "72 km/h"},
                                        {"type": "car", "lane": 1, "speed": "72 km/h"}),
                              ["traffic.vehicles[1]", "0 s after traffic.vehicles[0]", "1.5 s", "start_time"]),
    "enters_on_a_slow_lorry": (_vehicles({"type": "two_axle_lorry", "lane": 1, "speed": "30 km/h"},
                                         {"type": "car", "lane": 1, "speed": "200 km/h", "start_time": 0.3}),
                               ["traffic.vehicles[1]", "0.3 s after traffic.vehicles[0]", "keep their speed"]),
    "drives_through_a_slow_lorry": (_vehicles({"type": "two_axle_lorry", "lane": 1, "speed": "30 km/h"},
                                              {"type": "car", "lane": 1, "speed": "200 km/h", "start_time": 2.0}),
                                    ["traffic.vehicles[1]", "2 s behind traffic.vehicles[0]", "200 km/h",
                                     "against its 30 km/h", "would come within 1.5 s of it", "into its road"]),
    "catches_up_on_the_exit": (_vehicles({"type": "car", "lane": 2, "speed": "60 km/h"},
                                         {"type": "car", "lane": 2, "speed": "70 km/h", "start_time": 1.6}),
                               ["traffic.vehicles[1]", "lane 2", "would come within"]),
    "opposite_lanes_at_one_offset": (_set("traffic.lanes", [{"offset": -2.0, "direction": "forward"},
                                                            {"offset": -2.0, "direction": "backward"}]),
                                     ["traffic.lanes[0].offset, traffic.lanes[1].offset", "0 m apart", "overlap"]),
    "lanes_too_close": (_set("traffic.lanes", [{"offset": -2.0, "direction": "forward"},
                                               {"offset": -0.5, "direction": "forward"}]),
                        ["traffic.lanes[0].offset, traffic.lanes[1].offset", "1.5 m apart", "less than 2.5"]),
    "lane_off_the_deck": (_set("traffic.lanes", [{"offset": -2.0, "direction": "forward"},
                                                 {"offset": 40.0, "direction": "backward"}]),
                          ["traffic.lanes[1].offset", "40 m", "beyond the deck's edge at 5 m", "beam.yaml 10 m"]),
    "lorry_over_the_edge": (_set("traffic.lanes", [{"offset": -4.0, "direction": "forward"},
                                                   {"offset": 2.0, "direction": "backward"}]),
                            ["traffic.lanes[0].offset", "two_axle_lorry", "half-width 1.30 m"]),
}


@pytest.fixture(scope="module")
def bad_configs(tmp_path_factory) -> tuple[Path, dict[str, Path]]:
    folder = tmp_path_factory.mktemp("bad")
    base = _beam_config(folder)
    paths = {}
    for name, (change, _) in BAD.items():
        cfg = copy.deepcopy(base)
        change(cfg)
        paths[name] = folder / f"{name}.yaml"
        paths[name].write_text(yaml.safe_dump(cfg))
    return folder, paths


def test_validate_refuses_every_bad_traffic_config_without_work(bad_configs):
    """One `cw validate` of all bad configs (in a process where any expensive work raises):
    exit 2, each config's own line naming its file, key and problem, no traceback."""
    folder, paths = bad_configs
    names = sorted(paths)
    proc = _run(_sentinel_script(["validate", *(paths[n] for n in names)]))
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr and EXPENSIVE not in proc.stderr, proc.stderr
    assert f"{len(names)} of {len(names)} configs are not valid" in proc.stderr, proc.stderr
    lines = {n: [ln for ln in proc.stderr.splitlines() if ln.startswith(f"error: {paths[n]}: ")] for n in names}
    for name in names:
        assert len(lines[name]) == 1, (name, proc.stderr)
        for word in BAD[name][1]:
            assert word in lines[name][0], (name, word, lines[name][0])


@pytest.mark.parametrize("name", sorted(BAD), ids=sorted(BAD))
def test_run_refuses_at_its_start_writing_nothing(bad_configs, name):
    """`cw run` refuses the same config before any work: exit 2, the message, no output."""
    folder, paths = bad_configs
    out = folder / "out" / f"{name}.h5"
    out.parent.mkdir(exist_ok=True)
    proc = _run(_sentinel_script(["run", paths[name], "-o", out]))
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr and EXPENSIVE not in proc.stderr, proc.stderr
    assert proc.stderr.startswith(f"error: {paths[name]}: "), proc.stderr
    for word in BAD[name][1]:
        assert word in proc.stderr, (name, word, proc.stderr)
    assert list(out.parent.iterdir()) == []  # no output, lock or temporary file


def test_the_sentinels_are_reached_by_a_good_run(bad_configs):
    """(The sentinels work: a good config's run reaches them once its checks pass.)"""
    folder, _ = bad_configs
    good = folder / "good.yaml"
    good.write_text(yaml.safe_dump(_beam_config(folder)))
    proc = _run(_sentinel_script(["run", good, "-o", folder / "good.h5", "-q"]))
    assert proc.returncode != 0 and EXPENSIVE in proc.stderr, proc.stderr
    proc = _run(_sentinel_script(["validate", good]))
    assert proc.returncode == 0 and "ok (traffic, 3 vehicles on 2 lanes, 5000 steps" in proc.stdout, proc.stderr


def test_the_example_and_a_huge_traffic_validate_without_work(tmp_path):
    """configs/bridge_traffic.yaml validates with its plan (139 vehicles) and 8000 vehicles
    (an hour of 2000 vehicles/h per lane) are refused for their memory, both without solving
    the bridge or generating its wind (formerly: minutes at 1.3 GB, then the refusal)."""
    proc = _run(_sentinel_script(["validate", TRAFFIC]))
    assert proc.returncode == 0, proc.stderr
    assert re.search(r"ok \(traffic, 139 vehicles on 4 lanes, 120000 steps, histories at most [\d.]+ GB", proc.stdout)
    cfg = yaml.safe_load(TRAFFIC.read_text())
    cfg["simulation"]["duration"] = 3600.0
    cfg["traffic"]["max_vehicles"] = 10000
    for lane in cfg["traffic"]["stream"]["lanes"]:
        lane["flow"] = 2000
    path = tmp_path / "huge.yaml"
    path.write_text(yaml.safe_dump(cfg))
    proc = _run(_sentinel_script(["validate", path]))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr
    assert re.search(r"huge\.yaml: traffic\.max_memory_gb: the vehicles' histories would take [\d.]+ GB at once "
                     r"\(80\d\d vehicles", proc.stderr), proc.stderr


def test_huge_shares_are_relative_weights(tmp_path):
    """Shares of 1e308 and 1e308 are half and half (divided by their largest first), with no
    numpy overflow warning; the plan is that of shares 1 and 1."""
    from crosswind_cli.case import Case
    from crosswind_cli.coupling.traffic import check_traffic

    cfg = _beam_config(tmp_path)
    cfg["traffic"]["vehicles"] = []
    cfg["traffic"]["stream"] = _stream(mix={"car": 1e308, "van": 1e308}, flow=2000, min_headway=1.0)
    cfg["simulation"]["duration"] = 30.0
    cfg["road"]["length"] = 512.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        huge = check_traffic(Case.from_dict(cfg, base_dir=tmp_path).config, 7, tmp_path).plans
    cfg["traffic"]["stream"]["lanes"][0]["mix"] = {"car": 1.0, "van": 1.0}
    ones = check_traffic(Case.from_dict(cfg, base_dir=tmp_path).config, 7, tmp_path).plans
    assert [p.type for p in huge] == [p.type for p in ones] and {p.type for p in huge} == {"car", "van"}
    path = tmp_path / "huge_shares.yaml"
    path.write_text(yaml.safe_dump({**cfg, "traffic": {**cfg["traffic"], "stream": _stream(
        mix={"car": 1e308, "van": 1e308})}}))
    proc = _run([*CW, "validate", path])
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr


# ---- the stream makes room for listed vehicles -----------------------------------------------

def test_a_stream_makes_room_for_the_listed_vehicles_of_its_lane():
    """A listed vehicle in a streamed lane keeps its speed; the stream's vehicles that would
    come within min_headway of it are left out, those behind it platoon; the other lanes, and
    a lane without listed vehicles, draw exactly as before."""
    from crosswind_cli.traffic.stream import LaneStream, generate_stream

    lane = LaneStream(flow=1000.0, speed_mean=22.0, speed_std=3.0, speed_min=15.0, speed_max=30.0,
                      mix={"car": 1.0}, min_headway=1.5)
    road = 1700.0
    free = generate_stream([lane, lane], 900.0, road, seed=3, keys=[1, 2])
    fixed = [(100.0, 22.0), (300.0, 29.0), (301.5, 29.0)]
    made = generate_stream([lane, lane], 900.0, road, seed=3, keys=[1, 2], fixed=[fixed, []])
    for f in ("entry_time", "speed", "vehicle_type", "platooned"):  # lane 2 untouched
        np.testing.assert_array_equal(getattr(made, f)[made.lane == 1], getattr(free, f)[free.lane == 1])
    kept = list(zip(made.entry_time[made.lane == 0], made.speed[made.lane == 0], strict=True))
    assert 0 < len(free.entry_time[free.lane == 0]) - len(kept) < 20  # a few left out, not the lane emptied
    everyone = sorted(kept + fixed)
    for (t0, v0), (t1, v1) in zip(everyone, everyone[1:], strict=False):
        assert t1 - t0 >= 1.5 - 1e-9 and t1 + road / v1 >= t0 + road / v0 + 1.5 - 1e-9
    behind = made.platooned[made.lane == 0] & (made.entry_time[made.lane == 0] > 100.0)
    assert behind.any()


def test_a_listed_probe_in_a_streamed_lane_is_planned_and_passes(tmp_path):
    """The traffic study's probe (a listed lorry in Lane 1 among its stream) passes the checks:
    every pair of a lane keeps its headway all along the road."""
    from crosswind_cli.case import Case
    from crosswind_cli.coupling.traffic import check_traffic, road_length_of

    cfg = yaml.safe_load(TRAFFIC.read_text())
    cfg["traffic"]["vehicles"] = [{"type": "two_axle_lorry", "lane": 1, "speed": "80 km/h", "start_time": 60.0}]
    case = Case.from_dict(cfg, base_dir=CONFIGS).config
    checked = check_traffic(case, case.seed, CONFIGS)
    lane1 = [p for p in checked.plans if p.lane == 1]
    assert sum(p.source == "list" for p in lane1) == 1
    road = road_length_of(case, checked.deck_length)
    for a, b in zip(lane1, lane1[1:], strict=False):
        h0 = b.entry_time - a.entry_time
        assert h0 >= 1.5 - 1.001e-3 and h0 + road * (1 / b.speed - 1 / a.speed) >= 1.5 - 1.001e-3


def test_lanes_without_traffic_are_not_checked(tmp_path):
    """Only lanes that carry traffic must lie on the deck and apart: an unused lane is no
    vehicle's."""
    from crosswind_cli.case import Case

    cfg = _beam_config(tmp_path)
    cfg["traffic"]["lanes"].append({"offset": 40.0, "direction": "backward"})
    assert Case.from_dict(cfg, base_dir=tmp_path).check().startswith("traffic, 3 vehicles on 2 lanes")


# ---- progress of `cw run` --------------------------------------------------------------------

STAMP = r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d[+-]\d\d:\d\d"
LINE = re.compile(rf"^{STAMP} cw run: (.*)$")


def test_run_progress_lines_in_a_redirected_log(tmp_path):
    """A traffic `cw run` with stderr to a file: stamped lines from the start to the end and a
    summary; --no-progress keeps only the summary, -q nothing (no timing is asserted)."""
    path = tmp_path / "t.yaml"
    cfg = _beam_config(tmp_path)
    cfg["simulation"]["duration"] = 11.0  # three chunks of steps
    path.write_text(yaml.safe_dump(cfg))
    proc = _run([*CW, "run", path, "-o", tmp_path / "a.h5"], env={"CW_PROGRESS_INTERVAL": "0.001"},
                stderr_file=tmp_path / "log.txt")
    assert proc.returncode == 0, proc.stderr
    lines = []
    for line in proc.stderr.splitlines():
        m = LINE.match(line)
        assert m, f"not a timestamped progress line: {line!r}"
        lines.append(m.group(1))
    assert re.fullmatch(r"started, 0/11000 steps \(0%\), 0/11 s simulated, \? steps/s, elapsed \d:\d\d:\d\d",
                        lines[0]), lines[0]
    counts = [int(m.group(1)) for t in lines if (m := re.match(r"(\d+)/11000 steps", t))]
    assert counts == sorted(counts) and counts[-1] == 11000 and 5000 in counts
    assert re.fullmatch(r"11000/11000 steps \(100%\), 11/11 s simulated, [\d.e+]+ steps/s, elapsed \d:\d\d:\d\d",
                        lines[-2]), lines[-2]
    assert re.fullmatch(r"done: 11000 steps \(11 s simulated\), wall time \d:\d\d:\d\d \([\d.e+]+ steps/s\)",
                        lines[-1]), lines[-1]
    assert "wrote" in proc.stdout and "cw run" not in proc.stdout
    proc = _run([*CW, "run", path, "-o", tmp_path / "b.h5", "--no-progress"], env={"CW_PROGRESS_INTERVAL": "0.001"},
                stderr_file=tmp_path / "log2.txt")
    assert proc.returncode == 0 and proc.stderr.startswith("cw run: done: 11000 steps (11 s simulated), wall time ")
    assert proc.stderr.count("\n") == 1, proc.stderr
    proc = _run([*CW, "run", path, "-o", tmp_path / "c.h5", "-q"], env={"CW_PROGRESS_INTERVAL": "0.001"},
                stderr_file=tmp_path / "log3.txt")
    assert proc.returncode == 0 and proc.stderr == "" and "wrote" in proc.stdout


def test_run_progress_text_with_a_fake_clock():
    from crosswind_cli.cli.progress import RunProgress

    clock = [1000.0]
    start = datetime(2025, 6, 1, 12, 0, tzinfo=UTC)
    stream = io.StringIO()
    bar = RunProgress("lines", 0.001, stream=stream, interval=30.0, clock=lambda: clock[0],
                      now=lambda: start + timedelta(seconds=clock[0] - 1000.0), heartbeat=False)
    assert stream.getvalue() == ""  # nothing before the run's first call (a refused config: only the error)
    bar.steps(0, 120000)
    clock[0] += 60.0  # the set-up (modes, wind field) and the first chunk
    bar.steps(5000, 120000)
    clock[0] += 10.0
    bar.steps(10000, 120000)  # 500 steps/s since the first chunk: 220 s to go
    assert bar.status_text() == ("10000/120000 steps (8%), 10/120 s simulated, 500 steps/s, elapsed 0:01:10, "
                                 "ETA 0:03:40")
    clock[0] += 220.0
    bar.steps(120000, 120000)
    bar.close(object())
    out = stream.getvalue().splitlines()
    assert out[0] == "2025-06-01T12:00:00+00:00 cw run: started, 0/120000 steps (0%), 0/120 s simulated, ? steps/s, " \
                     "elapsed 0:00:00"
    assert out[-1] == "2025-06-01T12:04:50+00:00 cw run: done: 120000 steps (120 s simulated), wall time 0:04:50 " \
                      "(500 steps/s)"
    quiet = RunProgress("off", 0.001, summary=False, stream=(s2 := io.StringIO()), heartbeat=False)
    quiet.steps(0, 10)
    quiet.close(None)
    assert s2.getvalue() == ""
