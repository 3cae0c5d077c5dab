"""The look of cw's figures and the helpers every figure uses: matplotlib (lazily, headless),
the figure size and style, colours, unit labels and conversions, and a :class:`Canvas` that
creates figures, titles them with the case and the file's provenance and writes each PNG
atomically.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..atomic import atomic_target
from ..config.units import kmh
from ..errors import ConfigError

FIGSIZE = (10.0, 6.0)
"""Default figure size [in]."""

DPI = 120
"""Resolution of the PNG files [dots per inch]."""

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
"""matplotlib rc parameters every figure is drawn with."""

CRITERION_STYLE = {
    "overturning": ("tab:red", "o", 13),
    "axle_overturning": ("tab:orange", "s", 10),
    "wheel_unloading": ("tab:purple", "D", 7.5),
    "course_deviation": ("tab:blue", "^", 7),
    "rotation": ("tab:green", "v", 6),
}
"""Colour, marker and marker size [pt] of each accident criterion."""

COMPARISON_STYLE = ("-", "--", ":", "-.")
"""Line styles of the main sweep and its comparisons, in turn."""

WHEEL_NAMES = ("W1 front-right", "W2 rear-right", "W3 front-left", "W4 rear-left")
"""The wheels in the order of the results' wheel columns."""

MISSING_MATPLOTLIB = "matplotlib is not installed: pip install 'crosswind_cli[plot]'"


def pyplot():
    """matplotlib.pyplot with the non-interactive Agg backend.

    Raises
    ------
    ConfigError
        When matplotlib is not installed (the ``plot`` extra).
    """
    try:
        import matplotlib
    except ImportError:
        raise ConfigError(MISSING_MATPLOTLIB) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


@dataclass
class Canvas:
    """Where the figures of one results file go, and how they are made.

    Attributes
    ----------
    plt : module
        matplotlib.pyplot (from :func:`pyplot`).
    out_dir : Path
        Folder the PNG files are written to (it exists).
    source : Path
        The results file drawn, named in each figure's provenance line.
    attrs : dict
        Its root attributes (``cw_version``, ``created``, ``seed``, ``config_sha256``).
    written : list of Path
        The figures written so far, in order.
    """

    plt: Any
    out_dir: Path
    source: Path
    attrs: dict[str, Any]
    written: list[Path] = field(default_factory=list)

    def figure(self, nrows: int = 1, ncols: int = 1, size: tuple[float, float] = FIGSIZE, **kw):
        """A new figure with a constrained layout: ``(fig, axes)`` as ``plt.subplots``
        returns them; ``size`` in inches."""
        return self.plt.subplots(nrows, ncols, figsize=size, layout="constrained", **kw)

    def save(self, fig, name: str, title: str, subtitle: str = "") -> None:
        """Title the figure, add the provenance line and write it atomically as
        ``out_dir/name``; the figure is closed in any case."""
        try:
            width, height = fig.get_size_inches()
            lines = [title]
            if subtitle:
                for paragraph in subtitle.split("\n"):
                    lines += textwrap.wrap(paragraph, width=int(width * 11.5), break_on_hyphens=False)
            fig.suptitle("\n".join(lines), fontsize=11.5, linespacing=1.35)
            fig.text(0.995, 0.004, self.provenance(), ha="right", va="bottom", fontsize=7, color="0.35")
            # keep a strip at the bottom free for the provenance line
            fig.get_layout_engine().set(rect=(0.0, 0.2 / height, 1.0, 1.0 - 0.2 / height))
            target = self.out_dir / name
            with atomic_target(target) as tmp:
                fig.savefig(tmp, format="png", dpi=DPI)
            self.written.append(target)
        finally:
            self.plt.close(fig)

    def provenance(self) -> str:
        """The bottom line of every figure: source file, cw version, time written, seed and
        the start of the config's sha256."""
        a = self.attrs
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


# --------------------------------------------------------------------------------------
# units and numbers


def unit_label(unit: str) -> str:
    """A unit as an axis shows it: ``"-"`` for none, superscript powers."""
    unit = (unit or "").strip()
    if unit in ("", "1"):
        return "-"
    return unit.replace("^2", "\u00b2").replace("^3", "\u00b3")


def axis_label(quantity: str, unit: str) -> str:
    """An axis label ``"quantity [unit]"``."""
    return f"{quantity} [{unit_label(unit)}]"


_CONVERSIONS = {
    ("rad", "deg"): lambda v: v * (180.0 / math.pi),
    ("N", "kN"): lambda v: v * 1e-3,
    ("m", "mm"): lambda v: v * 1e3,
    ("m/s", "km/h"): kmh,
}


def convert(values, unit: str, target: str) -> tuple[np.ndarray, str]:
    """Values in ``target`` when the file's ``unit`` converts to it (rad to deg, N to kN, m to
    mm, m/s to km/h), else unchanged; returns the values and their unit."""
    values = np.asarray(values, dtype=float)
    if unit == target:
        return values, unit
    conversion = _CONVERSIONS.get((unit, target))
    if conversion is None:
        return values, unit
    return conversion(values), target


def num(value: float, digits: int = 3) -> str:
    """A number with ``digits`` significant digits."""
    return f"{float(value):.{digits}g}"


def speed_kmh(value_ms: Any) -> str:
    """A speed [m/s] as ``"80 km/h"``."""
    try:
        return f"{kmh(float(value_ms)):.0f} km/h"
    except (TypeError, ValueError):
        return str(value_ms)


# --------------------------------------------------------------------------------------
# axes


def legend(ax, **kw) -> None:
    """A legend, when the axes has labelled artists."""
    handles, _ = ax.get_legend_handles_labels()
    if handles:
        ax.legend(**kw)


def shade_windows(ax, windows: list[tuple[float, float, str, str]], t0: float, t1: float, label: bool) -> None:
    """Shade time windows ``(start [s], end [s], text, colour)`` unless one spans the whole
    run ``t0``-``t1``; ``label`` names them in the legend."""
    for start, end, text, colour in windows:
        if start <= t0 + 1e-9 and end >= t1 - 1e-9:
            continue  # the whole run: shading would only tint the plot
        ax.axvspan(start, end, color=colour, alpha=0.16, lw=0, label=text if label else None)


def threshold(ax, value: float, text: str, symmetric: bool = True, always: bool = False,
              colour: str = "tab:red") -> None:
    """Dashed lines at +-value (in the axis' unit); only when the data come near them unless
    ``always``."""
    lo, hi = ax.get_ylim()
    reach = max(abs(lo), abs(hi))
    if not always and reach < 0.5 * value:
        return
    ax.axhline(value, color=colour, ls="--", lw=1.1, label=text)
    if symmetric:
        ax.axhline(-value, color=colour, ls="--", lw=1.1)


def log_frequency_axis(ax, lo: float, hi: float) -> None:
    """A logarithmic frequency axis from ``lo`` to ``hi`` [Hz] with plain-number ticks
    (0.05 ... 20)."""
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter

    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    ticks = [v for v in (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100) if lo <= v <= hi]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())


__all__ = [
    "COMPARISON_STYLE",
    "CRITERION_STYLE",
    "DPI",
    "FIGSIZE",
    "STYLE",
    "WHEEL_NAMES",
    "Canvas",
    "convert",
    "axis_label",
    "legend",
    "log_frequency_axis",
    "num",
    "pyplot",
    "shade_windows",
    "speed_kmh",
    "threshold",
    "unit_label",
]
