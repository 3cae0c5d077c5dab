"""PNG figures of cw results files (HDF5; layout in docs/output.md).

`plot_file` reads a file, picks the figures for its ``kind`` (run, critical, grid, wind,
road) and writes each PNG atomically into a folder. matplotlib is imported lazily, with
the non-interactive Agg backend, so that the package works without it and plots headless.

Every figure is meant to be read without the code: axes carry quantity and unit, lines a
legend, the title says what is shown and the case's key parameters (from the file's
resolved config), and the bottom line names the source file and its provenance.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..config.loading import ConfigError
from ..results.textfiles import atomic_target

FIGSIZE = (10.0, 6.0)  # in
DPI = 120

CRITERIA = ("overturning", "axle_overturning", "wheel_unloading", "course_deviation", "rotation")

WHEEL_NAMES = ("W1 front-right", "W2 rear-right", "W3 front-left", "W4 rear-left")

PATH_LABELS = {
    "vehicle.speed": "vehicle speed",
    "wind.gust.speed": "gust speed",
    "wind.mean_speed": "mean wind speed",
    "wind.vertical_speed": "vertical wind speed",
    "wind.gust.start": "gust start",
    "wind.gust.duration": "gust duration",
    "driver.lambda1": "driver gain \u03bb1",
    "driver.lambda2": "driver gain \u03bb2",
    "driver.reaction_time": "driver reaction time",
    "road.coherence_decay": "road coherence decay",
}

STYLE = {
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linestyle": "-",
    "axes.titlesize": 11,
    "axes.labelsize": 10.5,
    "legend.fontsize": 9,
    "legend.framealpha": 0.85,
    "figure.titlesize": 12.5,
    "xtick.labelsize": 9.5,
    "ytick.labelsize": 9.5,
}

MISSING_MATPLOTLIB = "matplotlib is not installed: pip install 'crosswind_cli[plot]'"


# --------------------------------------------------------------------------------------
# entry point


def plot_file(path: Path | str, out_dir: Path | str) -> list[Path]:
    """Write the PNG figures of a cw results file into a folder.

    Parameters
    ----------
    path : Path or str
        A results file written by ``cw run``, ``cw sweep``, ``cw wind`` or ``cw road``.
    out_dir : Path or str
        Folder for the figures; created when missing. Existing figures of the same
        names are replaced (each one atomically).

    Returns
    -------
    list of Path
        The figures written, in the order they were drawn.

    Raises
    ------
    ConfigError
        When matplotlib is missing, or the file cannot be read or is not a cw results
        file.
    """
    plt = _pyplot()
    path = Path(path)
    data = _read(path)
    out = Path(out_dir)
    created = not out.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        from ..results.textfiles import output_error

        raise output_error(out, exc) from None
    ctx = _Context(plt=plt, out_dir=out, source=path, data=data)
    drawers = {
        "run": _draw_run,
        "critical": _draw_critical,
        "grid": _draw_grid,
        "wind": _draw_wind,
        "road": _draw_road,
        "modes": _draw_modes,
        "bridge_run": _draw_bridge_run,
        "fragility": _draw_fragility,
    }
    with plt.rc_context(STYLE):
        try:
            drawers[data.kind](ctx)
        except KeyError as exc:  # a dataset the layout promises is missing
            raise ConfigError(f"{path}: a '{data.kind}' file without the dataset {exc}") from None
        except BaseException:
            if created and not any(out.iterdir()):
                out.rmdir()  # leave no empty folder behind
            raise
    return ctx.written


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise ConfigError(MISSING_MATPLOTLIB) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


# --------------------------------------------------------------------------------------
# reading


@dataclass
class _Group:
    """A group's datasets as arrays with their units, and its attributes."""

    arrays: dict[str, np.ndarray] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)
    attrs: dict[str, Any] = field(default_factory=dict)

    def __contains__(self, name: str) -> bool:
        return name in self.arrays

    def __getitem__(self, name: str) -> np.ndarray:
        return self.arrays[name]


@dataclass
class _Data:
    kind: str
    attrs: dict[str, Any]
    groups: dict[str, _Group]
    config: dict[str, Any]


REQUIRED = {
    "run": {
        "history": (
            "t",
            "lateral_displacement",
            "roll",
            "pitch",
            "yaw",
            "steer",
            "ltr_f",
            "ltr_r",
            "ltr_v",
            "wheel_Fz",
        )
    },
    "critical": {"critical": (), "points": ()},
    "grid": {"points": ()},
    "wind": {"wind": ("t", "x", "u", "w")},
    "road": {"road": ("x", "y", "z")},
    "modes": {"modes": ("frequency_hz", "type"), "deck_shapes": ("x", "lateral", "vertical", "torsion", "longitudinal")},
    "bridge_run": {"bridge": ("t", "midspan_lateral", "midspan_vertical", "midspan_torsion", "spectrum_f")},
    "fragility": {"fragility": ("vehicle_speed_kmh", "wind"), "points": ()},
}


def _text(value: Any) -> Any:
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.dtype.kind in "OS":
        return np.array([_text(v) for v in value.ravel()], dtype=object).reshape(value.shape)
    if isinstance(value, np.generic):
        return value.item()
    return value


def _read(path: Path) -> _Data:
    import h5py

    try:
        f = h5py.File(path, "r")
    except (OSError, ValueError) as exc:
        raise ConfigError(f"{path}: cannot read it as a cw results file (HDF5): {exc}") from None
    with f:
        kind = _text(f.attrs.get("kind"))
        if kind is None:
            raise ConfigError(f"{path}: not a cw results file (no root attribute 'kind')")
        if kind not in REQUIRED:
            raise ConfigError(
                f"{path}: cw file kind {kind!r} has no figures (known: {', '.join(REQUIRED)})"
            )
        attrs = {k: _text(v) for k, v in f.attrs.items()}
        groups: dict[str, _Group] = {}
        for gname, required in REQUIRED[kind].items():
            if gname not in f or not isinstance(f[gname], h5py.Group):
                raise ConfigError(f"{path}: a '{kind}' file without the /{gname} group")
            missing = [n for n in required if n not in f[gname]]
            if missing:
                raise ConfigError(f"{path}: /{gname} lacks {', '.join(missing)}")
        for gname, group in f.items():
            if not isinstance(group, h5py.Group):
                continue
            g = _Group(attrs={k: _text(v) for k, v in group.attrs.items()})
            for name, ds in group.items():
                if not isinstance(ds, h5py.Dataset):
                    continue
                if kind == "road" and name == "z":
                    continue  # read below, only the part drawn
                g.arrays[name] = _text(ds[()])
                g.units[name] = str(_text(ds.attrs.get("units", "")))
            groups[gname] = g
        if kind == "road":
            road = groups["road"]
            x = np.asarray(road["x"], dtype=float)
            n = int(np.searchsorted(x, x[0] + ROAD_SHOWN, side="right")) if x.size else 0
            road.arrays["z"] = np.asarray(f["road"]["z"][:, : max(n, 2)], dtype=float)
            road.units["z"] = str(_text(f["road"]["z"].attrs.get("units", "m")))
            road.attrs["z_std_all"] = float(np.std(f["road"]["z"][()]))
    config = _config(attrs.get("config_yaml"))
    return _Data(kind=kind, attrs=attrs, groups=groups, config=config)


def _config(text: Any) -> dict[str, Any]:
    if not isinstance(text, str):
        return {}
    import yaml

    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError:
        return {}
    return data if isinstance(data, dict) else {}


def _cfg(config: dict[str, Any], dotted: str, default: Any = None) -> Any:
    node: Any = config
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return default
        node = node[part]
    return default if node is None else node


# --------------------------------------------------------------------------------------
# drawing helpers


@dataclass
class _Context:
    plt: Any
    out_dir: Path
    source: Path
    data: _Data
    written: list[Path] = field(default_factory=list)

    def figure(self, nrows: int = 1, ncols: int = 1, size: tuple[float, float] = FIGSIZE, **kw):
        return self.plt.subplots(nrows, ncols, figsize=size, layout="constrained", **kw)

    def save(self, fig, name: str, title: str, subtitle: str = "") -> None:
        """Title the figure, add the provenance line and write it atomically."""
        try:
            width, height = fig.get_size_inches()
            lines = [title]
            if subtitle:
                for paragraph in subtitle.split("\n"):
                    lines += textwrap.wrap(
                        paragraph, width=int(width * 11.5), break_on_hyphens=False
                    )
            fig.suptitle("\n".join(lines), fontsize=11.5, linespacing=1.35)
            fig.text(
                0.995, 0.004, self.provenance(), ha="right", va="bottom", fontsize=7, color="0.35"
            )
            # keep a strip at the bottom free for the provenance line
            fig.get_layout_engine().set(rect=(0.0, 0.2 / height, 1.0, 1.0 - 0.2 / height))
            target = self.out_dir / name
            with atomic_target(target) as tmp:
                fig.savefig(tmp, format="png", dpi=DPI)
            self.written.append(target)
        finally:
            self.plt.close(fig)

    def provenance(self) -> str:
        a = self.data.attrs
        bits = [f"source: {self.source.name}"]
        if a.get("cw_version"):
            bits.append(f"cw {a['cw_version']}")
        if a.get("created"):
            bits.append(f"written {a['created']}")
        if a.get("seed") is not None:
            bits.append(f"seed {a['seed']}")
        if a.get("config_sha256"):
            bits.append(f"config sha256 {str(a['config_sha256'])[:12]}")
        return ", ".join(bits)


def _unit_label(unit: str) -> str:
    unit = (unit or "").strip()
    if unit in ("", "1"):
        return "-"
    return unit.replace("^2", "\u00b2").replace("^3", "\u00b3")


def _label(quantity: str, unit: str) -> str:
    return f"{quantity} [{_unit_label(unit)}]"


_FACTORS = {
    ("rad", "deg"): 180.0 / math.pi,
    ("N", "kN"): 1e-3,
    ("m", "mm"): 1e3,
    ("m/s", "km/h"): 3.6,
}


def _convert(values: np.ndarray, unit: str, target: str) -> tuple[np.ndarray, str]:
    """Values in ``target`` when the file's unit converts to it, else unchanged."""
    values = np.asarray(values, dtype=float)
    if unit == target:
        return values, unit
    factor = _FACTORS.get((unit, target))
    if factor is None:
        return values, unit
    return values * factor, target


def _num(value: float, digits: int = 3) -> str:
    return f"{float(value):.{digits}g}"


def _speed_kmh(v: Any) -> str:
    try:
        return f"{float(v) * 3.6:.0f} km/h"
    except (TypeError, ValueError):
        return str(v)


def _case_summary(
    config: dict[str, Any], skip: tuple[str, ...] = (), extra: tuple[str, ...] = ()
) -> str:
    """One line of the key parameters of a case (leaving out the swept ones)."""
    bits: list[str] = []
    if config.get("vehicle") and "vehicle.speed" not in skip:
        bits.append(
            f"vehicle {_cfg(config, 'vehicle.source', 'lorry')} at {_speed_kmh(_cfg(config, 'vehicle.speed'))}"
        )
    wind = config.get("wind") or {}
    if wind:
        w = [f"wind from the {wind.get('from_side', '?')}"]
        if "wind.mean_speed" not in skip and wind.get("mean_speed"):
            w.append(
                f"mean {_num(wind['mean_speed'])} m/s"
                + (" turbulent" if wind.get("turbulence") else "")
            )
        gust = wind.get("gust")
        if isinstance(gust, dict):
            g = "gust"
            if "wind.gust.speed" not in skip:
                g += f" {_num(gust.get('speed', 0))} m/s"
            g += f" at {_num(gust.get('start', 0))} s for {_num(gust.get('duration', 0))} s"
            w.append(g)
        bits.append(", ".join(w))
    road = config.get("road") or {}
    if road:
        kind = road.get("kind", "?")
        bits.append(
            f"road {kind}"
            + (
                f" class {road['roughness_class']}"
                if road.get("roughness_class") and kind != "smooth"
                else ""
            )
        )
    driver = config.get("driver") or {}
    if driver:
        if driver.get("enabled"):
            bits.append(
                f"driver \u03bb1 {_num(driver.get('lambda1', 0))}, \u03bb2 {_num(driver.get('lambda2', 0))}, "
                f"delay {_num(driver.get('reaction_time', 0))} s"
            )
        else:
            bits.append("no driver")
    bits.extend(extra)
    return "; ".join(bits)


def _window_note(start: float, end: float, t0: float, t1: float) -> str:
    if start <= t0 + 1e-9 and end >= t1 - 1e-9:
        return f"assessment window: the whole run ({_num(t0)}-{_num(t1, 4)} s)"
    return f"assessment window {_num(start, 4)}-{_num(end, 4)} s (shaded)"


def _shade_windows(
    ax, windows: list[tuple[float, float, str, str]], t0: float, t1: float, label: bool
) -> None:
    for start, end, text, colour in windows:
        if start <= t0 + 1e-9 and end >= t1 - 1e-9:
            continue  # the whole run: shading would only tint the plot
        ax.axvspan(start, end, color=colour, alpha=0.16, lw=0, label=text if label else None)


def _threshold(
    ax,
    value: float,
    text: str,
    symmetric: bool = True,
    always: bool = False,
    colour: str = "tab:red",
) -> None:
    """Dashed lines at +-value; only when the data come near them unless ``always``."""
    lo, hi = ax.get_ylim()
    reach = max(abs(lo), abs(hi))
    if not always and reach < 0.5 * value:
        return
    ax.axhline(value, color=colour, ls="--", lw=1.1, label=text)
    if symmetric:
        ax.axhline(-value, color=colour, ls="--", lw=1.1)


def _log_frequency_axis(ax, lo: float, hi: float) -> None:
    """A logarithmic frequency axis with plain-number ticks (0.05 ... 20)."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter

    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    ticks = [
        v for v in (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100) if lo <= v <= hi
    ]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())


def _legend(ax, **kw) -> None:
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(**kw)


# --------------------------------------------------------------------------------------
# run files


def _draw_run(ctx: _Context) -> None:
    d = ctx.data
    h = d.groups["history"]
    a = d.groups.get("assessment", _Group())
    cfg = d.config
    t = np.asarray(h["t"], dtype=float)
    t0, t1 = float(t[0]), float(t[-1])
    ws = float(a.attrs.get("window_start", t0))
    we = float(a.attrs.get("window_end", t1))
    windows = [(ws, we, f"assessment window {_num(ws, 4)}-{_num(we, 4)} s", "tab:orange")]
    comfort = d.groups.get("comfort")
    comfort_note = ""
    if comfort is not None and "window_time" in comfort.attrs:
        cs, ce = (float(v) for v in np.ravel(comfort.attrs["window_time"])[:2])
        dist = np.ravel(comfort.attrs.get("window_distance", [np.nan, np.nan]))
        windows.append(
            (
                cs,
                ce,
                f"comfort window {_num(dist[0], 4)}-{_num(dist[1], 4)} m ({_num(cs, 4)}-{_num(ce, 4)} s)",
                "tab:green",
            )
        )
        comfort_note = f"comfort window {_num(dist[0], 4)}-{_num(dist[1], 4)} m"
    thr = _cfg(cfg, "assessment.thresholds", {}) or {}
    ltr_thr = float(thr.get("ltr", 0.9))
    summary = _case_summary(cfg, extra=(_window_note(ws, we, t0, t1),))
    xlab = _label("time t", h.units.get("t", "s"))

    # motions
    panels: list[tuple[str, str, str, float | None, str]] = []
    if "wind_Y" in h:
        panels.append(("wind_Y", "lateral wind\nat the vehicle", "m/s", None, ""))
    panels += [
        (
            "lateral_displacement",
            "lateral\ndisplacement",
            "m",
            float(thr.get("lateral_deviation", 0.5)),
            "course deviation limit",
        ),
        ("roll", "roll angle\n(left up +)", "deg", None, ""),
        ("pitch", "pitch angle\n(nose down +)", "deg", None, ""),
        (
            "yaw",
            "yaw angle\n(nose left +)",
            "deg",
            math.degrees(float(thr.get("yaw", 0.2))),
            "rotation limit",
        ),
        ("steer", "front-wheel\nsteer angle", "deg", None, ""),
    ]
    fig, axes = ctx.figure(len(panels), 1, size=(10.0, 1.75 * len(panels) + 1.2), sharex=True)
    for i, (name, quantity, target, limit, limit_text) in enumerate(panels):
        ax = axes[i]
        values, unit = _convert(h[name], h.units.get(name, target), target)
        ax.plot(t, values, lw=0.9, color="tab:blue")
        ax.set_ylabel(_label(quantity, unit))
        if limit is not None:
            _threshold(ax, limit, f"{limit_text} \u00b1{_num(limit)} {_unit_label(unit)}")
        _shade_windows(ax, windows, t0, t1, label=i == 0)
        _legend(ax, loc="upper left", fontsize=8)
    axes[-1].set_xlabel(xlab)
    axes[-1].set_xlim(t0, t1)
    ctx.save(fig, "run_motions.png", "Vehicle motions and steering against time", summary)

    # wheel loads: one panel per axle, upwind and downwind wheel
    fz, unit = _convert(h["wheel_Fz"], h.units.get("wheel_Fz", "N"), "kN")
    fz = np.atleast_2d(fz)
    side = _cfg(cfg, "wind.from_side", "right")
    upwind = {0, 1} if side == "right" else {2, 3}
    wl = float(thr.get("wheel_load", 0.0)) * (1e-3 if unit == "kN" else 1.0)
    fig, axes = ctx.figure(2, 1, size=(10.0, 7.5), sharex=True, sharey=True)
    for ax, axle, wheels in ((axes[0], "front axle", (0, 2)), (axes[1], "rear axle", (1, 3))):
        for k in wheels:
            if k >= fz.shape[1]:
                continue
            role = "upwind" if k in upwind else "downwind"
            ax.plot(
                t,
                fz[:, k],
                lw=0.8,
                color="tab:blue" if k in upwind else "tab:red",
                label=f"{WHEEL_NAMES[k]} ({role})",
                alpha=0.9,
            )
        ax.axhline(
            wl,
            color="black",
            ls=":",
            lw=1.2,
            label=f"wheel unloading (F_z \u2264 {_num(wl)} {unit})",
        )
        _shade_windows(ax, windows, t0, t1, label=ax is axes[0])
        ax.set_ylabel(_label(f"{axle}: normal force F_z", unit))
        _legend(
            ax, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=4, frameon=False, fontsize=8.5
        )
    axes[-1].set_xlabel(xlab)
    axes[-1].set_xlim(t0, t1)
    note = ""
    if _cfg(cfg, "road.kind") == "line":
        note = "; road kind line: both wheel tracks ride one profile, so left and right loads coincide until the wind acts"
    ctx.save(
        fig,
        "run_wheel_loads.png",
        "Tyre normal forces of the four wheels against time",
        summary + note,
    )

    # load transfer ratios
    fig, ax = ctx.figure()
    for name, text, colour in (
        ("ltr_f", "LTR_f front axle", "tab:blue"),
        ("ltr_r", "LTR_r rear axle", "tab:green"),
        ("ltr_v", "LTR_v vehicle", "black"),
    ):
        ax.plot(
            t,
            np.asarray(h[name], dtype=float),
            lw=1.3 if name == "ltr_v" else 0.9,
            color=colour,
            label=text,
        )
    ax.set_ylim(-1.1, 1.1)
    _threshold(
        ax, ltr_thr, f"overturning limits \u00b1{_num(ltr_thr)} (vehicle and axles)", always=True
    )
    _shade_windows(ax, windows, t0, t1, label=True)
    ax.set_xlabel(xlab)
    ax.set_ylabel(_label("load transfer ratio LTR (load to the left +)", "1"))
    ax.set_xlim(t0, t1)
    _legend(ax, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=3, frameon=False, fontsize=8.5)
    ctx.save(fig, "run_ltr.png", "Load transfer ratios against time", summary)

    if comfort is not None and "spectrum_f" in comfort:
        _draw_run_comfort(ctx, comfort, _case_summary(cfg), comfort_note)
    if "bridge" in ctx.data.groups:
        _draw_bridge_run(ctx)


def _draw_run_comfort(ctx: _Context, c: _Group, summary: str, window_note: str) -> None:
    def value(name: str) -> str:
        return f"{name} = {float(c[name]):.3g} m/s\u00b2" if name in c else ""

    values = ", ".join(v for v in (value("a_wy"), value("a_wz"), value("a_v")) if v)
    category = c.attrs.get("comfort_category", "")
    head = f"ISO 2631-1 weighted r.m.s. {values}"
    cat = f"comfort: {category}" if category else ""
    sub = "\n".join(b for b in (head, "; ".join(b for b in (cat, window_note) if b), summary) if b)

    f = np.asarray(c["spectrum_f"], dtype=float)
    keep = (f >= 0.05) & (f <= 20.0)
    rows = [
        ("spectrum_ay", "seat lateral acceleration a_y", "a_y amplitude", "m/s^2", "tab:blue"),
        ("spectrum_az", "seat vertical acceleration a_z", "a_z amplitude", "m/s^2", "tab:red"),
        ("spectrum_steer", "front road-wheel steer angle", "steer amplitude", "deg", "tab:green"),
    ]
    rows = [r for r in rows if r[0] in c]
    fig, axes = ctx.figure(len(rows), 1, size=(10.0, 8.0), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (name, quantity, short, target, colour) in zip(axes, rows, strict=True):
        amp, unit = _convert(c[name], c.units.get(name, target), target)
        ax.plot(f[keep], amp[keep], lw=0.8, color=colour, label=quantity)
        ax.set_ylabel(_label(short, unit))
        ax.set_ylim(bottom=0)
        _legend(ax, loc="upper right")
    _log_frequency_axis(axes[-1], 0.05, 20.0)
    axes[-1].set_xlabel(_label("frequency", c.units.get("spectrum_f", "Hz")))
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    ctx.save(
        fig,
        "run_spectra.png",
        "Amplitude spectra at the driver's seat and of the steer angle (comfort window)",
        sub,
    )

    if "band_centres" in c:
        centres = np.asarray(c["band_centres"], dtype=float)
        fig, ax = ctx.figure()
        pos = np.arange(centres.size)
        width = 0.4
        if "band_rms_y" in c:
            ax.bar(
                pos - width / 2,
                np.asarray(c["band_rms_y"], dtype=float),
                width,
                color="tab:blue",
                label="lateral a_y",
            )
        if "band_rms_z" in c:
            ax.bar(
                pos + width / 2,
                np.asarray(c["band_rms_z"], dtype=float),
                width,
                color="tab:red",
                label="vertical a_z",
            )
        ax.set_xticks(pos, [f"{v:g}" for v in centres], rotation=60)
        ax.set_xlim(-0.7, centres.size - 0.3)
        ax.grid(False, axis="x")
        ax.set_xlabel(
            _label("one-third-octave band centre frequency", c.units.get("band_centres", "Hz"))
        )
        ax.set_ylabel(
            _label("band r.m.s. seat acceleration, unweighted", c.units.get("band_rms_y", "m/s^2"))
        )
        _legend(ax, loc="upper right")
        ctx.save(
            fig,
            "run_bands.png",
            "One-third-octave band r.m.s. of the driver-seat acceleration (comfort window)",
            sub,
        )


# --------------------------------------------------------------------------------------
# sweep files


def _swept_paths(points: _Group) -> list[str]:
    columns = [str(c) for c in np.ravel(points.attrs.get("columns", list(points.arrays)))]
    return [c for c in columns if c in points and "." in c and c != "vehicle_speed_kmh"]


def _axis_values(points: _Group, path: str) -> tuple[np.ndarray, str]:
    """Values of a swept key for an axis, and its label (vehicle speed in km/h)."""
    name = PATH_LABELS.get(path, path)
    if path == "vehicle.speed" and "vehicle_speed_kmh" in points:
        return np.asarray(points["vehicle_speed_kmh"], dtype=float), _label(name, "km/h")
    values, unit = np.asarray(points[path], dtype=float), points.units.get(path, "")
    return values, _label(name, unit)


def _value_text(path: str, value: float, unit: str) -> str:
    name = PATH_LABELS.get(path, path)
    if path == "vehicle.speed" and unit == "m/s":
        return f"{name} {value * 3.6:.4g} km/h"
    return f"{name} {value:.4g} {_unit_label(unit)}".rstrip(" -")


def _criterion_labels(config: dict[str, Any]) -> dict[str, str]:
    thr = _cfg(config, "assessment.thresholds", {}) or {}
    ltr = _num(thr.get("ltr", 0.9))
    return {
        "overturning": f"overturning (|LTR_v| > {ltr})",
        "axle_overturning": f"axle overturning (|LTR_f| or |LTR_r| > {ltr})",
        "wheel_unloading": f"wheel unloading (a wheel load \u2264 {_num(thr.get('wheel_load', 0.0))} N)",
        "course_deviation": f"course deviation (lateral > {_num(thr.get('lateral_deviation', 0.5))} m)",
        "rotation": f"rotation (|yaw| > {_num(thr.get('yaw', 0.2))} rad)",
    }


CRITERION_STYLE = {
    "overturning": ("tab:red", "o", 13),
    "axle_overturning": ("tab:orange", "s", 10),
    "wheel_unloading": ("tab:purple", "D", 7.5),
    "course_deviation": ("tab:blue", "^", 7),
    "rotation": ("tab:green", "v", 6),
}


def _draw_critical(ctx: _Context) -> None:
    from matplotlib.lines import Line2D

    d = ctx.data
    c = d.groups["critical"]
    points = d.groups["points"]
    outer_path = str(c.attrs.get("outer_path", "wind.gust.speed"))
    outer_name = (
        "gust_speed" if outer_path == "wind.gust.speed" and "gust_speed" in c else outer_path
    )
    if outer_name not in c:
        raise ConfigError(f"{ctx.source}: /critical lacks the outer values '{outer_name}'")
    x = np.asarray(c[outer_name], dtype=float)
    x_label = _label(PATH_LABELS.get(outer_path, outer_path), c.units.get(outer_name, ""))
    criteria = _critical_criteria(c)
    labels = _criterion_labels(d.config)
    stage = np.asarray(points.arrays.get("stage", np.array(["grid"] * len(x))), dtype=object)
    kmh = np.asarray(
        points.arrays.get(
            "vehicle_speed_kmh",
            np.asarray(points.arrays.get("vehicle.speed", []), dtype=float) * 3.6,
        ),
        dtype=float,
    )
    grid_kmh = kmh[stage == "grid"] if kmh.size == stage.size and np.any(stage == "grid") else kmh
    v_lo = float(np.nanmin(grid_kmh)) if grid_kmh.size else np.nan
    v_hi = float(np.nanmax(grid_kmh)) if grid_kmh.size else np.nan
    resolution = _cfg(d.config, "sweep.resolution")
    summary = _case_summary(
        d.config,
        skip=("vehicle.speed", outer_path),
        extra=(
            f"speeds {v_lo:.0f}-{v_hi:.0f} km/h searched"
            + (f", bisected to {float(resolution) * 3.6:.3g} km/h" if resolution else ""),
        ),
    )

    pad = max(5.0, 0.06 * (v_hi - v_lo)) if np.isfinite(v_lo) else 5.0
    fig, ax = ctx.figure(size=(10.0, 7.5))
    any_start = any_none = any_nonmono = False
    n_real = int(c.attrs.get("realisations", 1))
    lost_speed = (np.asarray(c["accident_vehicle_speed_lost"], dtype=float) if "accident_vehicle_speed_lost" in c
                  else np.full(x.size, np.nan))
    if np.isfinite(lost_speed).any():
        ax.plot(x, lost_speed, color="black", ls="none", marker="X", ms=11, zorder=20,
                label="lost before the window from this speed (leaves its lane; no verdict above it)")
    for k, crit in enumerate(criteria):
        colour, marker, size = CRITERION_STYLE.get(crit, (f"C{k}", "o", 6))
        y = np.asarray(c[f"accident_vehicle_speed_{crit}"], dtype=float)
        status = np.asarray(
            c.arrays.get(f"status_{crit}", np.array(["found"] * y.size)), dtype=object
        )
        nonmono = np.asarray(c.arrays.get(f"non_monotone_{crit}", np.zeros(y.size)), dtype=float)
        label = labels.get(crit, crit.replace("_", " "))
        if np.all(np.isnan(y)):
            label += ": no failure in the range at any value"
        elif np.any(np.isnan(y)):
            label += ": none in range at some values"
        z = 3 + k  # the larger markers below, so coinciding ones stay visible
        if f"accident_vehicle_speed_{crit}_low" in c:
            _draw_band(ax, c, crit, x, colour, v_hi + 0.55 * pad)
        ax.plot(
            x,
            y,
            color=colour,
            lw=1.6,
            marker=marker,
            ms=size,
            mfc="none",
            mew=1.8,
            label=label,
            zorder=z,
        )
        start = status == "at_range_start"
        if np.any(start):
            any_start = True
            ax.plot(
                x[start],
                y[start],
                ls="none",
                marker=marker,
                ms=size,
                color=colour,
                mfc=colour,
                zorder=z,
            )
        none = np.isnan(y) & ~np.isfinite(lost_speed)  # where the vehicle is lost, 'lost' is drawn instead
        if np.any(none) and np.isfinite(v_hi):
            any_none = True
            ax.plot(
                x[none],
                np.full(none.sum(), v_hi + 0.55 * pad),
                ls="none",
                marker=marker,
                ms=size,
                mfc="none",
                mew=1.2,
                color=colour,
                alpha=0.45,
                zorder=z,
            )
        for xi, yi, nm in zip(x, y, nonmono, strict=True):
            if nm > 0 and np.isfinite(yi) and n_real == 1:  # with realisations the band shows the scatter
                any_nonmono = True
                ax.annotate(
                    "*",
                    (xi, yi),
                    xytext=(7, 3),
                    textcoords="offset points",
                    color=colour,
                    fontsize=14,
                    fontweight="bold",
                )
    if np.isfinite(v_lo):
        ax.axhspan(v_lo, v_hi, color="0.5", alpha=0.07, lw=0)
        ax.axhline(v_lo, color="0.4", ls=":", lw=1)
        ax.axhline(v_hi, color="0.4", ls=":", lw=1)
        ax.set_ylim(v_lo - pad, v_hi + pad)
    handles, texts = ax.get_legend_handles_labels()
    grey = "0.3"
    handles.append(Line2D([], [], color=grey, ls=":", lw=1))
    texts.append(f"speed range searched ({v_lo:.0f}-{v_hi:.0f} km/h)")
    if any_start:
        handles.append(Line2D([], [], ls="none", marker="o", color=grey, mfc=grey))
        texts.append(
            "filled marker: fails already at the lowest speed searched (accident speed \u2264 it)"
        )
    if any_none:
        handles.append(Line2D([], [], ls="none", marker="o", color=grey, mfc="none", alpha=0.45))
        texts.append("faint marker above the range: no failure up to the highest speed")
    if any_nonmono:
        handles.append(Line2D([], [], ls="none", marker="$*$", color=grey, ms=10))
        texts.append("*: some faster grid speeds pass again (not monotone)")
    ax.legend(
        handles,
        texts,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.11),
        ncols=2,
        fontsize=8.5,
        frameon=False,
    )
    if x.size <= 12:
        ax.set_xticks(x)
    pad_x = 0.08 * (x.max() - x.min()) if x.size > 1 else 1.0
    ax.set_xlim(x.min() - pad_x, x.max() + pad_x)
    ax.set_xlabel(x_label)
    ax.set_ylabel(
        _label(
            "accident vehicle speed",
            c.units.get(f"accident_vehicle_speed_{criteria[0]}", "km/h") if criteria else "km/h",
        )
    )
    ctx.save(
        fig,
        "accident_speed.png",
        f"Accident vehicle speed of each criterion against {PATH_LABELS.get(outer_path, outer_path)}",
        summary,
    )

    listed = [str(c.get("group")) for c in (_cfg(d.config, "sweep.comparisons") or []) if isinstance(c, dict)]
    others = [g for g in listed if g in d.groups] + sorted(
        g for g in d.groups if g.startswith("critical_") and g not in listed)
    if others:
        _draw_critical_comparison(ctx, ["critical"] + others, summary)
    _draw_points_map(ctx, points, outer_path, summary)


def _critical_criteria(c) -> list[str]:
    """The criteria of a /critical group (its 'criteria' attribute; older files: by names)."""
    if "criteria" in c.attrs:
        return [str(k) for k in np.atleast_1d(c.attrs["criteria"])]
    return [k for k in CRITERIA if f"accident_vehicle_speed_{k}" in c]


def _draw_band(ax, c, crit: str, x: np.ndarray, colour: str, none_level: float) -> None:
    """The band across realisations (low and high quantiles), 'none' drawn at ``none_level``."""
    lo = np.asarray(c[f"accident_vehicle_speed_{crit}_low"], dtype=float)
    hi = np.asarray(c[f"accident_vehicle_speed_{crit}_high"], dtype=float)
    hi = np.where(np.isnan(hi) & np.isfinite(lo), none_level, hi)
    ok = np.isfinite(lo) & np.isfinite(hi)
    if ok.any():
        ax.fill_between(x, np.where(ok, lo, np.nan), np.where(ok, hi, np.nan), color=colour, alpha=0.13, lw=0)


COMPARISON_STYLE = ("-", "--", ":", "-.")


def _draw_critical_comparison(ctx: _Context, groups: list[str], summary: str) -> None:
    """One panel per criterion: the accident speed of the main sweep and of each comparison
    (e.g. passing the tower, without the tower, the open ground: thesis Figure 8.28), with the
    band across realisations where there are several."""
    d = ctx.data
    main = d.groups["critical"]
    criteria = _critical_criteria(main)
    n = len(criteria)
    ncols = min(3, n)
    nrows = int(math.ceil(n / ncols))
    fig, axes = ctx.figure(size=(4.2 * ncols, 3.6 * nrows + 1.2), nrows=nrows, ncols=ncols)
    axes = np.atleast_1d(axes).ravel()
    labels = _criterion_labels(d.config)
    top = 0.0
    for name in groups:
        g = d.groups[name]
        for crit in criteria:
            for key in (f"accident_vehicle_speed_{crit}", f"accident_vehicle_speed_{crit}_high"):
                if key in g:
                    vals = np.asarray(g[key], dtype=float)
                    if np.isfinite(vals).any():
                        top = max(top, float(np.nanmax(vals)))
    top = top + 10.0 if top > 0 else 160.0
    for k, crit in enumerate(criteria):
        ax = axes[k]
        for j, name in enumerate(groups):
            g = d.groups[name]
            if f"accident_vehicle_speed_{crit}" not in g:
                continue
            outer_path = str(g.attrs.get("outer_path", "wind.gust.speed"))
            outer_name = "gust_speed" if outer_path == "wind.gust.speed" and "gust_speed" in g else outer_path
            x = np.asarray(g[outer_name], dtype=float)
            y = np.asarray(g[f"accident_vehicle_speed_{crit}"], dtype=float)
            colour = f"C{j}"
            label = str(g.attrs.get("label", "the main sweep" if name == "critical" else name))
            if f"accident_vehicle_speed_{crit}_low" in g:
                _draw_band(ax, g, crit, x, colour, top)
            ax.plot(x, y, color=colour, ls=COMPARISON_STYLE[j % len(COMPARISON_STYLE)], marker="o", ms=5, lw=1.6,
                    label=label if k == 0 else None)
            none = np.isnan(y)
            if "accident_vehicle_speed_lost" in g:
                # where the vehicle is lost before the window, no failure below that speed: a cross there
                lost = np.asarray(g["accident_vehicle_speed_lost"], dtype=float)
                at = none & np.isfinite(lost)
                if at.any():
                    ax.plot(x[at], lost[at], ls="none", marker="x", ms=8, mew=2, color=colour,
                            label="lost before the window from this speed (no failure below)" if k == 0 and j == 0
                            else None)
                none &= ~np.isfinite(lost)
            if none.any():
                ax.plot(x[none], np.full(none.sum(), top), ls="none", marker="o", ms=5, mfc="none", color=colour,
                        alpha=0.5)
        ax.set_title(labels.get(crit, crit.replace("_", " ")), fontsize=9)
        ax.set_ylim(0.0, top + 8.0)
        ax.set_xlabel("wind speed [m/s]")
        ax.set_ylabel("accident vehicle speed [km/h]")
        ax.grid(alpha=0.3)
    for ax in axes[n:]:
        ax.set_visible(False)
    fig.legend(loc="outside lower center", ncols=1, fontsize=8.5, frameon=False)
    ctx.save(
        fig,
        "accident_speed_comparison.png",
        "Accident vehicle speed per criterion: the main sweep against its comparisons (median and band "
        "across realisations; open markers at the top: none in range)",
        summary,
    )


def _draw_points_map(ctx: _Context, points: _Group, outer_path: str, summary: str) -> None:
    from matplotlib.lines import Line2D

    if outer_path not in points or "max_abs_ltr_v" not in points:
        return
    x, x_label = _axis_values(points, outer_path)
    if "vehicle_speed_kmh" in points:
        y, y_label = (
            np.asarray(points["vehicle_speed_kmh"], dtype=float),
            _label("vehicle speed", "km/h"),
        )
    else:
        y, y_label = _axis_values(points, "vehicle.speed")
    ltr = np.asarray(points["max_abs_ltr_v"], dtype=float)
    n = ltr.size
    stage = np.asarray(points.arrays.get("stage", np.array(["grid"] * n)), dtype=object)
    crits = [k for k in CRITERIA if k in points]
    fails = np.zeros(n, dtype=bool)
    for k in crits:
        fails |= np.asarray(points[k], dtype=bool)
    thr = float(_cfg(ctx.data.config, "assessment.thresholds.ltr", 0.9))

    fig, ax = ctx.figure()
    grid = stage == "grid"
    common = dict(c=None, cmap="RdYlGn_r", vmin=0.0, vmax=1.0, edgecolors="black", linewidths=0.8)
    sc = None
    for mask, marker, size in (
        (grid & ~fails, "o", 150),
        (grid & fails, "X", 190),
        (~grid & ~fails, "o", 30),
        (~grid & fails, "X", 40),
    ):
        if np.any(mask):
            kw = dict(common, c=ltr[mask])
            if size < 100:
                kw.update(edgecolors="0.3", linewidths=0.5)
            sc = ax.scatter(
                x[mask], y[mask], marker=marker, s=size, zorder=3 if size > 100 else 4, **kw
            )
    if sc is not None:
        cb = fig.colorbar(sc, ax=ax, pad=0.02)
        cb.set_label(_label("max |LTR_v| in the assessment window", "1"))
        cb.ax.axhline(thr, color="black", lw=2)
        ticks = sorted(
            {0.0, 0.2, 0.4, 0.6, 0.8, 1.0, thr} - {t for t in (0.8, 1.0) if abs(t - thr) < 0.06}
        )
        cb.set_ticks(ticks, labels=[f"{t:g} (limit)" if t == thr else f"{t:g}" for t in ticks])
    handles = [
        Line2D(
            [],
            [],
            ls="none",
            marker="o",
            ms=11,
            mfc="0.85",
            mec="black",
            label="coarse grid: no accident",
        ),
        Line2D(
            [],
            [],
            ls="none",
            marker="X",
            ms=12,
            mfc="0.85",
            mec="black",
            label="coarse grid: an accident (any criterion)",
        ),
    ]
    if np.any(~grid):
        handles += [
            Line2D(
                [],
                [],
                ls="none",
                marker="o",
                ms=5,
                mfc="0.85",
                mec="0.3",
                label="bisection point: no accident",
            ),
            Line2D(
                [],
                [],
                ls="none",
                marker="X",
                ms=6,
                mfc="0.85",
                mec="0.3",
                label="bisection point: an accident",
            ),
        ]
    ax.legend(
        handles=handles,
        loc="upper left",
        bbox_to_anchor=(0.0, -0.12),
        ncols=2,
        fontsize=8.5,
        frameon=False,
    )
    ux = np.unique(x)
    if ux.size <= 12:
        ax.set_xticks(ux)
    pad = 0.08 * (ux.max() - ux.min()) if ux.size > 1 else 1.0
    ax.set_xlim(ux.min() - pad, ux.max() + pad)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    names = ", ".join(k.replace("_", " ") for k in crits)
    ctx.save(
        fig,
        "points_map.png",
        "Simulated points: verdicts and max |LTR_v|",
        f"accident = any of {names}; {summary}",
    )


def _draw_grid(ctx: _Context) -> None:
    points = ctx.data.groups["points"]
    swept = _swept_paths(points)
    if not swept:
        raise ConfigError(f"{ctx.source}: /points names no swept parameter")
    if "a_v" in points:
        _draw_comfort_speed(ctx, points, swept)
    else:
        _draw_points(ctx, points, swept)


def _series_groups(points: _Group, swept: list[str]) -> list[tuple[str, np.ndarray]]:
    """(label, row indices sorted along the first swept key) per combination of the others."""
    first, others = swept[0], swept[1:]
    x, _ = _axis_values(points, first)
    n = x.size
    if not others:
        return [("", np.argsort(x, kind="stable"))]
    keys = [tuple(float(points[p][i]) for p in others) for i in range(n)]
    out = []
    for key in sorted(set(keys)):
        rows = np.array([i for i in range(n) if keys[i] == key], dtype=int)
        rows = rows[np.argsort(x[rows], kind="stable")]
        text = ", ".join(
            _value_text(p, v, points.units.get(p, "")) for p, v in zip(others, key, strict=True)
        )
        out.append((text, rows))
    return out


def _draw_points(ctx: _Context, points: _Group, swept: list[str]) -> None:
    cfg = ctx.data.config
    thr = _cfg(cfg, "assessment.thresholds", {}) or {}
    x, x_label = _axis_values(points, swept[0])
    groups = _series_groups(points, swept)
    metrics = [
        ("max_abs_ltr_v", "max |LTR_v|", "1", float(thr.get("ltr", 0.9)), "overturning limit"),
        (
            "max_lateral",
            "max lateral displacement",
            "m",
            float(thr.get("lateral_deviation", 0.5)),
            "course deviation limit",
        ),
        (
            "max_abs_yaw",
            "max |yaw angle|",
            "deg",
            math.degrees(float(thr.get("yaw", 0.2))),
            "rotation limit",
        ),
        (
            "min_wheel_fz",
            "min tyre normal force",
            "kN",
            float(thr.get("wheel_load", 0.0)) * 1e-3,
            "wheel unloading",
        ),
    ]
    metrics = [m for m in metrics if m[0] in points]
    ncols = 2 if len(metrics) > 1 else 1
    nrows = math.ceil(len(metrics) / ncols)
    fig, axes = ctx.figure(nrows, ncols, size=(11.0, 3.4 * nrows + 1.4), sharex=True, squeeze=False)
    for ax in axes.ravel()[len(metrics) :]:
        ax.set_visible(False)
    markers = "osD^vP*X"
    series_handles = []
    for ax, (name, quantity, target, limit, limit_text) in zip(axes.ravel(), metrics, strict=False):
        values, unit = _convert(points[name], points.units.get(name, target), target)
        lines = []
        for j, (text, rows) in enumerate(groups):
            (line,) = ax.plot(
                x[rows],
                values[rows],
                marker=markers[j % len(markers)],
                lw=1.4,
                ms=5,
                color=f"C{j}",
                label=text or quantity,
            )
            lines.append(line)
        series_handles = series_handles or lines
        finite = values[np.isfinite(values)]
        unit_note = ""
        if (
            name == "max_lateral"
            and finite.size
            and finite.min() > 0
            and finite.max() / finite.min() > 100
        ):
            ax.set_yscale("log")
            unit_note = " (log scale)"
        limit_label = f"{limit_text} {_num(limit)} {_unit_label(unit)}".replace(" -", "")
        lo, hi = ax.get_ylim()
        if finite.size and limit > 0 and finite.max() < 0.3 * limit:
            ax.set_title(
                f"{limit_label}: far above these values", fontsize=8.5, color="tab:red", loc="right"
            )
        else:
            line = ax.axhline(limit, color="tab:red", ls="--", lw=1.1, label=limit_label)
            first = ax is axes.ravel()[0] and len(groups) > 1
            ax.legend(handles=(lines if first else []) + [line], loc="best", fontsize=8)
        ax.set_ylabel(_label(quantity + unit_note, unit))
    visible = [ax for ax in axes.ravel() if ax.get_visible()]
    for ax in visible:
        r, c_ = divmod(list(axes.ravel()).index(ax), ncols)
        below = r + 1 < nrows and axes[r + 1, c_].get_visible()
        if not below:
            ax.set_xlabel(x_label)
            ax.xaxis.set_tick_params(labelbottom=True)
    if len(groups) > 1 and not axes.ravel()[0].get_legend():
        axes.ravel()[0].legend(handles=series_handles, loc="best", fontsize=8)
    ux = np.unique(x)
    if ux.size <= 12:
        for ax in axes.ravel():
            ax.set_xticks(ux)
    summary = _case_summary(cfg, skip=tuple(swept), extra=(_cfg_window(cfg),))
    ctx.save(
        fig, "points.png", f"Safety metrics against {PATH_LABELS.get(swept[0], swept[0])}", summary
    )


def _cfg_window(config: dict[str, Any]) -> str:
    w = _cfg(config, "assessment.window", "gust")
    if isinstance(w, list | tuple):
        return f"assessment window {_num(w[0])}-{_num(w[1])} s"
    return (
        f"assessment window: {'the gust' if w == 'gust' else 'the whole run' if w == 'all' else w}"
    )


def _draw_comfort_speed(ctx: _Context, points: _Group, swept: list[str]) -> None:
    import matplotlib

    from ..comfort import COMFORT_SCALE

    cfg = ctx.data.config
    x, x_label = _axis_values(points, swept[0])
    groups = _series_groups(points, swept)
    fig, (ax, ladder) = ctx.figure(1, 2, size=(11.0, 6.5), gridspec_kw={"width_ratios": [4.2, 1.5]})
    series = [
        ("a_v", "a_v total value", "black", "o", "-"),
        ("a_wy", "a_wy lateral (W_d)", "tab:blue", "s", "--"),
        ("a_wz", "a_wz vertical (W_k)", "tab:red", "^", "-."),
    ]
    top = 0.0
    for j, (text, rows) in enumerate(groups):
        for name, label, colour, marker, ls in series:
            if name not in points:
                continue
            v = np.asarray(points[name], dtype=float)
            top = max(top, float(np.nanmax(v)) if np.any(np.isfinite(v)) else 0.0)
            lab = label + (f", {text}" if text else "")
            ax.plot(
                x[rows],
                v[rows],
                color=colour if len(groups) == 1 else f"C{j}",
                marker=marker,
                ls=ls,
                lw=1.6,
                ms=6,
                label=lab,
            )
    crits = [k for k in CRITERIA if k in points]
    if crits and "a_v" in points:
        accident = np.zeros(x.size, dtype=bool)
        for k in crits:
            accident |= np.asarray(points[k], dtype=bool)
        if np.any(accident):
            ax.plot(
                x[accident],
                np.asarray(points["a_v"], dtype=float)[accident],
                ls="none",
                marker="o",
                ms=16,
                mfc="none",
                mec="tab:red",
                mew=2,
                label="run with a safety accident (any criterion; cw show lists them)",
            )
    edges = sorted({e for _, lo, hi in COMFORT_SCALE for e in (lo, hi) if e is not None})
    top = max(top * 1.2, 0.7)
    nxt = [e for e in edges if e > top / 1.2 * 1.02]
    if nxt and nxt[0] < top * 1.25:
        top = max(top, nxt[0] * 1.05)
    shown = [e for e in edges if e < top]
    for e in shown:
        ax.axhline(e, color="0.45", lw=0.8, ls=":", zorder=0)
    if shown:
        ax.plot(
            [], [], color="0.45", lw=0.8, ls=":", label="ISO 2631-1 comfort range limits (right)"
        )
    ax.set_ylim(0.0, top)
    ax.set_xlabel(x_label)
    ax.set_ylabel(
        _label("frequency-weighted r.m.s. acceleration", points.units.get("a_v", "m/s^2"))
    )
    ux = np.unique(x)
    if ux.size <= 15:
        ax.set_xticks(ux)
    _legend(ax, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2, frameon=False, fontsize=8.5)

    # the ISO 2631-1 comfort scale: overlapping ranges drawn side by side on the same y scale
    cmap = matplotlib.colormaps["RdYlGn_r"]
    n = len(COMFORT_SCALE)
    names = []
    for i, (name, lo, hi) in enumerate(COMFORT_SCALE):
        lo_v = 0.0 if lo is None else lo
        hi_v = top * 10 if hi is None else hi
        colour = cmap(0.08 + 0.84 * i / max(n - 1, 1))
        ladder.bar(
            i,
            hi_v - lo_v,
            bottom=lo_v,
            width=0.78,
            color=colour,
            alpha=0.8,
            edgecolor="0.25",
            lw=0.6,
        )
        rng = f"< {hi:g}" if lo is None else (f"\u2265 {lo:g}" if hi is None else f"{lo:g}-{hi:g}")
        names.append(f"{name}\n({rng})")
    ladder.set_xticks(range(n), names, rotation=90, fontsize=8)
    ladder.set_xlim(-0.6, n - 0.4)
    ladder.grid(False, axis="x")
    ladder.set_ylim(0.0, top)
    ladder.set_yticks(shown, [f"{e:g}" for e in shown])
    ladder.yaxis.tick_right()
    ladder.yaxis.set_label_position("right")
    ladder.grid(True, axis="y", color="0.45", ls=":", alpha=1.0, lw=0.8)
    ladder.set_ylabel(_label("a_v", points.units.get("a_v", "m/s^2")))
    ladder.set_title("ISO 2631-1 comfort scale\n(Annex C; the ranges overlap)", fontsize=9)

    start = _cfg(cfg, "comfort.start_distance")
    end = _cfg(cfg, "comfort.end_distance")
    if start is None:
        window = ""
    elif end is None:
        window = f"comfort window from {_num(start, 4)} m to the end of the run"
    else:
        window = f"comfort window {_num(start, 4)}-{_num(end, 4)} m"
    k = f"k_y {_num(_cfg(cfg, 'comfort.k_y', 1))}, k_z {_num(_cfg(cfg, 'comfort.k_z', 1))}"
    summary = _case_summary(cfg, skip=tuple(swept), extra=tuple(b for b in (window, k) if b))
    ctx.save(
        fig,
        "comfort_speed.png",
        f"Ride comfort at the driver's seat against {PATH_LABELS.get(swept[0], swept[0])}",
        summary,
    )


# --------------------------------------------------------------------------------------
# wind and road files


def _draw_wind(ctx: _Context) -> None:
    g = ctx.data.groups["wind"]
    t = np.asarray(g["t"], dtype=float)
    x = np.asarray(g["x"], dtype=float)
    u = np.atleast_2d(np.asarray(g["u"], dtype=float))
    w = np.atleast_2d(np.asarray(g["w"], dtype=float))
    mean = float(g.attrs.get("mean_speed", np.nan))
    u_star = float(g.attrs.get("u_star", np.nan))
    height = float(g.attrs.get("height", _cfg(ctx.data.config, "wind.turbulence.height", np.nan)))
    dt = float(t[1] - t[0]) if t.size > 1 else np.nan
    dx = float(x[1] - x[0]) if x.size > 1 else np.nan
    summary = (
        f"mean wind {_num(mean)} m/s at {_num(height)} m height, u* = {_num(u_star)} m/s; {x.size} points {_num(dx)} m apart, "
        f"{t.size} times {_num(dt)} s apart; std u = {np.std(u):.3g} m/s, std w = {np.std(w):.3g} m/s"
    )
    unit_u = _unit_label(g.units.get("u", "m/s"))
    unit_w = _unit_label(g.units.get("w", "m/s"))

    fig, axes = ctx.figure(2, 1, size=(10.0, 7.5), sharex=True)
    extent = (
        (t[0] - dt / 2, t[-1] + dt / 2, x[0] - dx / 2, x[-1] + dx / 2)
        if x.size > 1
        else (t[0], t[-1], x[0] - 0.5, x[0] + 0.5)
    )
    for ax, data, quantity, unit in (
        (axes[0], u, "u: horizontal fluctuation normal to the road", unit_u),
        (axes[1], w, "w: vertical fluctuation (up +)", unit_w),
    ):
        lim = float(np.nanpercentile(np.abs(data), 99.5)) or 1.0
        im = ax.imshow(
            data,
            origin="lower",
            aspect="auto",
            extent=extent,
            cmap="RdBu_r",
            vmin=-lim,
            vmax=lim,
            interpolation="nearest",
        )
        ax.grid(True, color="black", alpha=0.15)
        ax.set_ylabel(_label("position along the road x", g.units.get("x", "m")))
        ax.set_title(quantity)
        cb = fig.colorbar(im, ax=ax, pad=0.01, extend="both")
        cb.set_label(f"{quantity.split(':')[0]} [{unit}]")
    axes[-1].set_xlabel(_label("time t", g.units.get("t", "s")))
    ctx.save(
        fig,
        "wind_field.png",
        "Turbulent wind field along the road (fluctuations about the mean)",
        summary,
    )

    fig, (ax1, ax2) = ctx.figure(2, 1, size=(10.0, 7.5))
    ax1.plot(t, u[0], lw=0.8, color="tab:blue", label="u (normal to the road)")
    ax1.plot(t, w[0], lw=0.8, color="tab:red", label="w (vertical)")
    ax1.set_xlim(t[0], t[-1])
    ax1.set_xlabel(_label("time t", g.units.get("t", "s")))
    ax1.set_ylabel(_label("wind fluctuation", g.units.get("u", "m/s")))
    ax1.set_title(f"time histories at the first point, x = {_num(x[0])} m")
    _legend(ax1, loc="upper right", ncols=2)
    _wind_psd(ax2, u, w, dt, height, mean, u_star, str(g.attrs.get("w_spectrum", "")), unit_u)
    ctx.save(
        fig,
        "wind_histories.png",
        "Wind fluctuations: time histories and one-point spectra",
        summary,
    )


def _wind_psd(ax, u, w, dt, height, mean, u_star, w_spectrum, unit) -> None:
    from scipy.signal import welch

    from ..wind.spectra import kaimal, lumley_panofsky

    n_t = u.shape[-1]
    nper = int(min(n_t, 2 ** max(4, int(math.log2(max(n_t // 4, 16))))))
    fs = 1.0 / dt
    f, su = welch(u, fs=fs, nperseg=nper, axis=-1)
    _, sw = welch(w, fs=fs, nperseg=nper, axis=-1)
    keep = f > 0
    f, su, sw = (
        f[keep],
        np.mean(np.atleast_2d(su), axis=0)[keep],
        np.mean(np.atleast_2d(sw), axis=0)[keep],
    )
    ax.loglog(
        f,
        su,
        color="tab:blue",
        lw=1.0,
        label=f"u, simulated (Welch, mean over {u.shape[0]} points)",
    )
    ax.loglog(
        f, sw, color="tab:red", lw=1.0, label=f"w, simulated (Welch, mean over {w.shape[0]} points)"
    )
    if np.isfinite(mean) and mean > 0 and np.isfinite(u_star) and np.isfinite(height):
        ax.loglog(
            f,
            kaimal(f, height, mean, u_star),
            color="navy",
            ls="--",
            lw=1.4,
            label="u target: Kaimal",
        )
        form = "as_printed" if "as_printed" in w_spectrum else "literature"
        ax.loglog(
            f,
            lumley_panofsky(f, height, mean, u_star, form),
            color="darkred",
            ls="--",
            lw=1.4,
            label=f"w target: Lumley-Panofsky ({form.replace('_', ' ')})",
        )
    _log_frequency_axis(ax, float(f[0]) * 0.9, float(f[-1]) * 1.1)
    ax.set_xlabel("frequency n [Hz]")
    ax.set_ylabel(f"one-sided PSD S(n) [({unit})\u00b2/Hz]")
    ax.set_title("one-point power spectral densities")
    ax.grid(True, which="both", alpha=0.3)
    _legend(ax, loc="lower left", fontsize=8)


ROAD_SHOWN = 100.0
"""Length of road drawn from the start [m]."""


def _draw_road(ctx: _Context) -> None:
    g = ctx.data.groups["road"]
    cfg = ctx.data.config
    x_all = np.asarray(g["x"], dtype=float)
    y = np.atleast_1d(np.asarray(g["y"], dtype=float))
    z, unit = _convert(np.atleast_2d(g["z"]), g.units.get("z", "m"), "mm")
    x = x_all[: z.shape[1]]
    half = float(_cfg(cfg, "vehicle.parameters.half_track", 1.1))
    road = cfg.get("road") or {}
    std = float(g.attrs.get("z_std_all", np.nan)) * (1e3 if unit == "mm" else 1.0)
    length = float(x_all[-1] - x_all[0] + (x_all[1] - x_all[0])) if x_all.size > 1 else float("nan")
    summary = (
        f"road {road.get('kind', '?')}"
        + (f", ISO 8608 class {road['roughness_class']}" if road.get("roughness_class") else "")
        + f"; {y.size} line{'s' if y.size != 1 else ''} x {x_all.size} points, {length:.6g} m long (periodic)"
        + f"; std z over the whole road = {std:.3g} {unit}"
    )
    shown = f"first {x[-1] - x[0]:.4g} m"

    fig, ax = ctx.figure()
    if y.size == 1:
        ax.plot(
            x,
            z[0],
            lw=0.9,
            color="tab:blue",
            label=f"the single profile line (y = {y[0]:+.2f} m), under both wheel tracks",
        )
    else:
        for target, text, colour in (
            (+half, "left wheel track", "tab:blue"),
            (-half, "right wheel track", "tab:red"),
        ):
            j = int(np.argmin(np.abs(y - target)))
            ax.plot(x, z[j], lw=0.9, color=colour, label=f"{text}: line y = {y[j]:+.2f} m")
    ax.set_xlim(x[0], x[-1])
    ax.set_xlabel(_label("position along the road x", g.units.get("x", "m")))
    ax.set_ylabel(_label("road height z", unit))
    _legend(ax, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2, frameon=False, fontsize=9.5)
    ctx.save(
        fig, "road_profiles.png", f"Road roughness profiles at the wheel tracks ({shown})", summary
    )

    if y.size < 2:
        return  # one line: there is no field to draw
    fig, ax = ctx.figure()
    dx = float(x[1] - x[0])
    dy = float(y[1] - y[0])
    lim = float(np.nanpercentile(np.abs(z), 99.5)) or 1.0
    im = ax.imshow(
        z,
        origin="lower",
        aspect="auto",
        cmap="BrBG_r",
        vmin=-lim,
        vmax=lim,
        interpolation="nearest",
        extent=(x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2),
    )
    for target, text in ((+half, "left"), (-half, "right")):
        ax.axhline(target, color="black", ls="--", lw=1.0)
        ax.text(
            x[0] + 0.01 * (x[-1] - x[0]),
            target,
            f" {text} wheel track y = {target:+.2f} m",
            va="bottom",
            fontsize=8.5,
            bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.75),
        )
    ax.grid(True, color="black", alpha=0.15)
    ax.set_xlabel(_label("position along the road x", g.units.get("x", "m")))
    ax.set_ylabel(_label("lateral position y (left +)", g.units.get("y", "m")))
    cb = fig.colorbar(im, ax=ax, pad=0.01, extend="both")
    cb.set_label(_label("road height z", unit))
    ctx.save(fig, "road_field.png", f"Road roughness field ({shown})", summary)


__all__ = ["plot_file"]


# --------------------------------------------------------------------------------------
# bridge: mode shapes and the bridge alone under wind


def _draw_modes(ctx: _Context) -> None:
    """Deck mode shapes: the first mode of each type, and the first eight modes."""
    m = ctx.data.groups["modes"]
    d = ctx.data.groups["deck_shapes"]
    x = d["x"]
    freqs = m["frequency_hz"]
    types = [str(t) for t in m["type"]]
    components = {"lateral": ("lateral", "m"), "vertical": ("vertical", "m"), "torsion": ("torsion", "rad"),
                  "longitudinal": ("longitudinal", "m")}
    # first mode of each deck type
    firsts = [(k, types.index(k)) for k in components if k in types]
    fig, axes = ctx.figure(len(firsts), 1, size=(10, 2.4 * max(1, len(firsts)) + 1), sharex=True, squeeze=False)
    for ax, (kind, i) in zip(axes[:, 0], firsts, strict=True):
        comp, unit = components[kind]
        shape = d[comp][i]
        scale = np.max(np.abs(shape)) or 1.0
        ax.plot(x, shape / scale, color="C0", lw=1.6, label=f"{comp} (normalised to 1)")
        colours = iter(("C1", "C2", "C3"))
        for other, (oc, _) in components.items():
            if other != kind:
                ax.plot(x, d[oc][i] / scale, lw=0.9, alpha=0.8, color=next(colours), label=f"{oc}")
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel("shape [-]")
        ax.set_title(f"mode {i + 1}: first {kind}, {freqs[i]:.4f} Hz", fontsize=10)
        _legend(ax, loc="upper right", fontsize=8, ncols=2)
    axes[-1, 0].set_xlabel(_label("position along the deck", "m"))
    ctx.save(fig, "mode_shapes_first.png", "Deck mode shapes: the first mode of each type",
             "deck-spine displacements per mode, each normalised to its dominant component's largest value")
    n = min(8, len(freqs))
    fig, axes = ctx.figure(n, 1, size=(10, 1.6 * n + 1), sharex=True, squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        comp, _unit = components.get(types[i], ("vertical", "m"))
        shape = d[comp][i]
        scale = np.max(np.abs(shape)) or 1.0
        ax.plot(x, shape / scale, color="C0")
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel(comp, fontsize=8)
        ax.set_title(f"mode {i + 1}: {types[i]}, {freqs[i]:.4f} Hz", fontsize=9)
    axes[-1, 0].set_xlabel(_label("position along the deck", "m"))
    ctx.save(fig, "mode_shapes.png", f"The first {n} modes of the bridge",
             "each panel: the mode's dominant deck component along the deck, normalised")


def _draw_bridge_run(ctx: _Context) -> None:
    """Midspan responses of the bridge (alone under wind, or as a vehicle crosses), and their
    spectra."""
    g = ctx.data.groups["bridge"]
    t = g["t"]
    history = ctx.data.groups.get("history")
    on_deck = None
    if history is not None and "vehicle_on_deck" in history:
        on = np.asarray(history["vehicle_on_deck"], dtype=bool)
        if on.any():
            on_deck = (float(history["t"][on][0]), float(history["t"][on][-1]))
    what = "as the vehicle crosses" if on_deck else "of the bridge alone under wind"
    names = (("midspan_lateral", "lateral displacement", "m"), ("midspan_vertical", "vertical displacement", "m"),
             ("midspan_torsion", "torsion", "rad"))
    fig, axes = ctx.figure(3, 1, size=(10, 8), sharex=True)
    for ax, (name, label, unit) in zip(axes, names, strict=True):
        ax.plot(t, g[name], lw=0.7)
        if on_deck:
            ax.axvspan(*on_deck, color="0.9", zorder=0, label="vehicle on the deck")
        ax.set_ylabel(_label(label, unit))
        rms = g.attrs.get(f"rms_{name}")
        if rms is not None:
            ax.set_title(f"r.m.s. {rms:.3g} {unit}", fontsize=9)
    axes[-1].set_xlabel(_label("time", "s"))
    if on_deck:
        _legend(axes[0], loc="upper right", fontsize=8)
    ctx.save(fig, "bridge_midspan.png", f"Midspan responses {what}", "")
    modes = ctx.data.groups.get("modes")
    fig, axes = ctx.figure(3, 1, size=(10, 8), sharex=True)
    f = g["spectrum_f"]
    for ax, (name, label, unit) in zip(axes, names, strict=True):
        sel = f > 0
        ax.semilogy(f[sel], g[f"spectrum_{name}"][sel], lw=0.8)
        ax.set_ylabel(_label(f"{label} amplitude", unit))
        if modes is not None:
            kind = name.split("_")[1]
            types = [str(x) for x in modes["type"]]
            if kind in types:
                fm = modes["frequency_hz"][types.index(kind)]
                ax.axvline(fm, color="C3", ls="--", lw=1, label=f"first {kind} mode {fm:.3f} Hz")
                _legend(ax, loc="upper right", fontsize=8)
        ax.set_xlim(0, 2.0)
    axes[-1].set_xlabel(_label("frequency", "Hz"))
    ctx.save(fig, "bridge_spectra.png", "Amplitude spectra of the midspan responses",
             "dashed: the first modal frequency of each type")


def _draw_fragility(ctx: _Context) -> None:
    """Accident probability against the wind speed with its confidence intervals and the
    fitted lognormal curves, one panel per criterion, one colour per vehicle speed."""
    import h5py
    from scipy.stats import norm

    with h5py.File(ctx.source, "r") as f:
        g = f["fragility"]
        criteria = [_text(c) for c in g.attrs["criteria"]]
        speeds = g["vehicle_speed_kmh"][()]
        wind = g["wind"][()]
        unit = str(_text(g["wind"].attrs.get("units", "")))
        conf = float(g.attrs["confidence"])
        n = int(g.attrs["realisations"])
        path = str(_text(g.attrs["wind_path"]))
        data = {c: {k: g[c][k][()] for k in ("probability", "ci_low", "ci_high", "median", "beta")} for c in criteria}
    fig, axes = ctx.figure(1, len(criteria), size=(5.2 * len(criteria), 4.4), squeeze=False)
    ww = np.linspace(max(1e-3, 0.5 * wind.min()), 1.15 * wind.max(), 300)
    for ax, c in zip(axes[0], criteria, strict=True):
        d = data[c]
        for a, v in enumerate(speeds):
            color = f"C{a}"
            p = d["probability"][a]
            ax.errorbar(wind, p, yerr=[p - d["ci_low"][a], d["ci_high"][a] - p], fmt="o", ms=4, color=color,
                        capsize=3, label=f"{v:.0f} km/h")
            if np.isfinite(d["median"][a]):
                ax.plot(ww, norm.cdf(np.log(ww / d["median"][a]) / d["beta"][a]), "-", color=color, lw=1.2)
        ax.set_ylim(-0.03, 1.03)
        ax.set_xlabel(_label(path, unit))
        ax.set_ylabel(_label(f"probability of {c.replace('_', ' ')}", "1"))
        _legend(ax, loc="upper left", fontsize=8)
    ctx.save(fig, "fragility.png", "Accident fragility against the wind speed",
             f"markers: {n} realisations per point with {100 * conf:.0f} % Clopper-Pearson intervals; "
             "lines: maximum-likelihood lognormal fragility curves")
