"""Figures of a traffic run (crosswind_cli.plot.traffic, kind ``traffic_run``): two tiny runs on a
40 m beam (three vehicles of three types in both directions, 5 s), one in a light wind (two
vehicles judged, one still on the deck at the end: no verdicts, -1) and one in a storm (two
vehicles lost: they leave the lane); ``cw plot`` as a real process writes every figure, a file
without ``/traffic`` is refused (exit 2, naming the group), and a file whose stored config no
longer validates is still drawn."""

from __future__ import annotations

import pytest

pytest.importorskip("matplotlib")

import h5py  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from typer.testing import CliRunner  # noqa: E402

from crosswind_cli.cli.app import app  # noqa: E402
from crosswind_cli.errors import ConfigError  # noqa: E402
from crosswind_cli.plot import FIGURES, REQUIRED, plot_file, plot_traffic  # noqa: E402
from crosswind_cli.plot.traffic import TRAFFIC_FIGURES, WINDOWS  # noqa: E402
from tests.cli.test_cli import run_cw  # noqa: E402
from tests.cli.test_traffic_cli import beam_traffic  # noqa: E402
from tests.unit.test_plot import _check_png  # noqa: E402

FIGURE_NAMES = [
    "traffic_bridge.png",
    "bridge_spectra.png",
    "traffic_verdicts.png",
    "traffic_peaks.png",
    "traffic_along_deck.png",
    "traffic_comfort.png",
]

def _traffic_run(folder, mean_wind: float):
    folder.mkdir()
    cfg = beam_traffic(folder, n_modes=6)
    cfg["wind"]["mean_speed"] = mean_wind
    path = folder / "traffic.yaml"
    path.write_text(yaml.safe_dump(cfg))
    out = folder / "traffic.h5"
    res = CliRunner().invoke(app, ["run", str(path), "-o", str(out)])
    assert res.exit_code == 0, res.output
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict:
    """A light-wind run and a storm run (each a second or two once the kernels are compiled)."""
    root = tmp_path_factory.mktemp("plot_traffic")
    return {"calm": _traffic_run(root / "calm", 8.0), "storm": _traffic_run(root / "storm", 25.0)}


def _status(path) -> list[str]:
    with h5py.File(path) as f:
        return [s.decode() if isinstance(s, bytes) else str(s) for s in f["traffic/status"][:]]


def test_traffic_run_is_a_kind_with_figures():
    assert "traffic_run" in FIGURES and "traffic_run" in REQUIRED
    assert set(REQUIRED["traffic_run"]) == {"bridge", "traffic"}


def test_the_windows_are_those_of_the_traffic_run():
    from crosswind_cli.coupling.traffic import WINDOWS as RUN_WINDOWS

    assert WINDOWS == RUN_WINDOWS


def test_cw_plot_draws_every_figure_of_a_traffic_run(runs, tmp_path):
    out = tmp_path / "figs"
    proc = run_cw(["plot", runs["calm"], "-o", out], cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    assert [line.removeprefix("wrote ") for line in proc.stdout.splitlines()] == [str(out / n) for n in FIGURE_NAMES]
    assert sorted(p.name for p in out.iterdir()) == sorted(FIGURE_NAMES)  # no temporary files left
    for name in FIGURE_NAMES:
        _check_png(out / name)


def test_no_verdicts_are_drawn_as_such(runs):
    """The car is still on the deck when the run ends: its verdicts are -1 (grey cells, hollow
    markers where it has a peak so far, crosses where it has none)."""
    assert _status(runs["calm"])[2] == "incomplete"
    with h5py.File(runs["calm"]) as f:
        assert np.all(f["traffic/accident"][2] == -1)
    fig = plot_traffic(runs["calm"], "verdicts")
    cells = fig.axes[0].images[0].get_array()
    assert cells.shape == (3, 10)  # 3 vehicles x (deck, midspan) x 5 criteria: no vehicle reached a tower
    assert set(np.unique(cells)) == {-1, 0} and np.all(cells[2] == -1)
    texts = {t.get_text() for t in fig.axes[0].get_yticklabels()}
    assert "3 car L1 \u2192 72 km/h (incomplete)" in texts
    fig = plot_traffic(runs["calm"], "peaks")
    assert len(fig.axes) == 5 * 2
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any(t.startswith("no verdict (-1)") for t in labels)


def test_lost_vehicles_are_drawn(runs, tmp_path):
    status = _status(runs["storm"])
    assert status.count("left_lane") >= 1 and "completed" in status
    written = plot_file(runs["storm"], tmp_path / "figs")
    assert [p.name for p in written] == FIGURE_NAMES  # the lorry crossed whole: it has comfort values
    for path in written:
        _check_png(path)
    fig = plot_traffic(runs["storm"], "along_deck")
    lost = [line for line in fig.axes[0].get_lines() if line.get_marker() == "X"]
    assert len(lost) == status.count("left_lane")
    fig = plot_traffic(runs["storm"], "verdicts")
    cells = fig.axes[0].images[0].get_array()
    assert (cells == 1).any() and (cells == -1).any()
    assert any("(left the lane)" in t.get_text() for t in fig.axes[0].get_yticklabels())


def _copy(src, dst, *, skip=(), config_yaml=None):
    """A copy of a results file without the groups ``skip`` (unsealed: a new file)."""
    with h5py.File(src) as a, h5py.File(dst, "w") as b:
        for k, v in a.attrs.items():
            b.attrs[k] = v
        if config_yaml is not None:
            b.attrs["config_yaml"] = config_yaml
        for name in a:
            if name not in skip:
                a.copy(a[name], b, name=name)
    return dst


def test_a_traffic_file_without_its_traffic_group_is_refused(runs, tmp_path):
    bad = _copy(runs["calm"], tmp_path / "no_traffic.h5", skip=("traffic",))
    out = tmp_path / "figs"
    proc = run_cw(["plot", bad, "-o", out], cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert "no_traffic.h5" in proc.stderr and "/traffic group" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not out.exists()


def test_a_stored_config_that_no_longer_validates_still_draws(runs, tmp_path):
    with h5py.File(runs["calm"]) as f:
        text = f.attrs["config_yaml"]
    text = text.decode() if isinstance(text, bytes) else str(text)
    old = _copy(runs["calm"], tmp_path / "old.h5", config_yaml="a_key_of_another_cw: 1\n" + text)
    with pytest.raises(ConfigError):
        plot_traffic(old, "peaks")  # the API validates the stored config
    written = plot_file(old, tmp_path / "figs")
    assert [p.name for p in written] == FIGURE_NAMES


def test_plot_traffic_draws_into_given_axes_and_refuses_bad_requests(runs):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    assert plot_traffic(runs["calm"], "verdicts", ax=ax) is fig
    plt.close(fig)
    fig, axes = plt.subplots(4, 1)
    assert plot_traffic(runs["calm"], "bridge", ax=axes) is fig
    plt.close(fig)
    with pytest.raises(ConfigError, match="3 Axes|1 x 3"):
        plot_traffic(runs["calm"], "comfort", ax=axes)
    with pytest.raises(ConfigError, match="unknown traffic figure"):
        plot_traffic(runs["calm"], "spaghetti")
    assert set(TRAFFIC_FIGURES) == {"bridge", "verdicts", "peaks", "along_deck", "comfort"}
    plt.close("all")
