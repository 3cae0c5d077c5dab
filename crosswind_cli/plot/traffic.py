"""Figures of a traffic run (``cw run`` with ``traffic``, kind ``traffic_run``; the layout in
:mod:`crosswind_cli.results.traffic` and docs/output.md): the bridge's midspan responses under
the traffic with the number of vehicles on the deck, every vehicle's verdicts and peak metrics
per assessment window (the whole deck, the midspan, the towers), the vehicles' histories along
the deck, and their ride comfort over the deck beside the ISO 2631-1 scale.

A vehicle is drawn in the colour of its type and with the marker of its lane throughout; an
accident is ringed in red, a window the vehicle did not cross whole (no verdict, -1) leaves its
marker hollow, and a window it never reached (or was lost before) has no peak at all: a grey
cross at the bottom of the panel.
"""

from __future__ import annotations

import math
import textwrap
from collections import Counter
from dataclasses import dataclass

import numpy as np

from ..config.models import CaseConfig, Thresholds
from ..constants import CRITERIA
from ..errors import ConfigError
from ..results.reading import ResultsFile, ResultsGroup
from .bridge import draw_bridge_spectra, midspan_panels
from .captions import case_summary
from .source import ResultsLike, case_of, new_figure, results
from .style import Canvas, axis_label, convert, legend, num, unit_label
from .sweeps import comfort_scale_limits, draw_comfort_scale

TRAFFIC_FIGURES = ("bridge", "verdicts", "peaks", "along_deck", "comfort")
"""The figures :func:`plot_traffic` draws (``traffic_<name>.png`` under ``cw plot``)."""

TYPE_COLOURS = {
    "car": "tab:blue",
    "van": "tab:green",
    "two_axle_lorry": "tab:orange",
    "empty_box_lorry": "tab:brown",
    "coach": "tab:purple",
}
"""The colour of each packaged vehicle type (red is kept for accidents and limits)."""

OTHER_COLOURS = ("tab:cyan", "tab:olive", "tab:pink", "tab:gray", "navy", "gold", "teal", "indigo")
"""Colours of further vehicle types, in the order they first enter."""

LANE_MARKERS = "os^Dv<>PX*"
"""The marker of lane 1, 2, ... (in turn)."""

VERDICT_COLOURS = {1: "tab:red", 0: "#7fc97f", -1: "0.86"}
"""Cells of the verdict matrix: an accident, none, no verdict."""

PEAK_ROWS = (
    ("overturning", ("max_abs_ltr_v",), "max |LTR_v|", "1"),
    ("axle_overturning", ("max_abs_ltr_f", "max_abs_ltr_r"), "max |LTR_f|, |LTR_r|", "1"),
    ("wheel_unloading", ("min_wheel_fz",), "min tyre normal force", "kN"),
    ("course_deviation", ("max_lateral",), "max lateral deviation", "m"),
    ("rotation", ("max_abs_yaw",), "max |yaw angle|", "deg"),
)
"""Per accident criterion: the peak metrics it judges (the larger of two), their words and the
unit drawn."""

WINDOWS = ("deck", "midspan", "towers")
"""The assessment windows along the ``window`` axis of ``/traffic`` (as
:data:`crosswind_cli.coupling.traffic.WINDOWS`; the reader leaves the axis' own dataset out)."""

WINDOW_WORDS = {"deck": "the whole deck", "midspan": "the midspan", "towers": "the towers"}

LOST = ("rolled_over", "left_lane", "failed_numerics")
"""Vehicle statuses of a run that ended before the vehicle left the model."""

STATUS_WORDS = {"completed": "completed", "incomplete": "incomplete", "rolled_over": "rolled over",
                "left_lane": "left the lane", "failed_numerics": "failed numerically"}
"""A vehicle's status (``/traffic`` ``status``) in words."""


def status_words(status: str) -> str:
    """A vehicle's status in words (``left_lane``: "left the lane")."""
    return STATUS_WORDS.get(status, status.replace("_", " "))


@dataclass(frozen=True)
class Limits:
    """What the traffic figures take from the run's config.

    Attributes
    ----------
    thresholds : Thresholds
        The accident criteria's thresholds (``assessment.thresholds``).
    approach_length : float or None
        Road before the deck [m] (``bridge.crossing.approach_length``).
    midspan_half_length : float or None
        Half length of the midspan window [m] (``traffic.midspan_half_length``).
    deviation_reference : str
        ``assessment.deviation_reference``.
    k_y, k_z : float
        The comfort factors of a_wy and a_wz in a_v [-].
    summary : str
        The case's key parameters (a line under each title), or a note that the stored
        config no longer validates.
    towers : tuple of (float, str)
        The tower centres along the deck [m] from the end a vehicle enters by, with the lanes
        they are measured for ("" all, "forward lanes").
    """

    thresholds: Thresholds
    approach_length: float | None
    midspan_half_length: float | None
    deviation_reference: str
    k_y: float
    k_z: float
    summary: str
    towers: tuple[tuple[float, str], ...] = ()

    @classmethod
    def of(cls, case: CaseConfig) -> Limits:
        """The limits of a validated config."""
        mid = case.traffic.midspan_half_length if case.traffic is not None else None
        a = float(case.bridge.crossing.approach_length)
        return cls(case.assessment.thresholds, a, mid, case.assessment.deviation_reference, float(case.comfort.k_y),
                   float(case.comfort.k_z), case_summary(case), _towers_along_deck(case, a))

    @classmethod
    def stored(cls, data: ResultsFile) -> Limits:
        """The limits as the file's stored config text gives them, when it no longer validates
        as a whole (defaults where it gives none or an invalid one)."""
        import yaml

        try:
            raw = yaml.safe_load(data.attrs.get("config_yaml") or "") or {}
        except yaml.YAMLError:
            raw = {}
        raw = raw if isinstance(raw, dict) else {}

        def at(*keys):
            v = raw
            for k in keys:
                v = v.get(k) if isinstance(v, dict) else None
            return v

        try:
            thresholds = Thresholds.model_validate(at("assessment", "thresholds") or {})
        except ValueError:
            thresholds = Thresholds()

        def number(value, default):
            try:
                return float(value)
            except (TypeError, ValueError):
                return default

        ref = at("assessment", "deviation_reference")
        return cls(thresholds, number(at("bridge", "crossing", "approach_length"), None),
                   number(at("traffic", "midspan_half_length"), None),
                   ref if ref in ("window_entry", "lane_centre") else "window_entry",
                   number(at("comfort", "k_y"), 1.0), number(at("comfort", "k_z"), 1.0),
                   "the stored config does not validate with this cw: limits as its text gives them")


@dataclass(frozen=True)
class Vehicles:
    """The ``/traffic`` table of a traffic run, one entry per vehicle, with what the figures
    derive from it."""

    number: np.ndarray
    type: list[str]
    lane: np.ndarray
    direction: list[str]
    speed_kmh: np.ndarray
    entry_time: np.ndarray
    status: list[str]
    windows: list[str]
    criteria: list[str]
    accident: np.ndarray
    reached: np.ndarray

    @classmethod
    def of(cls, g: ResultsGroup, where: object = "") -> Vehicles:
        """The table of a ``/traffic`` group (``where``: the file, named in messages)."""
        number = np.asarray(g["vehicle"], dtype=int).ravel()
        n = number.size

        def text(name, default):
            return [str(x) for x in np.ravel(g[name])] if name in g else [default] * n

        windows = [str(w) for w in np.ravel(g["window"])] if "window" in g else list(WINDOWS)
        criteria = [str(c) for c in np.ravel(g["criterion"])] if "criterion" in g else list(CRITERIA)
        accident = np.asarray(g["accident"], dtype=int)
        if accident.shape != (n, len(windows), len(criteria)):
            raise ConfigError(f"{where}: /traffic accident has the shape {accident.shape}, not (vehicles, windows, criteria) "
                              f"= ({n}, {len(windows)}, {len(criteria)})")
        if "window_state" in g:
            state = np.asarray(g["window_state"], dtype=object).reshape(n, len(windows))
            reached = np.vectorize(lambda s: str(s) != "not_reached", otypes=[bool])(state)
        else:
            reached = np.any(accident >= 0, axis=2)
        speed = np.asarray(g["speed_kmh"], dtype=float).ravel() if "speed_kmh" in g else np.full(n, np.nan)
        return cls(number, text("type", "?"), np.asarray(g["lane"], dtype=int).ravel(), text("direction", "forward"),
                   speed, np.asarray(g["entry_time"], dtype=float).ravel(), text("status", "?"), windows, criteria,
                   accident, reached.reshape(n, len(windows)))

    @property
    def n(self) -> int:
        return int(self.number.size)

    def colours(self) -> dict[str, str]:
        """Each type's colour (:data:`TYPE_COLOURS`, then :data:`OTHER_COLOURS` in order of entry)."""
        out: dict[str, str] = {}
        others = iter(OTHER_COLOURS * (1 + len(self.type) // len(OTHER_COLOURS)))
        for t in self.type:
            if t not in out:
                out[t] = TYPE_COLOURS.get(t) or next(others)
        return out

    def types(self) -> list[str]:
        """The types, in the order they first enter."""
        return list(dict.fromkeys(self.type))

    def lanes(self) -> list[int]:
        return sorted(set(int(x) for x in self.lane))

    def marker(self, lane: int) -> str:
        return LANE_MARKERS[(int(lane) - 1) % len(LANE_MARKERS)]

    def drawn_windows(self) -> list[int]:
        """The windows some vehicle reached (all of them when none did)."""
        keep = [j for j in range(len(self.windows)) if self.reached[:, j].any() or (self.accident[:, j] >= 0).any()]
        return keep or list(range(len(self.windows)))

    def label(self, i: int) -> str:
        """A vehicle in words: number, type, lane, direction, speed, and its status when it did
        not leave the model at the far end."""
        arrow = "\u2192" if self.direction[i] == "forward" else "\u2190"
        speed = f" {self.speed_kmh[i]:.0f} km/h" if np.isfinite(self.speed_kmh[i]) else ""
        status = "" if self.status[i] == "completed" else f" ({status_words(self.status[i])})"
        return f"{self.number[i]} {self.type[i]} L{self.lane[i]} {arrow}{speed}{status}"

    def summary(self) -> str:
        """The traffic in words: vehicles by type, lanes, statuses."""
        types = ", ".join(f"{c} {t}" for t, c in Counter(self.type).most_common())
        status = ", ".join(f"{c} {status_words(s)}" for s, c in Counter(self.status).most_common())
        lanes = self.lanes()
        return (f"{self.n} vehicle{'s' if self.n != 1 else ''} ({types}) on {len(lanes)} "
                f"lane{'s' if len(lanes) != 1 else ''}; runs: {status}")


def _towers_along_deck(case: CaseConfig, approach: float) -> tuple[tuple[float, str], ...]:
    """The tower centres along the deck [m] from either end a vehicle enters by (the deck's
    length known: a cable-stayed bridge), else from the forward lanes' end only."""
    try:
        along = [float(p) - approach for p in case.tower_positions()]
    except (AttributeError, TypeError, ValueError):
        return ()
    m = case.bridge.model
    if not along or not (hasattr(m, "side_span") and hasattr(m, "main_span")):
        return tuple((x, "forward lanes") for x in along)
    length = 2.0 * float(m.side_span) + float(m.main_span)
    both = sorted(set(round(x, 3) for x in along) | set(round(length - x, 3) for x in along))
    return tuple((x, "") for x in both)


def _limit(thr: Thresholds, criterion: str) -> tuple[float, str, str]:
    """A criterion's threshold in the unit drawn, its words and the side that fails
    (``"above"`` or ``"below"``)."""
    if criterion in ("overturning", "axle_overturning"):
        return float(thr.ltr), f"overturning limit {num(thr.ltr)}", "above"
    if criterion == "wheel_unloading":
        return float(thr.wheel_load) * 1e-3, f"wheel unloading at {num(float(thr.wheel_load) * 1e-3)} kN", "below"
    if criterion == "course_deviation":
        return float(thr.lateral_deviation), f"course deviation limit {num(thr.lateral_deviation)} m", "above"
    return math.degrees(float(thr.yaw)), f"rotation limit {num(math.degrees(float(thr.yaw)))} deg", "above"


def limits_text(thr: Thresholds) -> str:
    """The thresholds of the criteria in one line."""
    return (f"accidents: |LTR_v| or an axle's |LTR| > {num(thr.ltr)}, a wheel load \u2264 {num(thr.wheel_load)} N, "
            f"lateral deviation > {num(thr.lateral_deviation)} m, |yaw| > {num(thr.yaw)} rad")


def _window_title(name: str, lim: Limits) -> str:
    words = WINDOW_WORDS.get(name, name)
    if name == "midspan" and lim.midspan_half_length is not None:
        words += f" (\u00b1{num(lim.midspan_half_length)} m)"
    return f"window: {words}"


def _grid(ax, shape: tuple[int, int], which: str, size: tuple[float, float], **kw):
    """``(fig, grid of Axes)``: a new figure, or the caller's Axes checked against ``shape``."""
    if ax is None:
        fig, grid = new_figure(*shape, size=size, squeeze=False, **kw)
        return fig, grid, True
    grid = np.asarray(ax, dtype=object)
    if grid.size != shape[0] * shape[1]:
        raise ConfigError(f"traffic figure {which!r} draws into {shape[0]} x {shape[1]} Axes, "
                          f"not an array of shape {grid.shape}")
    grid = grid.reshape(shape)
    return grid[0, 0].figure, grid, False


def _outside_legend(fig, ax, handles, own: bool, ncols: int = 4) -> None:
    """A legend below the figure (new figures), else under the Axes ``ax``."""
    if not handles:
        return
    if own:  # lifted above the strip Canvas.save keeps free for the provenance line (0.2 in)
        size = 8.5
        fig.legend(handles=handles, loc="outside lower center", ncols=ncols, frameon=False, fontsize=size,
                   borderaxespad=0.24 * 72 / size)
    else:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.0, -0.15), ncols=ncols, frameon=False,
                  fontsize=8)


def _type_lane_handles(v: Vehicles) -> list:
    from matplotlib.lines import Line2D

    colours = v.colours()
    counts = Counter(v.type)
    handles = [Line2D([], [], ls="none", marker="o", ms=7, color=colours[t], label=f"{t} ({counts[t]})")
               for t in v.types()]
    lanes = Counter(int(x) for x in v.lane)
    for lane in v.lanes():
        i = int(np.flatnonzero(v.lane == lane)[0])
        arrow = "\u2192 forward" if v.direction[i] == "forward" else "\u2190 backward"
        handles.append(Line2D([], [], ls="none", marker=v.marker(lane), ms=7, mfc="0.45", mec="0.2",
                              label=f"lane {lane}, {arrow} ({lanes[lane]})"))
    return handles


# --------------------------------------------------------------------------------------
# the figures


def plot_traffic(data: ResultsLike, which: str = "peaks", ax=None, *, case: CaseConfig | None = None):
    """One figure of a traffic run.

    Parameters
    ----------
    data : ResultsFile, Path or str
        A ``traffic_run`` results file (``cw run`` of a traffic config) or its path.
    which : {"bridge", "verdicts", "peaks", "along_deck", "comfort"}
        ``bridge``: the number of vehicles on the deck [-] and the midspan lateral and vertical
        displacement [m] and torsion [rad] against time [s]; ``verdicts``: every vehicle's
        verdict per window and criterion (accident, none, no verdict); ``peaks``: the peak
        metric each criterion judges per vehicle against its entry time [s], one column per
        window, with the criterion's limit; ``along_deck``: every vehicle's LTR_v [-], lateral
        deviation [m] and yaw angle [deg] along the deck [m]; ``comfort``: every vehicle's
        a_v, a_wy and a_wz [m/s^2] over the deck against its speed [km/h] and by type, beside
        the ISO 2631-1 comfort scale.
    ax : matplotlib Axes or array of Axes, optional
        Where to draw: ``bridge`` 4 Axes, ``verdicts`` 1, ``peaks`` 5 x (the windows some
        vehicle reached), ``along_deck`` 3, ``comfort`` 3 (speed, type, the scale). Default: a
        new figure.
    case : CaseConfig, optional
        The file's validated config (default: the one it carries; gives the limits).

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into (the one of ``ax`` when given).

    Raises
    ------
    ConfigError
        When the file is not a traffic run, ``which`` is unknown, ``ax`` has the wrong shape,
        or the file holds nothing for the figure (``along_deck`` without vehicle histories,
        ``comfort`` without comfort values).
    """
    d = results(data, ("traffic_run",))
    if which not in TRAFFIC_FIGURES:
        raise ConfigError(f"unknown traffic figure {which!r} (known: {', '.join(TRAFFIC_FIGURES)})")
    lim = Limits.of(case_of(d, case))
    return _DRAWERS[which](d, lim, ax)


def _bridge(d: ResultsFile, lim: Limits, ax):
    from matplotlib.ticker import MaxNLocator

    b = d.groups["bridge"]
    fig, grid, _own = _grid(ax, (4, 1), "bridge", (10.0, 9.5), sharex=True,
                            gridspec_kw={"height_ratios": [0.8, 1, 1, 1]})
    axes = grid[:, 0]
    t = np.asarray(b["t"], dtype=float)
    on = np.asarray(b["vehicles_on_deck"], dtype=float)
    axes[0].fill_between(t, on, step="post", color="0.6", alpha=0.45, lw=0)
    axes[0].step(t, on, where="post", color="0.25", lw=0.9, label="vehicles whose cg is over the deck")
    axes[0].set_ylabel(axis_label("vehicles\non the deck", "1"))
    axes[0].set_ylim(0, max(1.0, float(np.max(on)) if on.size else 1.0) * 1.15)
    axes[0].yaxis.set_major_locator(MaxNLocator(integer=True))
    legend(axes[0], loc="upper left", fontsize=8)  # a stream fills the deck from an empty start
    midspan_panels(axes[1:], b)
    axes[-1].set_xlabel(axis_label("time", b.units.get("t", "s")))
    axes[-1].set_xlim(float(t[0]), float(t[-1]))
    return fig


def _verdicts(d: ResultsFile, lim: Limits, ax):
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch
    from matplotlib.transforms import blended_transform_factory

    v = Vehicles.of(d.groups["traffic"], d.path)
    wins = v.drawn_windows()
    nc = len(v.criteria)
    matrix = np.concatenate([v.accident[:, j, :] for j in wins], axis=1) if v.n else np.zeros((0, nc * len(wins)))
    height = max(5.5, min(15.0, 0.27 * v.n + 3.2))
    fig, grid, own = _grid(ax, (1, 1), "verdicts", (11.0, height))
    a = grid[0, 0]
    cmap = ListedColormap([VERDICT_COLOURS[-1], VERDICT_COLOURS[0], VERDICT_COLOURS[1]])
    norm = BoundaryNorm([-1.5, -0.5, 0.5, 1.5], cmap.N)
    a.imshow(matrix if v.n else np.full((1, nc * len(wins)), -1), cmap=cmap, norm=norm, aspect="auto",
             interpolation="nearest")
    a.grid(False)
    for k in range(1, len(wins)):
        a.axvline(k * nc - 0.5, color="white", lw=4)
    if v.n <= 60:
        for r in range(1, v.n):
            a.axhline(r - 0.5, color="white", lw=0.6)
    if v.n <= 30:  # the file's values in the cells, for a reader without the colours
        for (r, c), value in np.ndenumerate(matrix):
            a.text(c, r, f"{value:d}", ha="center", va="center", fontsize=8,
                   color="white" if value == 1 else "0.3")
    crit_words = [c.replace("_", " ") for c in v.criteria]
    a.set_xticks(range(nc * len(wins)), crit_words * len(wins), rotation=35, ha="right", fontsize=8.5)
    top = blended_transform_factory(a.transData, a.transAxes)
    for k, j in enumerate(wins):
        a.text(k * nc + (nc - 1) / 2, 1.01, _window_title(v.windows[j], lim), transform=top, ha="center",
               va="bottom", fontsize=9.5)
    rows = _labelled_rows(v)
    a.set_yticks(rows, [v.label(i) for i in rows], fontsize=8 if v.n <= 40 else 7)
    if v.n > 40:
        a.set_ylabel("vehicle (in the order of entry; labelled: those with an accident or lost)")
        step = next(s for s in (5, 10, 20, 50, 100, 200, 500, 10 ** 9) if v.n / s <= 25)
        right = a.secondary_yaxis("right")
        numbered = [i for i in range(v.n) if int(v.number[i]) % step == 0]
        right.set_yticks(numbered, [str(int(v.number[i])) for i in numbered], fontsize=8)
        right.set_ylabel("vehicle number")
    else:
        a.set_ylabel("vehicle (in the order of entry)")
    counts = {k: int(np.sum(matrix == k)) for k in (1, 0, -1)}
    handles = [
        Patch(color=VERDICT_COLOURS[1], label=f"accident (1): {counts[1]}"),
        Patch(color=VERDICT_COLOURS[0], label=f"no accident (0): {counts[0]}"),
        Patch(color=VERDICT_COLOURS[-1], label=f"no verdict (-1): window not reached, not crossed whole, "
                                                f"or the vehicle lost before it: {counts[-1]}"),
    ]
    _outside_legend(fig, a, handles, own, ncols=3)
    return fig


def _labelled_rows(v: Vehicles) -> list[int]:
    """The rows of the verdict matrix that carry a label: all up to 40 vehicles, else those with
    an accident or lost (up to 40), else every k-th."""
    if v.n <= 40:
        return list(range(v.n))
    marked = [i for i in range(v.n) if (v.accident[i] == 1).any() or v.status[i] in LOST]
    if len(marked) <= 40:
        return marked
    return list(range(0, v.n, math.ceil(v.n / 40)))


def _peak_values(g: ResultsGroup, names: tuple[str, ...], n: int, nw: int, target: str) -> np.ndarray:
    """The peak metric a criterion judges (the larger of two, the axles'), (vehicle, window) in
    ``target``'s unit."""
    out = None
    for name in names:
        if name not in g:
            continue
        values, _unit = convert(np.asarray(g[name], dtype=float).reshape(n, nw), g.units.get(name, target) or target,
                                target)
        out = values if out is None else np.fmax(out, values)
    return np.full((n, nw), np.nan) if out is None else out


def _peaks(d: ResultsFile, lim: Limits, ax):
    from matplotlib.lines import Line2D
    from matplotlib.transforms import blended_transform_factory

    g = d.groups["traffic"]
    v = Vehicles.of(g, d.path)
    wins = v.drawn_windows()
    nw = len(v.windows)
    fig, grid, own = _grid(ax, (len(PEAK_ROWS), len(wins)), "peaks", (4.3 * len(wins) + 1.6, 13.0),
                           sharex=True, sharey="row")
    colours = v.colours()
    x = v.entry_time
    any_hollow = any_missing = any_accident = False
    for r, (criterion, names, quantity, target) in enumerate(PEAK_ROWS):
        values = _peak_values(g, names, v.n, nw, target)
        k = v.criteria.index(criterion) if criterion in v.criteria else None
        limit, limit_words, side = _limit(lim.thresholds, criterion)
        for c, j in enumerate(wins):
            a = grid[r, c]
            y = values[:, j]
            acc = v.accident[:, j, k] if k is not None else np.full(v.n, -1)
            for t in v.types():
                for lane in v.lanes():
                    sel = np.array([v.type[i] == t for i in range(v.n)]) & (v.lane == lane) & np.isfinite(y)
                    if not sel.any():
                        continue
                    judged = sel & (acc >= 0)
                    hollow = sel & (acc < 0)
                    style = dict(marker=v.marker(lane), s=42, zorder=3, linewidths=0.9)
                    if judged.any():
                        a.scatter(x[judged], y[judged], color=colours[t], edgecolors="0.15", **style)
                    if hollow.any():
                        any_hollow = True
                        a.scatter(x[hollow], y[hollow], facecolors="white", edgecolors=colours[t], **style)
            hit = (acc == 1) & np.isfinite(y)
            if hit.any():
                any_accident = True
                a.scatter(x[hit], y[hit], s=190, facecolors="none", edgecolors="tab:red", linewidths=1.8, zorder=4)
            missing = ~np.isfinite(y)
            if missing.any():
                any_missing = True
                low = blended_transform_factory(a.transData, a.transAxes)
                a.scatter(x[missing], np.full(missing.sum(), 0.04), transform=low, marker="x", s=30, color="0.45",
                          zorder=3, clip_on=False)
            a.axhline(limit, color="tab:red", ls="--", lw=1.1)
            if v.n <= 12:
                for i in np.flatnonzero(np.isfinite(y)):
                    a.annotate(str(v.number[i]), (x[i], y[i]), xytext=(5, 4), textcoords="offset points",
                               fontsize=7, color="0.3")
            if r == 0:
                a.set_title(_window_title(v.windows[j], lim), fontsize=10)
            if c == 0:
                fails = "fails above" if side == "above" else "fails at or below"
                a.set_ylabel(f"{criterion.replace('_', ' ')}\n" + axis_label(quantity, target)
                             + f"\n({fails} {num(limit)} {unit_label(target)})".replace(" -)", ")"), fontsize=9)
        finite = values[:, wins][np.isfinite(values[:, wins])]
        hi = max([limit] + ([float(finite.max())] if finite.size else []))
        lo = min([limit, 0.0] + ([float(finite.min())] if finite.size else []))
        pad = 0.08 * (hi - lo or 1.0)
        grid[r, 0].set_ylim(lo - (pad if lo < 0 else 0.0), hi + pad)
    for c in range(len(wins)):
        grid[-1, c].set_xlabel(axis_label("entry time into the model", "s"))
    if x.size:
        span = float(np.ptp(x)) or 1.0
        grid[0, 0].set_xlim(float(x.min()) - 0.06 * span, float(x.max()) + 0.06 * span)
    handles = _type_lane_handles(v)
    handles.append(Line2D([], [], color="tab:red", ls="--", lw=1.1, label="the criterion's limit"))
    handles.append(Line2D([], [], ls="none", marker="o", ms=7, mfc="0.6", mec="0.15", label="judged (a verdict)"))
    if any_hollow:
        handles.append(Line2D([], [], ls="none", marker="o", ms=7, mfc="white", mec="0.3",
                              label="no verdict (-1): window not crossed whole, or the vehicle lost in it "
                                    "(its peak so far)"))
    if any_accident:
        handles.append(Line2D([], [], ls="none", marker="o", ms=13, mfc="none", mec="tab:red", mew=1.8,
                              label="accident"))
    if any_missing:
        handles.append(Line2D([], [], ls="none", marker="x", ms=6, color="0.45",
                              label="no peak: window not reached, or the vehicle lost before it"))
    _outside_legend(fig, grid[-1, 0], handles, own, ncols=4)
    return fig


def _histories(d: ResultsFile, v: Vehicles) -> list[tuple[int, ResultsGroup]]:
    out = []
    for i in range(v.n):
        h = d.groups.get(f"vehicles/v{int(v.number[i]):04d}")
        if h is not None and "t" in h and "body_X" in h:
            out.append((i, h))
    return out


def _along_deck(d: ResultsFile, lim: Limits, ax):
    from matplotlib.lines import Line2D

    v = Vehicles.of(d.groups["traffic"], d.path)
    hs = _histories(d, v)
    if not hs:
        raise ConfigError(f"{d.path}: a traffic run without vehicle histories (/vehicles/v0001 ...)")
    thr = lim.thresholds
    fig, grid, own = _grid(ax, (3, 1), "along_deck", (11.0, 9.0), sharex=True)
    axes = grid[:, 0]
    colours = v.colours()
    relative = lim.deviation_reference == "window_entry"
    rows = [
        ("ltr_v", "load transfer ratio\nLTR_v (load to the left +)", "1", float(thr.ltr), "overturning limits"),
        ("lateral_displacement",
         "lateral deviation\nsince entering the deck" if relative else "lateral displacement\nfrom the lane centre",
         "m", float(thr.lateral_deviation), "course deviation limits"),
        ("yaw", "yaw angle\n(nose left +)", "deg", math.degrees(float(thr.yaw)), "rotation limits"),
    ]
    lost_drawn = ended_drawn = False
    many = len(hs) > 20
    common = Counter(v.type[i] for i, _ in hs)
    hs = sorted(hs, key=lambda ih: -common[v.type[ih[0]]])  # the rarer types drawn last, on top
    for i, h in hs:
        on = np.asarray(h["vehicle_on_deck"], dtype=bool) if "vehicle_on_deck" in h else None
        x = np.asarray(h["body_X"], dtype=float)
        if on is None or not on.any():
            continue
        start = lim.approach_length if lim.approach_length is not None else float(x[on][0])
        idx = np.flatnonzero(on)
        sel = slice(int(idx[0]), int(idx[-1]) + 1)
        xs = x[sel] - start
        ls = "-" if v.direction[i] == "forward" else "--"
        for a, (name, _q, target, _lim, _w) in zip(axes, rows, strict=True):
            if name not in h:
                continue
            y, _ = convert(np.asarray(h[name], dtype=float), h.units.get(name, target) or target, target)
            y = y[sel]
            if name == "lateral_displacement" and relative and y.size:
                y = y - y[0]
            a.plot(xs, y, color=colours[v.type[i]], ls=ls, lw=0.6 if many else 0.9, alpha=0.7 if many else 0.85)
            if v.status[i] in LOST and y.size:
                lost_drawn = True
                a.plot(xs[-1], y[-1], marker="X", ms=9, mfc="black", mec="white", ls="none", zorder=4)
            elif v.status[i] == "incomplete" and y.size and idx[-1] == on.size - 1:  # still on the deck
                ended_drawn = True
                a.plot(xs[-1], y[-1], marker="|", ms=6 if many else 11, mew=1.2 if many else 2, color="0.2",
                       ls="none", zorder=4)
    for a, (_name, quantity, target, limit, words) in zip(axes, rows, strict=True):
        a.axhline(limit, color="tab:red", ls="--", lw=1.1)
        a.axhline(-limit, color="tab:red", ls="--", lw=1.1)
        lo, hi = a.get_ylim()
        reach = max(abs(lo), abs(hi), limit * 1.08)
        a.set_ylim(-reach, reach)
        a.set_ylabel(axis_label(quantity, target))
        a.annotate(f"{words} \u00b1{num(limit)} {unit_label(target)}".replace(" -", ""), xy=(1.0, limit),
                   xycoords=("axes fraction", "data"), xytext=(-4, -3), textcoords="offset points", ha="right",
                   va="top", fontsize=8, color="tab:red")
    for k, (x, lanes) in enumerate(lim.towers):
        for a in axes:
            a.axvline(x, color="0.35", ls=":", lw=1.2, zorder=1,
                      label=(f"tower centre{'s' if len(lim.towers) > 1 else ''}" + (f" ({lanes})" if lanes else ""))
                      if k == 0 and a is axes[0] else None)
    axes[-1].set_xlabel(axis_label("distance along the deck from the end the vehicle enters by", "m"))
    handles = [Line2D([], [], color=colours[t], lw=1.6, label=t) for t in v.types()]
    dirs = set(v.direction[i] for i, _ in hs)
    if len(dirs) > 1:
        handles += [Line2D([], [], color="0.3", ls="-", label="forward lanes"),
                    Line2D([], [], color="0.3", ls="--", label="backward lanes")]
    if lost_drawn:
        handles.append(Line2D([], [], ls="none", marker="X", ms=9, mfc="black", mec="white",
                              label="vehicle lost here (rolled over, left the lane or failed)"))
    if ended_drawn:
        handles.append(Line2D([], [], ls="none", marker="|", ms=11, mew=2, color="0.2",
                              label="the run ended with the vehicle on the deck"))
    handles.append(Line2D([], [], color="tab:red", ls="--", lw=1.1, label="the criterion's limits"))
    handles += axes[0].get_legend_handles_labels()[0]  # the towers
    _outside_legend(fig, axes[-1], handles, own, ncols=min(6, len(handles)))
    return fig


COMFORT_SERIES = (
    ("a_v", "a_v total value", "black", "o"),
    ("a_wy", "a_wy lateral (W_d)", "tab:blue", "s"),
    ("a_wz", "a_wz vertical (W_k)", "tab:red", "^"),
)
"""The comfort values drawn: dataset, words, colour, marker (as a grid sweep's comfort figure)."""


def _comfort(d: ResultsFile, lim: Limits, ax):
    from matplotlib.lines import Line2D

    g = d.groups["traffic"]
    v = Vehicles.of(g, d.path)
    series = [s for s in COMFORT_SERIES if s[0] in g]
    if not series or not any(np.isfinite(np.asarray(g[s[0]], dtype=float)).any() for s in series):
        raise ConfigError(f"{d.path}: no vehicle of the traffic run has comfort values (comfort.enabled, and a "
                          "vehicle that crossed the deck whole)")
    fig, grid, own = _grid(ax, (1, 3), "comfort", (13.0, 6.8), gridspec_kw={"width_ratios": [3.2, 2.4, 1.4]})
    by_speed, by_type, ladder = grid[0]
    if by_type.get_shared_y_axes().get_siblings(by_type) == [by_type]:
        by_type.sharey(by_speed)
    values = {name: np.asarray(g[name], dtype=float).ravel() for name, *_ in series}
    top = max(float(np.nanmax(vals)) if np.isfinite(vals).any() else 0.0 for vals in values.values())
    top, shown = comfort_scale_limits(top)
    unit = g.units.get("a_v", "m/s^2") or "m/s^2"
    types = v.types()
    deck = v.windows.index("deck") if "deck" in v.windows else 0
    accident = (v.accident[:, deck, :] == 1).any(axis=1) if v.n else np.zeros(0, dtype=bool)
    offsets = np.linspace(-0.27, 0.27, len(series)) if len(series) > 1 else np.zeros(1)
    for (name, _words, colour, marker), off in zip(series, offsets, strict=True):
        y = values[name]
        ok = np.isfinite(y)
        by_speed.plot(v.speed_kmh[ok], y[ok], ls="none", marker=marker, ms=7 if name == "a_v" else 5.5,
                      color=colour, mec="0.15" if name == "a_v" else colour, alpha=0.9)
        for k, t in enumerate(types):
            sel = ok & np.array([x == t for x in v.type])
            m = int(sel.sum())
            if not m:
                if name == series[0][0]:
                    by_type.annotate("no value", (k, 0.0), xytext=(0, 6), textcoords="offset points", ha="center",
                                     fontsize=8, color="0.4")
                continue
            spread = np.linspace(-0.07, 0.07, m) if m > 1 else np.zeros(1)
            by_type.plot(k + off + spread, y[sel], ls="none", marker=marker, ms=6 if name == "a_v" else 5,
                         color=colour, mec="0.15" if name == "a_v" else colour, alpha=0.9)
    if "a_v" in values:
        ring = accident & np.isfinite(values["a_v"])
        if ring.any():
            by_speed.plot(v.speed_kmh[ring], values["a_v"][ring], ls="none", marker="o", ms=15, mfc="none",
                          mec="tab:red", mew=2)
    for a in (by_speed, by_type):
        for e in shown:
            a.axhline(e, color="0.45", lw=0.8, ls=":", zorder=0)
    by_speed.set_ylim(0.0, top)
    by_speed.set_xlabel(axis_label("vehicle speed", g.units.get("speed_kmh", "km/h") or "km/h"))
    by_speed.set_ylabel(axis_label("frequency-weighted r.m.s. seat acceleration", unit))
    finite_speeds = v.speed_kmh[np.isfinite(v.speed_kmh)]
    if finite_speeds.size:
        lo, hi = float(finite_speeds.min()), float(finite_speeds.max())
        pad = max(0.08 * (hi - lo), 3.0)
        by_speed.set_xlim(lo - pad, hi + pad)
    by_speed.set_title("against the vehicle's speed", fontsize=9.5)
    counts = Counter(v.type)
    by_type.set_xticks(range(len(types)), [textwrap.fill(t.replace("_", " "), 10) + f"\n({counts[t]})" for t in types],
                       fontsize=8.5)
    by_type.set_xlim(-0.6, len(types) - 0.4)
    by_type.grid(False, axis="x")
    by_type.set_xlabel("vehicle type (vehicles)")
    by_type.set_title("by vehicle type", fontsize=9.5)
    by_type.tick_params(labelleft=False)
    draw_comfort_scale(ladder, top, shown, unit)
    handles = [Line2D([], [], ls="none", marker=m, ms=7, color=c, mec="0.15" if n == "a_v" else c, label=w)
               for n, w, c, m in series]
    if "a_v" in values and (accident & np.isfinite(values["a_v"])).any():
        handles.append(Line2D([], [], ls="none", marker="o", ms=13, mfc="none", mec="tab:red", mew=2,
                              label="vehicle with a safety accident on the deck"))
    if shown:
        handles.append(Line2D([], [], color="0.45", lw=0.8, ls=":", label="ISO 2631-1 comfort range limits (right)"))
    _outside_legend(fig, by_speed, handles, own, ncols=min(5, len(handles)))
    return fig


_DRAWERS = {"bridge": _bridge, "verdicts": _verdicts, "peaks": _peaks, "along_deck": _along_deck,
            "comfort": _comfort}


def draw_traffic_run(canvas: Canvas, data: ResultsFile, case: CaseConfig | None = None) -> None:
    """The figures of a traffic run file: ``traffic_bridge.png`` (vehicles on the deck and the
    midspan responses against time) and ``bridge_spectra.png`` (their spectra), then
    ``traffic_verdicts.png`` (every vehicle's verdict per window and criterion),
    ``traffic_peaks.png`` (the peak metrics against the entry time, with the limits),
    ``traffic_along_deck.png`` (the vehicles' histories along the deck; with ``/vehicles``)
    and ``traffic_comfort.png`` (with comfort values): :func:`plot_traffic`.

    Parameters
    ----------
    canvas : Canvas
        Where the figures go.
    data : ResultsFile
        The traffic run file (``/bridge``, ``/traffic``, optionally ``/modes``, ``/vehicles``).
    case : CaseConfig, optional
        Its validated config (the limits and the summary line); without it, the limits the
        stored config's text gives (an older file whose config no longer validates).
    """
    lim = Limits.of(case) if case is not None else Limits.stored(data)
    g = data.groups["traffic"]
    v = Vehicles.of(g, data.path)
    b = data.groups["bridge"]
    traffic = v.summary()
    on = np.asarray(b["vehicles_on_deck"], dtype=float)
    bridge_note = f"at most {int(on.max()) if on.size else 0} vehicles on the deck at once"
    if "iterations_mean" in b.attrs:
        bridge_note += (f"; vehicle-bridge iterations per step: mean {num(b.attrs['iterations_mean'])}, "
                        f"max {int(b.attrs.get('iterations_max', 0))}")
    head = f"{traffic}\n{bridge_note}"
    canvas.save(_bridge(data, lim, None), "traffic_bridge.png",
                "Midspan responses of the bridge under the traffic and the wind", f"{head}\n{lim.summary}")
    if "spectrum_f" in b:
        draw_bridge_spectra(canvas, data, "Amplitude spectra of the midspan responses under the traffic",
                            f"{traffic}\n{lim.summary}")
    wins = v.drawn_windows()
    skipped = [w for j, w in enumerate(v.windows) if j not in wins]
    skipped_note = (f"; not drawn: the {', '.join(skipped)} window{'s' if len(skipped) > 1 else ''} "
                    "(no vehicle reached it)") if skipped else ""
    limits = limits_text(lim.thresholds)
    canvas.save(_verdicts(data, lim, None), "traffic_verdicts.png",
                "Every vehicle's verdict per assessment window and criterion",
                f"{traffic}{skipped_note}\n{limits}\n{lim.summary}")
    canvas.save(_peaks(data, lim, None), "traffic_peaks.png",
                "Every vehicle's peak safety metrics per window, against its entry time",
                f"{traffic}{skipped_note}\n{limits}\n{lim.summary}")
    v_hist = _histories(data, v)
    if any("vehicle_on_deck" in h and np.asarray(h["vehicle_on_deck"], dtype=bool).any() for _, h in v_hist):
        ref = ("lateral deviation from where the vehicle enters the deck" if lim.deviation_reference == "window_entry"
               else "lateral displacement from the lane centre")
        canvas.save(_along_deck(data, lim, None), "traffic_along_deck.png",
                    "Every vehicle's load transfer, lateral deviation and yaw along the deck",
                    f"{traffic}\nsampled histories (/vehicles) while the vehicle's cg is over the deck; {ref}; "
                    f"backward lanes measured from the deck's other end\n{lim.summary}")
    comfort_values = [np.asarray(g[name], dtype=float) for name, *_ in COMFORT_SERIES if name in g]
    if any(np.isfinite(c).any() for c in comfort_values):
        have = int(np.isfinite(np.asarray(g["a_v"], dtype=float)).sum()) if "a_v" in g else 0
        without = v.n - have
        note = (f" (the other {without}: not over the whole deck, or lost)" if without else "")
        canvas.save(_comfort(data, lim, None), "traffic_comfort.png",
                    "Ride comfort of every vehicle over the deck (driver's seat, ISO 2631-1)",
                    f"{traffic}\nfrequency-weighted r.m.s. over the deck, a_v with k_y {num(lim.k_y)}, "
                    f"k_z {num(lim.k_z)}; {have} of {v.n} vehicles have comfort values{note}\n{lim.summary}")


__all__ = ["TRAFFIC_FIGURES", "Limits", "Vehicles", "draw_traffic_run", "limits_text", "plot_traffic"]
