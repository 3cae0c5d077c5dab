"""`cw bridge modes`: the default bridge's modes, JSON output, the HDF5 file, bad input."""

from __future__ import annotations

import json

import h5py
from typer.testing import CliRunner

from crosswind_cli.bridge.modes import MODE_TYPES
from crosswind_cli.cli.app import app
from tests.conftest import CONFIGS


def test_bridge_modes_json_and_file(tmp_path):
    out = tmp_path / "modes.h5"
    res = CliRunner().invoke(app, ["bridge", "modes", str(CONFIGS / "bridge.yaml"), "-n", "12", "--json", "-o", str(out)])
    assert res.exit_code == 0, res.output
    rows = json.loads(res.stdout)
    assert [r["index"] for r in rows] == list(range(1, 13))
    assert all(r["type"] in MODE_TYPES for r in rows)
    freqs = [r["frequency_hz"] for r in rows]
    assert freqs == sorted(freqs) and freqs[0] > 0.05
    kinds = {r["type"] for r in rows}
    assert {"lateral", "vertical"} <= kinds
    with h5py.File(out) as f:
        assert f.attrs["kind"] == "modes"
        assert f["modes/frequency_hz"].attrs["units"] == "Hz"
        assert f["deck_shapes/vertical"].shape[0] == 12


def test_bridge_modes_needs_a_bridge(tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("wind: {gust: null}\nassessment: {window: all}\n")
    res = CliRunner().invoke(app, ["bridge", "modes", str(cfg), "-o", str(tmp_path / "m.h5")])
    assert res.exit_code == 2
    assert "bridge" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "m.h5").exists()


def test_run_bridge_alone(tmp_path):
    out = tmp_path / "b.h5"
    res = CliRunner().invoke(app, ["run", str(CONFIGS / "bridge_buffeting.yaml"), "-o", str(out),
                                   "--set", "simulation.duration=20", "--set", "bridge.time_step=0.005"])
    assert res.exit_code == 0, res.output
    with h5py.File(out) as f:
        assert f.attrs["kind"] == "bridge_run"
        g = f["bridge"]
        for name, unit in (("t", "s"), ("midspan_lateral", "m"), ("midspan_vertical", "m"), ("midspan_torsion", "rad")):
            assert g[name].attrs["units"] == unit
        assert g["midspan_vertical"].shape == g["t"].shape
        assert g.attrs["rms_midspan_vertical"] > 0


def test_bridge_export_opensees_script(tmp_path):
    out = tmp_path / "model.py"
    res = CliRunner().invoke(app, ["bridge", "export", str(CONFIGS / "bridge.yaml"), "--format", "opensees",
                                   "-n", "5", "-o", str(out)])
    assert res.exit_code == 0, res.output
    text = out.read_text()
    assert "import openseespy.opensees" in text and "eigen" in text and "FREQ" in text
    compile(text, str(out), "exec")  # a valid Python script
    bad = CliRunner().invoke(app, ["bridge", "export", str(CONFIGS / "bridge.yaml"), "--format", "sap2000",
                                   "-o", str(tmp_path / "x.py")])
    assert bad.exit_code == 2 and "--format" in bad.output
    assert not (tmp_path / "x.py").exists()


def test_wind_of_the_bridge_alone_is_the_field_its_run_sees(tmp_path):
    """`cw wind` of a config without a vehicle (part 15: an AttributeError) writes the field
    along the deck that the bridge's run is loaded by."""
    import numpy as np

    from crosswind_cli import Case
    from crosswind_cli.bridge.buffeting import bridge_wind_field, modes_for
    from crosswind_cli.results.reading import read_file

    out = tmp_path / "w.h5"
    argv = ["wind", str(CONFIGS / "bridge_buffeting.yaml"), "-o", str(out), "--set", "simulation.duration=20"]
    res = CliRunner().invoke(app, argv)
    assert res.exit_code == 0, res.output
    case = Case.from_file(CONFIGS / "bridge_buffeting.yaml", ["simulation.duration=20"])
    modes = modes_for(case.config, case.base_dir)
    wind = read_file(out).groups["wind"].arrays
    assert wind["x"][-1] - wind["x"][0] >= modes.deck_x[-1] - modes.deck_x[0] - 1e-9
    assert wind["t"][-1] >= case.config.run_duration()
    assert np.array_equal(wind["u"], bridge_wind_field(case.config, case.config.seed, modes).u)
