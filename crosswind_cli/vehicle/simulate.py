"""One simulation of the lorry on the ground: config -> arrays -> RK4 kernel -> histories
and safety metrics (thesis 4.6.1, Figure 4.9). The runner of every kind of case (ground,
crossing, bridge alone) is :mod:`crosswind_cli.simulation`.
"""

from __future__ import annotations

import dataclasses
import json
import math
import threading
from collections import OrderedDict
from dataclasses import dataclass, field

import numpy as np

from ..assessment.safety import SafetyMetrics, assess_safety, load_transfer_ratios, not_assessed
from ..config.loading import ConfigError
from ..config.models import CaseConfig
from ..road.roughness import RoadGrid, build_road
from ..seeds import STREAM_ROAD, STREAM_WIND, stream_rng
from ..wind.inputs import build_wind_input
from ..wind.turbulence import cached_field
from . import layout as L
from .kernel import integrate_vehicle
from .model import pack_parameters, road_arrays, static_equilibrium

_ROAD_CACHE: OrderedDict[str, RoadGrid] = OrderedDict()
_ROAD_CACHE_SIZE = 32  # a critical sweep's realisations each keep their road while its points run
_ROAD_LOCK = threading.Lock()


def road_for(case: CaseConfig, seed: int) -> RoadGrid:
    """The road realisation of a case and seed, cached in-process (it is deterministic)."""
    key = json.dumps([case.road.model_dump(mode="json"), int(seed)], sort_keys=True)
    with _ROAD_LOCK:
        road = _ROAD_CACHE.get(key)
        if road is None:
            road = build_road(case.road, stream_rng(seed, STREAM_ROAD))
            _ROAD_CACHE[key] = road
            while len(_ROAD_CACHE) > _ROAD_CACHE_SIZE:
                _ROAD_CACHE.popitem(last=False)
        else:
            _ROAD_CACHE.move_to_end(key)
    return road


HISTORY_CHANNELS: dict[str, tuple[int | slice, str, str]] = {
    "t": (L.O_T, "s", "time"),
    "body_X": (L.O_X, "m", "cg position along the road, earth frame"),
    "body_Y": (L.O_Y, "m", "cg lateral position, earth frame (left positive)"),
    "body_Z": (L.O_Z, "m", "cg height above the mean road plane"),
    "roll": (L.O_ROLL, "rad", "roll angle phi (left side up positive)"),
    "pitch": (L.O_PITCH, "rad", "pitch angle theta (nose down positive)"),
    "yaw": (L.O_YAW, "rad", "yaw angle psi (nose left positive)"),
    "steer": (L.O_STEER, "rad", "front road-wheel steer angle (left positive) = driver output / steering_ratio"),
    "body_vY": (L.O_VY_EARTH, "m/s", "cg lateral velocity, earth frame"),
    "wheel_Fz": (slice(L.O_FZ, L.O_FZ + 4), "N", "tyre normal forces W1..W4"),
    "wheel_Fy": (slice(L.O_FY, L.O_FY + 4), "N", "tyre lateral (Dugoff) forces W1..W4, wheel frame"),
    "wheel_Z": (slice(L.O_ZW, L.O_ZW + 4), "m", "wheel-centre heights W1..W4, earth frame"),
    "wheel_Y": (slice(L.O_YW, L.O_YW + 4), "m", "wheel-centre lateral positions W1..W4, earth frame"),
    "wind_Y": (L.O_WIND_Y, "m/s", "lateral wind at the vehicle, earth frame"),
    "relative_wind_speed": (L.O_U_REL, "m/s", "relative wind speed U_re"),
    "relative_wind_yaw": (L.O_YAW_WIND, "deg", "relative wind yaw angle alpha_w"),
    "seat_ay": (L.O_SEAT_AY, "m/s^2", "driver-seat acceleration along body y"),
    "seat_az": (L.O_SEAT_AZ, "m/s^2", "driver-seat acceleration along body z"),
}
TOWER_CHANNELS: dict[str, tuple[int | slice, str, str]] = {
    "tower_z_vt": (L.O_ZVT, "m", "vehicle head past the nearest tower's downstream boundary z_vt (8.4)"),
    "shielding_ratio": (slice(L.O_SR, L.O_SR + 5), "1", "shielding ratios SR_S, SR_L, SR_P, SR_Y, SR_R applied"),
}


@dataclass
class RunResult:
    """Histories and safety metrics of one run."""

    out: np.ndarray
    seed: int
    window: tuple[float, float]
    metrics: SafetyMetrics
    history: dict[str, np.ndarray] = field(default_factory=dict)
    comfort: object | None = None  # assessment.ride.ComfortResult when comfort is enabled
    bridge: object | None = None  # bridge.buffeting.BridgeRun of a crossing
    iterations: np.ndarray | None = None  # vehicle-bridge iterations per step of a crossing
    end: int = L.END_COMPLETED  # how the kernel ended the run (layout.END_*)

    @property
    def status(self) -> str:
        """How the run ended (assessment.safety.RUN_STATUSES)."""
        return self.metrics.status

    def point_metrics(self) -> dict:
        """The per-point metrics a sweep records: safety, and comfort when evaluated."""
        out = self.metrics.as_dict()
        if self.comfort is not None:
            out.update(self.comfort.metrics())
        return out

    def channel(self, name: str) -> np.ndarray:
        return self.history[name]


FIELD_MARGIN = 20.0
"""Road length added beyond the vehicle's last position when a field covers the run [m]."""


def field_extent(case: CaseConfig, min_length: float = 0.0) -> tuple[float, float]:
    """Road length [m] and duration [s] a turbulent field must cover for this run; at least
    ``min_length`` of road (a bridge's far end) [m]."""
    t_end = case.end_time()
    return max(case.vehicle.speed * t_end, min_length) + FIELD_MARGIN, t_end + 1.0


def wind_field_for(case: CaseConfig, seed: int, min_length: float = 0.0):
    """The turbulent field of a case (None without turbulence), cached in-process; it covers
    at least ``min_length`` of road [m]."""
    turb = case.wind.turbulence
    if turb is None:
        return None
    need_length, need_duration = field_extent(case, min_length)
    length = turb.length if turb.length is not None else need_length
    duration = turb.duration if turb.duration is not None else need_duration
    if length < need_length - FIELD_MARGIN or duration < case.end_time():
        raise ConfigError(
            f"wind.turbulence: the field ({length:g} m, {duration:g} s) does not cover the run "
            f"({need_length - FIELD_MARGIN:.1f} m, {case.end_time():g} s); raise length/duration or leave them null"
        )

    def rngs():
        return stream_rng(seed, STREAM_WIND), stream_rng(seed, STREAM_WIND + 100)

    return cached_field(turb, case.wind.mean_speed, length, duration, seed, rngs)


def check_time_step(case: CaseConfig, p: np.ndarray | None = None, wind=None, where: str = "") -> float:
    """The RK4 stability limit of the case's vehicle [s]; a larger ``simulation.time_step``
    raises ConfigError naming the limit (``vehicle.stability``)."""
    from .stability import stable_time_step

    if p is None:
        wind = build_wind_input(case.wind, None)
        p = pack_parameters(case, wind)
    limit = stable_time_step(p, wind)
    dt = case.simulation.time_step
    if dt > limit:
        prefix = f"{where}: " if where else ""
        raise ConfigError(
            f"{prefix}simulation.time_step: {dt:g} s is beyond the RK4 stability limit {limit:.4g} s of this "
            f"vehicle (its stiffest mode, at {case.vehicle.speed * 3.6:.4g} km/h); use at most {limit:.4g} s "
            "(0.001-0.002 s are the tested values)"
        )
    return limit


def prepare(case: CaseConfig, seed: int, min_length: float = 0.0, road_seed: int | None = None):
    """Pack a case into the kernel's arrays (done once per run, outside the kernel); the wind
    field covers at least ``min_length`` of road [m]; the road draws from ``road_seed`` when
    given (else from ``seed``). A time step beyond the kernel's stable range is refused."""
    wind = build_wind_input(case.wind, wind_field_for(case, seed, min_length))
    p = pack_parameters(case, wind)
    check_time_step(case, p, wind)
    road_z, road_geom = road_arrays(road_for(case, seed if road_seed is None else road_seed))
    s0 = static_equilibrium(p, road_z, road_geom, wind, lateral_position=0.0)
    return p, road_z, road_geom, wind, s0


def simulate_ground(case: CaseConfig, seed: int | None = None, road_seed: int | None = None) -> RunResult:
    """Run one case of the vehicle on the ground (the road, its wind and towers; no bridge).

    Parameters
    ----------
    case : CaseConfig
        The validated case (``case.bridge`` must be null: a crossing is
        :func:`crosswind_cli.simulation.simulate`'s).
    seed : int, optional
        Seed of the point's random streams; the case's ``seed`` by default.
    road_seed : int, optional
        Seed of the road alone (a fragility sweep keeps one road for all wind realisations).
    """
    if case.bridge is not None:
        raise ValueError("simulate_ground: the case has a bridge; run it with crosswind_cli.simulation.simulate")
    seed = case.seed if seed is None else int(seed)
    p, road_z, road_geom, wind, s0 = prepare(case, seed, road_seed=road_seed)
    dt = case.simulation.time_step
    n_steps = int(round(case.end_time() / dt))
    out, _, end = integrate_vehicle(s0, p, road_z, road_geom, wind.field_u, wind.field_w, wind.field_geom, n_steps,
                                    dt)
    return run_result(case, seed, out, s0, end)


def tower_window_mask(case: CaseConfig, body_X: np.ndarray) -> np.ndarray:
    """True while the cg is within half of towers.window_widths tower widths of a tower (8.5)."""
    half = 0.5 * case.towers.window_widths * case.towers.width
    mask = np.zeros(body_X.shape, dtype=bool)
    for x in case.tower_positions():
        mask |= np.abs(body_X - x) <= half
    return mask


def _first_index(flags: np.ndarray) -> int:
    idx = np.flatnonzero(flags)
    return int(idx[0]) if idx.size else -1


def assess_run(case: CaseConfig, history: dict[str, np.ndarray], end: int) -> SafetyMetrics:
    """The safety metrics of a run's histories, and how the run ended (``status``).

    A numerical failure gives no verdict (``failed_numerics``). A vehicle that left its lane
    (cg offset beyond half of ``assessment.lane_width``) or rolled over before the window
    is ``lost_before_window``: its verdicts do not measure the gust or the tower and are not
    counted. Within the window, rolling over is overturning (the run ends there, so the
    LTRs are those up to then) and leaving the lane a course deviation.
    """
    t = history["t"]
    t_end = float(t[-1])
    if end == L.END_NON_FINITE:
        return not_assessed("failed_numerics", t_end)
    lateral = history["lateral_displacement"]
    window = case.window_bounds()
    if case.assessment.window == "towers":
        sel = tower_window_mask(case, history["body_X"])
    else:
        sel = (t >= window[0] - 1e-12) & (t <= window[1] + 1e-12)
    i_lane = _first_index(np.abs(lateral) > 0.5 * case.assessment.lane_width)
    i_event = i_lane
    if end in (L.END_ROLLED_OVER, L.END_LEFT_ROAD) and i_event < 0:
        i_event = t.size - 1
    t_lost = float(t[i_event]) if i_event >= 0 else math.nan
    i_entry = _first_index(sel)
    if i_entry < 0 or (0 <= i_event < i_entry):
        return not_assessed("lost_before_window", t_end, t_lost)
    metrics = assess_safety(t, lateral, history["yaw"], history["wheel_Fz"], window, case.assessment.thresholds,
                            mask=sel, wind=history["wind_Y"], reference=case.assessment.deviation_reference)
    status = "ok"
    changes: dict = {}
    if end == L.END_ROLLED_OVER:
        status = "rolled_over"
        if sel[-1] and not metrics.overturning:  # it rolled over inside the window
            changes |= {"overturning": True, "time_overturning": t_end}
    elif i_lane >= 0 or end == L.END_LEFT_ROAD:
        status = "left_lane"
        if sel[i_event] and not metrics.course_deviation:  # it left its lane inside the window
            changes |= {"course_deviation": True, "time_course_deviation": t_lost}
    return dataclasses.replace(metrics, status=status, time_lost=t_lost, **changes)


def run_result(case: CaseConfig, seed: int, out: np.ndarray, s0: np.ndarray, end: int = L.END_COMPLETED) -> RunResult:
    """Histories, safety metrics and (when on) comfort of the kernel's output channels."""
    history = {name: out[:, col] for name, (col, _, _) in HISTORY_CHANNELS.items()}
    if case.towers is not None:
        history |= {name: out[:, col] for name, (col, _, _) in TOWER_CHANNELS.items()}
    ltr_f, ltr_r, ltr_v = load_transfer_ratios(history["wheel_Fz"])
    history["ltr_f"] = ltr_f
    history["ltr_r"] = ltr_r
    history["ltr_v"] = ltr_v
    history["lateral_displacement"] = history["body_Y"] - s0[L.S_Y]
    metrics = assess_run(case, history, end)
    comfort = None
    if case.comfort.enabled:
        from ..assessment.ride import assess_comfort, comfort_not_evaluated

        if metrics.status == "ok" and end == L.END_COMPLETED:
            comfort = assess_comfort(history["t"], history["body_X"], history["seat_ay"], history["seat_az"],
                                     history["steer"], case.comfort)
        else:
            comfort = comfort_not_evaluated(metrics.status)
    return RunResult(out=out, seed=seed, window=case.window_bounds(), metrics=metrics, history=history,
                     comfort=comfort, end=end)


HISTORY_UNITS = {name: unit for name, (_, unit, _) in (HISTORY_CHANNELS | TOWER_CHANNELS).items()} | {
    "ltr_f": "1",
    "ltr_r": "1",
    "ltr_v": "1",
    "lateral_displacement": "m",
    "vehicle_on_deck": "1",
    "deck_vertical_under_vehicle": "m",
}
HISTORY_DESCRIPTIONS = {name: desc for name, (_, _, desc) in (HISTORY_CHANNELS | TOWER_CHANNELS).items()} | {
    "ltr_f": "load transfer ratio of the front axle (4.53a)",
    "ltr_r": "load transfer ratio of the rear axle (4.53b)",
    "ltr_v": "load transfer ratio of the whole vehicle (4.54)",
    "lateral_displacement": "lateral displacement of the cg from its lane",
    "vehicle_on_deck": "true while the cg is over the bridge deck",
    "deck_vertical_under_vehicle": "vertical displacement of the deck surface under the cg",
}
