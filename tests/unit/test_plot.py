"""Figures of results files (crosswind_cli.plot): one small file of every kind, built through
the library, is drawn and each PNG checked (names, PNG signature, size, not blank, no
temporary files left); bad input raises ConfigError."""

from __future__ import annotations

import copy
import sys
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")

import h5py  # noqa: E402
import numpy as np  # noqa: E402

from crosswind_cli.config.case import CaseSpec  # noqa: E402
from crosswind_cli.config.loading import ConfigError, config_sha256, resolved_yaml  # noqa: E402
from crosswind_cli.config.models import CaseConfig  # noqa: E402
from crosswind_cli.plot import plot_file  # noqa: E402
from crosswind_cli.results.files import write_road, write_run, write_sweep, write_wind  # noqa: E402
from crosswind_cli.simulation import simulate  # noqa: E402
from crosswind_cli.sweep.kinds import run_sweep  # noqa: E402
from crosswind_cli.vehicle.simulate import road_for, wind_field_for  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

# a short gust case: 2 s at a 2 ms step, the gust from 1 s to 1.5 s
BASE = {
    "seed": 11,
    "simulation": {"time_step": 0.002, "duration": 2.0, "stop_after_window": False},
    "vehicle": {"source": "two_axle_lorry", "speed": "80 km/h"},
    "driver": {"enabled": False},
    "road": {"kind": "line", "roughness_class": "B", "length": 128.0},
    "wind": {
        "from_side": "right",
        "mean_speed": 0.0,
        "gust": {"speed": 30.0, "start": 1.0, "duration": 0.5},
    },
    "aerodynamics": {"vehicle": "ground"},
    "assessment": {"window": "gust"},
}

EXPECTED = {
    "run": ["run_motions.png", "run_wheel_loads.png", "run_ltr.png"],
    "comfort_run": [
        "run_motions.png",
        "run_wheel_loads.png",
        "run_ltr.png",
        "run_spectra.png",
        "run_bands.png",
    ],
    "critical": ["accident_speed.png", "points_map.png"],
    "grid": ["points.png"],
    "comfort_grid": ["comfort_speed.png"],
    "wind": ["wind_field.png", "wind_histories.png"],
    "road": ["road_profiles.png", "road_field.png"],
}


def _raw(**changes) -> dict:
    raw = copy.deepcopy(BASE)
    for section, value in changes.items():
        if isinstance(value, dict) and isinstance(raw.get(section), dict):
            raw[section].update(value)
        else:
            raw[section] = value
    return raw


def _case(raw: dict) -> tuple[CaseConfig, str, str]:
    case = CaseConfig.model_validate(copy.deepcopy(raw))
    text = resolved_yaml(case)
    return case, text, config_sha256(text)


@pytest.fixture(scope="session")
def results_files(tmp_path_factory) -> dict[str, Path]:
    """One small results file of every kind."""
    folder = tmp_path_factory.mktemp("plot_results")
    files: dict[str, Path] = {}

    case, text, sha = _case(_raw())
    files["run"] = folder / "run.h5"
    write_run(files["run"], simulate(case), text, sha)

    raw = _raw(
        simulation={"duration": 3.0},
        road={"kind": "plane", "roughness_class": "B", "length": 128.0},
        comfort={"enabled": True, "start_distance": 5.0},
    )
    case, text, sha = _case(raw)
    files["comfort_run"] = folder / "comfort_run.h5"
    write_run(files["comfort_run"], simulate(case), text, sha)

    raw = _raw(
        simulation={"stop_after_window": True},
        sweep={
            "kind": "critical",
            "outer": {"path": "wind.gust.speed", "values": [20, 30]},
            "vehicle_speed": {"start": "60 km/h", "stop": "100 km/h", "step": "20 km/h"},
            "resolution": "10 km/h",
        },
    )
    case, text, sha = _case(raw)
    files["critical"] = folder / "critical.h5"
    write_sweep(files["critical"], run_sweep(CaseSpec(case, raw, "test", None), jobs=1), text, sha)

    raw = _raw(
        simulation={"stop_after_window": True},
        sweep={
            "kind": "grid",
            "parameters": [
                {"path": "vehicle.speed", "values": ["60 km/h", "100 km/h"]},
                {"path": "wind.gust.speed", "values": [20, 30]},
            ],
        },
    )
    case, text, sha = _case(raw)
    files["grid"] = folder / "grid.h5"
    write_sweep(files["grid"], run_sweep(CaseSpec(case, raw, "test", None), jobs=1), text, sha)

    raw = _raw(
        comfort={"enabled": True, "start_distance": 5.0},
        sweep={
            "kind": "grid",
            "parameters": [{"path": "vehicle.speed", "values": ["60 km/h", "80 km/h"]}],
        },
    )
    case, text, sha = _case(raw)
    files["comfort_grid"] = folder / "comfort_grid.h5"
    write_sweep(files["comfort_grid"], run_sweep(CaseSpec(case, raw, "test", None), jobs=1), text, sha)

    raw = _raw(
        vehicle={"speed": "60 km/h"},
        assessment={"window": "all"},
        wind={
            "from_side": "right",
            "mean_speed": 10.0,
            "gust": None,
            "turbulence": {
                "height": 3.0,
                "roughness_length": 0.05,
                "coherence_decay": 7.0,
                "spacing": 5.0,
                "time_step": 0.05,
                "length": 60.0,
                "duration": 20.0,
            },
        },
    )
    raw["simulation"] = {"time_step": 0.002, "distance": 30.0}  # 1.8 s: inside the 60 m, 20 s field
    case, text, sha = _case(raw)
    files["wind"] = folder / "wind.h5"
    write_wind(files["wind"], wind_field_for(case, case.seed), text, sha, case.seed)

    case, text, sha = _case(_raw(road={"kind": "plane", "roughness_class": "B", "length": 128.0}))
    files["road"] = folder / "road.h5"
    write_road(files["road"], road_for(case, case.seed), text, sha, case.seed)
    return files


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.startswith(".") or p.suffix != ".png")


def _check_png(path: Path) -> None:
    import matplotlib.image

    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE, f"{path.name} is not a PNG"
    assert len(data) > 20_000, f"{path.name} is suspiciously small ({len(data)} bytes)"
    image = matplotlib.image.imread(path)
    assert image.ndim == 3 and image.shape[0] >= 600 and image.shape[1] >= 1000, image.shape
    rgb = image[..., :3]
    assert float(rgb.var()) > 1e-3, f"{path.name} looks blank"
    # something besides the white background and black text: data drawn in colour
    colourful = (rgb.max(axis=-1) - rgb.min(axis=-1)) > 0.25
    assert colourful.mean() > 0.002, f"{path.name} holds hardly any coloured pixels"


@pytest.mark.parametrize("kind", list(EXPECTED))
def test_each_kind_writes_its_figures(results_files, tmp_path, kind):
    out = tmp_path / "figures" / kind  # created by plot_file
    written = plot_file(results_files[kind], out)
    assert [p.name for p in written] == EXPECTED[kind]
    assert all(p.parent == out for p in written)
    for path in written:
        _check_png(path)
    assert sorted(p.name for p in out.iterdir()) == sorted(EXPECTED[kind])
    assert _leftovers(out) == []


def test_files_record_the_kind_plotted(results_files):
    kinds = {}
    for name, path in results_files.items():
        with h5py.File(path, "r") as f:
            kinds[name] = f.attrs["kind"]
    assert (
        kinds["critical"] == "critical"
        and kinds["comfort_grid"] == "grid"
        and kinds["comfort_run"] == "run"
    )


def test_plotting_again_replaces_the_figures(results_files, tmp_path):
    first = plot_file(results_files["grid"], tmp_path)
    before = first[0].stat().st_mtime_ns
    second = plot_file(results_files["grid"], tmp_path)
    assert first == second
    assert second[0].stat().st_mtime_ns >= before
    assert _leftovers(tmp_path) == []


def test_a_failed_save_leaves_no_partial_or_temporary_file(results_files, tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    def broken(self, *args, **kwargs):
        raise RuntimeError("disk full")

    monkeypatch.setattr(Figure, "savefig", broken)
    with pytest.raises(RuntimeError, match="disk full"):
        plot_file(results_files["road"], tmp_path)
    assert list(tmp_path.iterdir()) == []


def test_a_line_road_has_profiles_but_no_field(tmp_path):
    case, text, sha = _case(_raw())
    path = tmp_path / "line_road.h5"
    write_road(path, road_for(case, case.seed), text, sha, case.seed)
    written = plot_file(path, tmp_path / "figs")
    assert [p.name for p in written] == ["road_profiles.png"]
    _check_png(written[0])


def test_a_plain_hdf5_file_is_not_a_cw_file(tmp_path):
    path = tmp_path / "other.h5"
    with h5py.File(path, "w") as f:
        f.create_dataset("x", data=np.arange(3))
    with pytest.raises(ConfigError, match="other.h5"):
        plot_file(path, tmp_path / "figs")
    assert not (tmp_path / "figs").exists()


@pytest.mark.parametrize("content", [b"not hdf5 at all\n", b""])
def test_a_file_that_is_not_hdf5_is_refused(tmp_path, content):
    path = tmp_path / "notes.h5"
    path.write_bytes(content)
    with pytest.raises(ConfigError, match="notes.h5"):
        plot_file(path, tmp_path / "figs")


def test_a_missing_file_is_refused(tmp_path):
    with pytest.raises(ConfigError, match="absent.h5"):
        plot_file(tmp_path / "absent.h5", tmp_path / "figs")


def test_a_cw_file_of_an_unknown_kind_is_refused(tmp_path):
    path = tmp_path / "odd.h5"
    with h5py.File(path, "w") as f:
        f.attrs["kind"] = "spaceship"
    with pytest.raises(ConfigError, match="odd.h5.*spaceship"):
        plot_file(path, tmp_path / "figs")


def test_a_run_file_without_its_history_is_refused(tmp_path):
    path = tmp_path / "empty_run.h5"
    with h5py.File(path, "w") as f:
        f.attrs["kind"] = "run"
    with pytest.raises(ConfigError, match="empty_run.h5.*history"):
        plot_file(path, tmp_path / "figs")


def test_missing_matplotlib_is_a_config_error(results_files, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib -> ImportError
    with pytest.raises(
        ConfigError, match=r"matplotlib is not installed: pip install 'crosswind_cli\[plot\]'"
    ):
        plot_file(results_files["run"], tmp_path)


def test_a_wind_file_missing_a_component_is_refused(tmp_path):
    path = tmp_path / "half_wind.h5"
    with h5py.File(path, "w") as f:
        f.attrs["kind"] = "wind"
        g = f.create_group("wind")
        g.create_dataset("t", data=np.arange(4.0))
        g.create_dataset("x", data=np.arange(2.0))
        g.create_dataset("u", data=np.zeros((2, 4)))
    with pytest.raises(ConfigError, match="half_wind.h5.*lacks w"):
        plot_file(path, tmp_path / "figs")


def test_bridge_modes_and_bridge_run_figures(tmp_path):
    from typer.testing import CliRunner

    from crosswind_cli.cli.app import app
    from crosswind_cli.plot import plot_file

    root = Path(__file__).resolve().parents[2]
    runner = CliRunner()
    res = runner.invoke(app, ["bridge", "modes", str(root / "configs" / "bridge.yaml"), "-n", "10",
                              "-o", str(tmp_path / "m.h5")])
    assert res.exit_code == 0, res.output
    res = runner.invoke(app, ["run", str(root / "configs" / "bridge_buffeting.yaml"), "-o", str(tmp_path / "b.h5"),
                              "--set", "simulation.duration=20", "--set", "bridge.time_step=0.01"])
    assert res.exit_code == 0, res.output
    names = {p.name for p in plot_file(tmp_path / "m.h5", tmp_path / "f")}
    names |= {p.name for p in plot_file(tmp_path / "b.h5", tmp_path / "f")}
    assert {"mode_shapes_first.png", "mode_shapes.png", "bridge_midspan.png", "bridge_spectra.png"} <= names
    for name in names:
        assert (tmp_path / "f" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
