"""One simulation of the lorry on the ground (thesis 4.6, Figures 4.9 and 4.10): config ->
arrays -> RK4 kernel -> histories, safety metrics and ride comfort. The runner of every kind of case (ground,
crossing, bridge alone) is :mod:`crosswind_cli.simulation`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ..assessment.ride import ComfortResult, assess_comfort, comfort_not_evaluated
from ..assessment.safety import (
    SafetyMetrics,
    assess_safety,
    combination_criteria,
    load_transfer_ratios,
    loss_cause,
    not_assessed,
    unit_ltr,
)
from ..cache import KeyedCache, cache_key
from ..config.models import CaseConfig
from ..config.units import kmh
from ..constants import JACKKNIFE_ANGLE
from ..errors import ConfigError
from ..road.roughness import RoadGrid, build_road
from ..seeds import STREAM_ROAD, STREAM_WIND, stream_rng
from ..wind.inputs import build_wind_input
from ..wind.turbulence import cached_field
from . import layout as L
from .articulated import layout as A
from .articulated.layout import END_JACKKNIFED
from .kernel import integrate_vehicle
from .model import pack_parameters, place_road, road_arrays, starting_state
from .steady_wind import steady_demand

ROADS: KeyedCache[RoadGrid] = KeyedCache(32, "road realisations")
"""Road realisations by road config and seed (a critical sweep's realisations each keep their
road while its points run)."""


def road_for(case: CaseConfig, seed: int) -> RoadGrid:
    """The road realisation of a case and seed, cached in-process (it is deterministic).

    Parameters
    ----------
    case : CaseConfig
        The case (its ``road``).
    seed : int
        Seed of the road's random stream.

    Returns
    -------
    RoadGrid
        Road heights [m] on the grid (cached; do not modify).

    References
    ----------
    Thesis 4.4 (roughness in line, 4.4.1, and in plane, 4.4.2).
    """
    return ROADS.get(cache_key(case.road.model_dump(mode="json"), int(seed)),
                     lambda: build_road(case.road, stream_rng(seed, STREAM_ROAD)))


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

ARTICULATED_CHANNELS: dict[str, tuple[int | slice, str, str]] = {
    "trailer_X": (A.OA_X2, "m", "trailer cg position along the road, earth frame"),
    "trailer_Y": (A.OA_Y2, "m", "trailer cg lateral position, earth frame (left positive)"),
    "trailer_Z": (A.OA_Z2, "m", "trailer cg height above the mean road plane"),
    "trailer_roll": (A.OA_ROLL2, "rad", "trailer roll angle"),
    "trailer_pitch": (A.OA_PITCH2, "rad", "trailer pitch angle"),
    "trailer_yaw": (A.OA_YAW2, "rad", "trailer yaw angle"),
    "trailer_vY": (A.OA_VY2_EARTH, "m/s", "trailer cg lateral velocity, earth frame"),
    "articulation": (A.OA_ARTICULATION, "rad", "articulation angle, tractor yaw less trailer yaw"),
    "articulation_rate": (A.OA_ARTICULATION_RATE, "rad/s", "articulation angle's rate"),
    "coupling_force": (slice(A.OA_HITCH_F, A.OA_HITCH_F + 3), "N", "the fifth wheel's force on the trailer, earth X, Y, Z"),
    "coupling_roll": (A.OA_ROLL_COUPLING, "rad", "trailer roll relative to the tractor about its x axis"),
    "trailer_relative_wind_speed": (A.OA_U_REL2, "m/s", "trailer's relative wind speed"),
    "trailer_relative_wind_yaw": (A.OA_YAW_WIND2, "deg", "trailer's relative wind yaw angle"),
}
"""An articulated lorry's further histories (the tractor's are the lorry's, ``HISTORY_CHANNELS``);
its trailer's wheel sets' (right, left per axle, front to rear) are ``TRAILER_WHEEL_CHANNELS``."""
TRAILER_WHEEL_CHANNELS: dict[str, tuple[int, str, str]] = {
    "trailer_wheel_Fz": (A.OA_FZ2, "N", "trailer tyre normal forces, per axle right then left, front to rear"),
    "trailer_wheel_Fy": (A.OA_FY2, "N", "trailer tyre lateral (Dugoff) forces, wheel frame"),
    "trailer_wheel_Z": (A.OA_ZW2, "m", "trailer wheel-centre heights, earth frame"),
    "trailer_wheel_Y": (A.OA_YW2, "m", "trailer wheel-centre lateral positions, earth frame"),
}
TRAILER_TOWER_CHANNELS: dict[str, tuple[int | slice, str, str]] = {
    "trailer_tower_z_vt": (A.OA_ZVT2, "m", "trailer head past the nearest tower's downstream boundary z_vt (8.4)"),
    "trailer_shielding_ratio": (slice(A.OA_SR2, A.OA_SR2 + 5), "1", "trailer's shielding ratios SR_S .. SR_R applied"),
}


@dataclass
class VehicleRun:
    """The vehicle's part of one run: its output channels, histories, verdicts and comfort.

    Attributes
    ----------
    out : ndarray, shape (n_steps + 1, layout.N_OUT)
        The kernel's output channels per time step (``layout.O_*``; SI units).
    seed : int
        Seed of the run's random streams.
    window : (float, float)
        Assessment window [s].
    metrics : SafetyMetrics
        Safety metrics in the window and how the run ended (``metrics.status``).
    history : dict of str to ndarray
        Named histories, units in ``HISTORY_UNITS`` (SI; angles in rad but the relative wind
        yaw in deg).
    comfort : ComfortResult or None
        ISO 2631-1 ride comfort when ``comfort.enabled`` (NaN with the reason when the run did
        not end ok).
    end : int
        How the kernel ended the run (``layout.END_*``).

    References
    ----------
    Thesis 4.6.1 (safety: LTR, lateral deviation, yaw) and 4.6.2 (ride comfort).
    """

    out: np.ndarray
    seed: int
    window: tuple[float, float]
    metrics: SafetyMetrics
    history: dict[str, np.ndarray] = field(default_factory=dict)
    comfort: ComfortResult | None = None
    end: int = L.END_COMPLETED

    @property
    def status(self) -> str:
        """How the run ended: one of ``assessment.safety.RUN_STATUSES``."""
        return self.metrics.status

    def point_metrics(self) -> dict:
        """The per-point metrics a sweep records: safety, and comfort when evaluated.

        Returns
        -------
        dict
            Metric name to value (units in ``assessment.safety.METRIC_UNITS`` and
            ``assessment.ride.COMFORT_UNITS``).
        """
        out = self.metrics.as_dict()
        if self.comfort is not None:
            out.update(self.comfort.metrics())
        return out


FIELD_MARGIN = 20.0
"""Road length added beyond the vehicle's last position when a field covers the run [m]."""


def field_extent(case: CaseConfig, min_length: float = 0.0) -> tuple[float, float]:
    """Road length and duration a turbulent field must cover for this run.

    Parameters
    ----------
    case : CaseConfig
        The case (vehicle speed [m/s], end time [s]).
    min_length : float
        Road the field must cover at least (a bridge's far end) [m].

    Returns
    -------
    length : float
        max(speed x end time, min_length) + ``FIELD_MARGIN`` [m].
    duration : float
        End time + 1 [s].
    """
    t_end = case.end_time()
    return max(case.vehicle.speed * t_end, min_length) + FIELD_MARGIN, t_end + 1.0


def wind_field_for(case: CaseConfig, seed: int, min_length: float = 0.0):
    """The turbulent field of a case, cached in-process.

    Parameters
    ----------
    case : CaseConfig
        The case (``wind.turbulence``, ``wind.mean_speed`` [m/s]).
    seed : int
        Seed of the wind's random streams.
    min_length : float
        Road the field must cover at least [m].

    Returns
    -------
    TurbulentField or None
        Fluctuations u, w [m/s] along the road; None without turbulence.

    Raises
    ------
    ConfigError
        If a given ``turbulence.length`` or ``duration`` does not cover the run.

    References
    ----------
    Thesis 4.3.1 (spectral representation, equations 4.29-4.35).
    """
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

    return cached_wind_field(case, seed, length, duration)


def vehicle_wind_field(case: CaseConfig, field):
    """The turbulence the vehicle meets: ``field`` sampled along its nominal path X = V t at
    every RK4 stage (half the time step), as a field of one point (``wind.sampling.path_field``:
    the field's conditional mean given its points plus an independent residual; the kernel
    reads it as any field, in time alone). None without a field; a field of one point as it is.

    Parameters
    ----------
    case : CaseConfig
        The case (vehicle speed [m/s], end time and time step [s]).
    field : TurbulentField or None
        The field along the road (:func:`wind_field_for`).

    Returns
    -------
    TurbulentField or None
        u, w (1, n) [m/s] every half time step from t = 0, through ``aerodynamics.admittance``
        when one is chosen (``aerodynamics.admittance``).

    References
    ----------
    Thesis 4.3.1 (equations 4.29-4.31); docs/assumptions.md, "The wind the vehicle meets (part 16)".
    """
    if field is None or len(field.x) < 2:
        return field
    from ..aerodynamics.admittance import admitted_path_field
    from ..wind.sampling import PATH_STREAM, sampling_rng

    step = 0.5 * case.simulation.time_step
    return admitted_path_field(field, 0.0, case.vehicle.speed, case.end_time() + step, step,
                               sampling_rng(field, PATH_STREAM, 0),  # a run's vehicle is vehicle 0 (as in traffic)
                               vehicle_admittance(case))


def vehicle_admittance(case: CaseConfig):
    """``case.aerodynamics.admittance`` packed for its vehicle (its L_v and speed [m/s], the mean
    wind [m/s] and direction); None for the thesis's quasi-steady loads at one point."""
    from ..aerodynamics.admittance import path_admittance

    if case.aerodynamics.admittance is None:
        return None
    return path_admittance(case.aerodynamics.admittance, case.vehicle.parameters.reference_length,
                           case.vehicle.speed, case.mean_wind_speed, case.wind.road_angle)


def cached_wind_field(case: CaseConfig, seed: int, length: float, duration: float):
    """The turbulent field of ``case.wind`` over ``length`` [m] of road and ``duration`` [s],
    cached in-process (:func:`wind_field_for` sizes it for one vehicle's run; traffic, for
    the whole road).

    Parameters
    ----------
    case : CaseConfig
        The case (``wind.turbulence`` not null, ``wind.mean_speed`` [m/s]).
    seed : int
        Seed of the wind's random streams.
    length, duration : float
        Extent of the field [m] and [s].

    Returns
    -------
    TurbulentField
        Fluctuations u, w [m/s] along the road.
    """

    def rngs():
        return stream_rng(seed, STREAM_WIND), stream_rng(seed, STREAM_WIND + 100)

    return cached_field(case.wind.turbulence, case.mean_wind_speed, length, duration, seed, rngs)


def check_time_step(case: CaseConfig, p: np.ndarray | None = None, wind=None, where: str = "") -> float:
    """The RK4 stability limit of the case's vehicle, checked against ``simulation.time_step``.

    Parameters
    ----------
    case : CaseConfig
        The case.
    p : ndarray, optional
        Its packed parameters, if already made (then ``wind`` too).
    wind : WindInput, optional
        Its packed wind.
    where : str
        Prefix of the error message (e.g. a sweep point).

    Returns
    -------
    float
        The limit [s] (:func:`~crosswind_cli.vehicle.stability.stable_time_step`).

    Raises
    ------
    ConfigError
        If ``simulation.time_step`` exceeds the limit (the message names it).

    References
    ----------
    Thesis 4.6.1 (fourth-order Runge-Kutta).
    """
    from .stability import stable_time_step

    if case.vehicle.articulated:
        from .articulated.model import check_combination_time_step

        return check_combination_time_step(case, where=where)
    if p is None:
        wind = build_wind_input(case.wind, None, case.mean_wind_speed)
        p = pack_parameters(case, wind)
    limit = stable_time_step(p, wind)
    dt = case.simulation.time_step
    if dt > limit:
        prefix = f"{where}: " if where else ""
        raise ConfigError(
            f"{prefix}simulation.time_step: {dt:g} s is beyond the RK4 stability limit {limit:.4g} s of this "
            f"vehicle (its stiffest mode, at {kmh(case.vehicle.speed):.4g} km/h); use at most {limit:.4g} s "
            "(0.001-0.002 s are the tested values)"
        )
    return limit


def prepare(case: CaseConfig, seed: int, min_length: float = 0.0, road_seed: int | None = None):
    """Pack a case into the kernel's arrays (done once per run, outside the kernel).

    Parameters
    ----------
    case : CaseConfig
        The case.
    seed : int
        Seed of the run's random streams.
    min_length : float
        Road the wind field must cover at least [m].
    road_seed : int, optional
        Seed of the road alone; ``seed`` by default.

    Returns
    -------
    p : ndarray (layout.N_PARAM,)
        Packed parameters, with the road's and the wind field's grids (``P_ROAD``,
        ``P_FIELD``).
    road_z, road_geom : ndarray
        Road heights [m] and grid (x0, dx, y0, dy) [m].
    wind : WindInput
        The packed wind.
    s0 : ndarray (layout.N_STATE,)
        The initial state, the static equilibrium at the start.

    Raises
    ------
    ConfigError
        If the time step is beyond the kernel's stable range, the field does not cover the
        run, or the vehicle has no static equilibrium (``EquilibriumError``).
    """
    wind = build_wind_input(case.wind, vehicle_wind_field(case, wind_field_for(case, seed, min_length)),
                            case.mean_wind_speed)
    p = pack_parameters(case, wind)
    check_time_step(case, p, wind)
    road_z, road_geom = road_arrays(road_for(case, seed if road_seed is None else road_seed))
    place_road(p, road_geom)
    s0 = starting_state(p, road_z, road_geom, wind, case)
    return p, road_z, road_geom, wind, s0


def simulate_ground(case: CaseConfig, seed: int | None = None, road_seed: int | None = None) -> VehicleRun:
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

    Returns
    -------
    VehicleRun
        The run's output channels, histories, safety metrics and comfort.

    Raises
    ------
    ValueError
        If the case has a bridge.
    ConfigError
        If the case cannot be prepared (:func:`prepare`).

    References
    ----------
    Thesis 4.6 and Figures 4.9-4.10 (the safety and comfort analyses of the vehicle on the
    ground, fourth-order Runge-Kutta).
    """
    if case.bridge is not None:
        raise ValueError("simulate_ground: the case has a bridge; run it with crosswind_cli.simulation.simulate")
    seed = case.seed if seed is None else int(seed)
    if case.vehicle.articulated:
        raise ValueError("simulate_ground: the case's vehicle is an articulated lorry; run it with "
                         "crosswind_cli.simulation.simulate")
    p, road_z, road_geom, wind, s0 = prepare(case, seed, road_seed=road_seed)
    dt = case.simulation.time_step
    n_steps = int(round(case.end_time() / dt))
    out, _, end = integrate_vehicle(s0, p, road_z, wind.field_u, wind.field_w, n_steps, dt)
    return vehicle_run(case, seed, out, s0, end)


def tower_window_mask(case: CaseConfig, body_X: np.ndarray) -> np.ndarray:
    """Assessment window of a tower passage: where the cg is near a tower.

    Parameters
    ----------
    case : CaseConfig
        A case with ``towers`` (positions [m], width [m], window_widths [-]).
    body_X : ndarray
        The cg's positions along the road [m].

    Returns
    -------
    ndarray of bool
        True while the cg is within half of ``towers.window_widths`` tower widths of a
        tower's centre.

    References
    ----------
    Thesis 8.5 (safety criteria of the vehicle passing by a tower).
    """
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

    Parameters
    ----------
    case : CaseConfig
        The case (window, thresholds, lane width [m]).
    history : dict of str to ndarray
        The run's histories (``t`` [s], ``lateral_displacement`` [m], ``yaw`` [rad],
        ``wheel_Fz`` [N], ``wind_Y`` [m/s], ``body_X`` [m]).
    end : int
        How the kernel ended the run (``layout.END_*``).

    Returns
    -------
    SafetyMetrics
        The verdicts, their times [s] and the run's ``status``.

    References
    ----------
    Thesis 4.6.1 (criteria after Baker 1986: LTR, equations 4.53-4.54, lateral deviation
    0.5 m, yaw 0.2 rad) and 8.5.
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
    half_lane = 0.5 * case.assessment.lane_width
    trailer = history.get("trailer_lateral_displacement")
    out_of_lane = np.abs(lateral) > half_lane
    if trailer is not None:  # an articulated lorry leaves its lane when either unit does
        out_of_lane |= np.abs(trailer) > half_lane
    i_lane = _first_index(out_of_lane)
    i_event = i_lane
    if end in (L.END_ROLLED_OVER, L.END_LEFT_ROAD, END_JACKKNIFED) and i_event < 0:
        i_event = t.size - 1
    t_lost = float(t[i_event]) if i_event >= 0 else math.nan
    i_entry = _first_index(sel)
    cause: dict = {}
    if i_event >= 0:
        steady, mu = None, None
        if trailer is not None:  # the tractor's axles (its wheels W1..W4): the driver's, that hold the course
            mu = tuple(a.tyre_friction_coefficient for a in case.vehicle.parameters.tractor.axles)
        else:
            mu = tuple(mu for _, mu in case.vehicle.parameters.axle_tyres())
            if case.mean_wind_speed > 0.0:
                d = steady_demand(case.vehicle.parameters, case.aerodynamics.vehicle, case.mean_wind_speed,
                                  case.vehicle.speed, case.wind.air_density, direction=case.wind.road_angle)
                steady = (d.front_use, d.rear_use)
        why, use = loss_cause(t, history["wheel_Fy"], history["wheel_Fz"], mu, t_lost,
                              end == L.END_ROLLED_OVER, offset=lateral, steady_use=steady)
        cause = {"loss_cause": why, "loss_friction_use": use}
    if i_entry < 0 or (0 <= i_event < i_entry):
        return dataclasses.replace(not_assessed("lost_before_window", t_end, t_lost), **cause)
    wheel_fz = history["wheel_Fz"]
    if trailer is not None:
        wheel_fz = np.hstack([wheel_fz, history["trailer_wheel_Fz"]])
    metrics = assess_safety(t, lateral, history["yaw"], wheel_fz, window, case.assessment.thresholds,
                            mask=sel, wind=history["wind_Y"], reference=case.assessment.deviation_reference,
                            ltr=(history["ltr_f"], history["ltr_r"], history["ltr_v"]) if "ltr_v" in history else None)
    status = "ok"
    changes: dict = {}
    if trailer is not None:
        changes |= combination_criteria(t, trailer, history["articulation"], history["articulation_rate"],
                                        history["ltr_combination"], sel, case.assessment.deviation_reference,
                                        JACKKNIFE_ANGLE)
    if end == L.END_ROLLED_OVER:
        status = "rolled_over"
        if sel[-1] and not metrics.overturning:  # it rolled over inside the window
            changes |= {"overturning": True, "time_overturning": t_end}
    elif i_lane >= 0 or end in (L.END_LEFT_ROAD, END_JACKKNIFED):
        status = "left_lane"
        if end == END_JACKKNIFED and sel[-1] and not changes.get("jackknife"):  # jack-knifed inside the window
            changes |= {"jackknife": True, "time_jackknife": t_end}
        if sel[i_event] and not metrics.course_deviation:  # it left its lane inside the window
            changes |= {"course_deviation": True, "time_course_deviation": t_lost}
    return dataclasses.replace(metrics, status=status, time_lost=t_lost, **changes, **cause)


def vehicle_run(case: CaseConfig, seed: int, out: np.ndarray, s0: np.ndarray, end: int = L.END_COMPLETED,
                combination: tuple[int, float] | None = None) -> VehicleRun:
    """Histories, safety metrics and (when on) comfort of the kernel's output channels.

    Parameters
    ----------
    case : CaseConfig
        The case.
    seed : int
        Seed of the run.
    out : ndarray (n_steps + 1, layout.N_OUT)
        The kernel's output channels.
    s0 : ndarray (layout.N_STATE,)
        The initial state (the lane position the lateral displacement is measured from).
    end : int
        How the kernel ended the run (``layout.END_*``, ``articulated.layout.END_JACKKNIFED``).
    combination : (int, float), optional
        For an articulated lorry (``out`` its kernel's channels): its trailer's wheel sets and
        its trailer's lateral position at the start [m]. Its ``ltr_f``, ``ltr_r`` are then its
        tractor's and its trailer's (per unit, 4.54 over each unit's wheels), ``ltr_v`` the one
        of larger magnitude at each instant (the combination overturns when either unit does),
        ``ltr_combination`` over all its wheels.

    Returns
    -------
    VehicleRun
        Histories (units in ``HISTORY_UNITS``), with the load transfer ratios and the
        lateral displacement, the safety metrics and the comfort.

    References
    ----------
    Thesis 4.6.1 (equations 4.53-4.54) and 4.6.2 (equation 4.55, ISO 2631-1:1997).
    """
    history = {name: out[:, col] for name, (col, _, _) in HISTORY_CHANNELS.items()}
    if case.towers is not None:
        history |= {name: out[:, col] for name, (col, _, _) in TOWER_CHANNELS.items()}
    if combination is None:
        ltr_f, ltr_r, ltr_v = load_transfer_ratios(history["wheel_Fz"])
    else:
        ltr_f, ltr_r, ltr_v = _combination_history(case, out, history, *combination)
    history["ltr_f"] = ltr_f
    history["ltr_r"] = ltr_r
    history["ltr_v"] = ltr_v
    history["lateral_displacement"] = history["body_Y"] - s0[L.S_Y]
    metrics = assess_run(case, history, end)
    comfort = None
    if case.comfort.enabled:
        if metrics.status == "ok" and end == L.END_COMPLETED:
            comfort = assess_comfort(history["t"], history["body_X"], history["seat_ay"], history["seat_az"],
                                     history["steer"], case.comfort)
        else:
            comfort = comfort_not_evaluated(metrics.status)
    return VehicleRun(out=out, seed=seed, window=case.window_bounds(), metrics=metrics, history=history,
                     comfort=comfort, end=end)


def _combination_history(case: CaseConfig, out: np.ndarray, history: dict, n_sets: int, y0_trailer: float):
    """An articulated lorry's further histories (written into ``history``) and its LTRs."""
    history |= {name: out[:, col] for name, (col, _, _) in ARTICULATED_CHANNELS.items()}
    history |= {name: out[:, col: col + n_sets] for name, (col, _, _) in TRAILER_WHEEL_CHANNELS.items()}
    if case.towers is not None:
        history |= {name: out[:, col] for name, (col, _, _) in TRAILER_TOWER_CHANNELS.items()}
    history["trailer_lateral_displacement"] = history["trailer_Y"] - y0_trailer
    _, _, ltr1 = load_transfer_ratios(history["wheel_Fz"])
    fz2 = history["trailer_wheel_Fz"]
    right2, left2 = fz2[:, 0::2].sum(axis=1), fz2[:, 1::2].sum(axis=1)
    ltr2 = unit_ltr(right2, left2)
    fz1 = history["wheel_Fz"]
    history["ltr_combination"] = unit_ltr(fz1[:, 0] + fz1[:, 1] + right2, fz1[:, 2] + fz1[:, 3] + left2)
    worse = np.where(np.abs(ltr2) >= np.abs(ltr1), ltr2, ltr1)
    return ltr1, ltr2, worse


HISTORY_UNITS = {name: unit for name, (_, unit, _) in (HISTORY_CHANNELS | TOWER_CHANNELS).items()} | {
    "ltr_f": "1",
    "ltr_r": "1",
    "ltr_v": "1",
    "lateral_displacement": "m",
    "vehicle_on_deck": "1",
    "deck_vertical_under_vehicle": "m",
} | {name: unit for name, (_, unit, _) in (ARTICULATED_CHANNELS | TRAILER_WHEEL_CHANNELS
                                            | TRAILER_TOWER_CHANNELS).items()} | {
    "trailer_lateral_displacement": "m",
    "ltr_combination": "1",
}
HISTORY_DESCRIPTIONS = {name: desc for name, (_, _, desc) in (HISTORY_CHANNELS | TOWER_CHANNELS).items()} | {
    "ltr_f": "load transfer ratio of the front axle (4.53a)",
    "ltr_r": "load transfer ratio of the rear axle (4.53b)",
    "ltr_v": "load transfer ratio of the whole vehicle (4.54)",
    "lateral_displacement": "lateral displacement of the cg from its lane",
    "vehicle_on_deck": "true while the cg is over the bridge deck",
    "deck_vertical_under_vehicle": "vertical displacement of the deck surface under the cg",
} | {name: desc for name, (_, _, desc) in (ARTICULATED_CHANNELS | TRAILER_WHEEL_CHANNELS
                                            | TRAILER_TOWER_CHANNELS).items()} | {
    "trailer_lateral_displacement": "lateral displacement of the trailer's cg from its place at the start",
    "ltr_combination": "an articulated lorry's load transfer ratio over all its wheels (4.54)",
}
