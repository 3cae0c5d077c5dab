"""Safety criteria of a vehicle in crosswind (thesis 4.6.1, 2.5.1).

* load transfer ratios LTR_f, LTR_r of the axles (4.53, Cheli et al. 2006) and LTR_v of
  the whole vehicle (4.54);
* within the assessment window: max |LTR_v|, |LTR_f|, |LTR_r|, the maximum course
  deviation (the cg's lateral displacement from its position on entering the window, by
  default, or from its lane centre), the largest offset from the lane centre, max |yaw|,
  the first time each criterion is exceeded, and the verdicts overturning (|LTR_v| > 0.9),
  axle overturning (|LTR_f| or |LTR_r| > 0.9), wheel unloading (a wheel's normal force
  reaches zero), course deviation (> 0.5 m) and rotation (|yaw| > 0.2 rad), after Baker
  (1986);
* how a run ended (``RUN_STATUSES``): only runs that stayed assessable up to their window
  give verdicts; a numerical failure or a vehicle lost before the window gives none.

Wheels in the thesis's order: W1 front-right, W2 rear-right, W3 front-left, W4 rear-left.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from ..config.models import Thresholds

HOP_FRACTION = 0.1
"""Of a wheel group's median load: below it the group (an axle, or the whole vehicle) is
airborne or nearly so, and its load transfer ratio is not defined (``load_transfer_ratios``)."""


def _ratio(num: np.ndarray, den: np.ndarray, floor: float = 0.0) -> np.ndarray:
    """num/den where den exceeds ``floor``; elsewhere (the wheels of the group off the road, or
    nearly) the last defined value holds: an airborne group transfers no load, so its ratio
    keeps what it was when it last carried load (a hop is a wheel-unloading event, not an
    overturning); before the first defined value 0."""
    ok = den > floor
    if ok.all():  # the usual case: every ratio defined
        return np.divide(num, den, dtype=float)
    out = np.zeros_like(num, dtype=float)
    out[ok] = num[ok] / den[ok]
    if not ok.any():
        return out
    idx = np.where(ok, np.arange(len(num)), -1)
    np.maximum.accumulate(idx, out=idx)
    held = np.where(idx >= 0, out[np.maximum(idx, 0)], 0.0)
    out[~ok] = held[~ok]
    return out


def load_transfer_ratios(wheel_fz: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """LTR_f, LTR_r and LTR_v from the normal forces (n, 4) of W1..W4 (4.53, 4.54) [-].

    LTR_f = (F3 - F1) / (F3 + F1), LTR_r = (F4 - F2) / (F4 + F2) and
    LTR_v = (F3 + F4 - F1 - F2) / (F1 + F2 + F3 + F4), positive when the load moves to the
    left wheels W3, W4. Where a group's load (the denominator) is below ``HOP_FRACTION`` of its
    median over the run (the group airborne, or nearly: a wheel hop, not a transfer of load
    across it) the ratio holds its last value from when the group carried load (0 before): an
    overturning passes 0.9 while its axle still carries its load on the other wheel.

    Parameters
    ----------
    wheel_fz : numpy.ndarray
        Tyre normal forces of W1 (front-right), W2 (rear-right), W3 (front-left) and W4
        (rear-left) [N], shape (n, 4).

    Returns
    -------
    ltr_f, ltr_r, ltr_v : numpy.ndarray
        Load transfer ratios of the front axle, the rear axle and the whole vehicle [-],
        shape (n,).

    References
    ----------
    Thesis 4.6.1, equations 4.53a, 4.53b and 4.54 (LTR after Cheli et al. 2006).
    """
    f1, f2, f3, f4 = (wheel_fz[:, i] for i in range(4))
    front, rear = f3 + f1, f4 + f2
    total = f1 + f2 + f3 + f4  # summed in this order: (4.54) as the thesis writes it

    def floor(load: np.ndarray) -> float:
        return HOP_FRACTION * float(np.median(load)) if load.size else 0.0

    ltr_f = _ratio(f3 - f1, front, floor(front))
    ltr_r = _ratio(f4 - f2, rear, floor(rear))
    ltr_v = _ratio(f3 + f4 - f1 - f2, total, floor(total))
    return ltr_f, ltr_r, ltr_v


def unit_ltr(right: np.ndarray, left: np.ndarray) -> np.ndarray:
    """The load transfer ratio (left - right) / (left + right) of a group of wheels from its
    right and left wheels' summed normal forces [N] (4.54 for any group: an articulated lorry's
    unit, or all its wheels), held through a hop as :func:`load_transfer_ratios` holds it [-]."""
    total = left + right
    floor = HOP_FRACTION * float(np.median(total)) if total.size else 0.0
    return _ratio(left - right, total, floor)


def combination_criteria(t: np.ndarray, trailer_lateral: np.ndarray, articulation: np.ndarray,
                         articulation_rate: np.ndarray, ltr_combination: np.ndarray, sel: np.ndarray,
                         reference: str, limit: float) -> dict[str, float | bool]:
    """An articulated lorry's own metrics in the window ``sel`` (``SafetyMetrics``'s
    ``max_abs_ltr_combination`` .. ``time_jackknife``).

    Parameters
    ----------
    t : ndarray (n,)
        Time [s].
    trailer_lateral : ndarray (n,)
        The trailer cg's lateral offset from its place at the start [m].
    articulation, articulation_rate : ndarray (n,)
        The articulation angle [rad] and its rate [rad/s].
    ltr_combination : ndarray (n,)
        The LTR over all the wheels [-].
    sel : ndarray (n,) of bool
        The window's samples.
    reference : {'window_entry', 'lane_centre'}
        What the trailer's course deviation is measured from (as the tractor's).
    limit : float
        The jack-knife angle [rad].

    Returns
    -------
    dict
        The fields' values.
    """
    offset = np.asarray(trailer_lateral, dtype=float)
    lat = np.abs(offset[sel] - window_reference(offset, sel)[sel]) if reference == "window_entry" \
        else np.abs(offset[sel])
    gamma = np.abs(articulation[sel])
    jack = gamma > limit
    return {"max_abs_ltr_combination": float(np.abs(ltr_combination[sel]).max()),
            "max_lateral_trailer": float(lat.max()), "max_abs_articulation": float(gamma.max()),
            "max_abs_articulation_rate": float(np.abs(articulation_rate[sel]).max()),
            "jackknife": bool(jack.any()), "time_jackknife": _first_time(t[sel], jack)}


RUN_STATUSES = ("ok", "rolled_over", "left_lane", "lost_before_window", "failed_numerics")
"""How a run ended, as points record it (``status``):

* ``ok``: it ran to its end, in its lane and within the model's range;
* ``rolled_over``: |roll| passed the tipping angle in (or after) the window: the run ended
  there, the verdict is overturning;
* ``left_lane``: the cg left its lane in (or after) the window: a course deviation;
* ``lost_before_window``: the vehicle left its lane, or rolled over, before the assessment
  window: its verdicts do not measure the gust or the tower and are not counted;
* ``failed_numerics``: the state became non-finite: no verdict at all.
"""

ASSESSED_STATUSES = ("ok", "rolled_over", "left_lane")
"""Statuses whose verdicts count (passes and accidents)."""


@dataclass(frozen=True)
class SafetyMetrics:
    """Safety metrics of one run within its assessment window (units per field).

    Attributes
    ----------
    max_abs_ltr_v, max_abs_ltr_f, max_abs_ltr_r : float
        Largest |LTR_v|, |LTR_f|, |LTR_r| in the window [-].
    max_lateral : float
        Largest course deviation, measured from ``assessment.deviation_reference`` [m].
    max_abs_yaw : float
        Largest |yaw| [rad].
    min_wheel_fz : float
        Smallest tyre normal force of any wheel [N].
    overturning, axle_overturning, wheel_unloading, course_deviation, rotation : bool
        The verdicts: |LTR_v| > ltr, |LTR_f| or |LTR_r| > ltr, a wheel's force <= wheel_load,
        deviation > lateral_deviation, |yaw| > yaw (``Thresholds``).
    time_overturning, time_axle_overturning, time_wheel_unloading, time_course_deviation, time_rotation : float
        First time each criterion is exceeded [s], NaN if never.
    max_wind_in_window : float
        Largest |lateral wind| at the vehicle in the window [m/s].
    accident_wind_speed : float
        The same up to the first overturning or course deviation [m/s], NaN without one.
    max_lane_offset : float
        Largest |offset of the cg from its lane centre| in the window [m].
    lane_offset_at_entry : float
        The cg's offset from its lane centre on entering the window [m].
    status : str
        How the run ended (``RUN_STATUSES``).
    end_time : float
        Time of the run's last state [s].
    time_lost : float
        When the cg left its lane or the vehicle rolled over [s], NaN if never.
    loss_cause : str
        Why the vehicle was lost (``LOSS_CAUSES``, :func:`loss_cause`); '' when it was not.
    loss_friction_use : float
        The larger of the two axles' friction use |sum F_y| / (mu sum F_z) over the
        ``LOSS_LOOKBACK`` before the loss [-], NaN when not lost.
    max_abs_ltr_combination : float
        An articulated lorry's largest |LTR| of all its wheels together (4.54 over both units)
        [-]; NaN for a rigid vehicle. (For an articulated lorry ``max_abs_ltr_f`` and
        ``max_abs_ltr_r`` are its tractor's and its trailer's, per unit, and ``max_abs_ltr_v``
        the larger of the two: the combination overturns when either unit does.)
    max_lateral_trailer : float
        The trailer's course deviation, as ``max_lateral`` of its cg [m]; NaN for a rigid vehicle.
    max_abs_articulation, max_abs_articulation_rate : float
        Largest |articulation angle| [rad] and |its rate| [rad/s]; NaN for a rigid vehicle.
    jackknife : bool
        The articulation angle passed its limit (docs/articulated.md); False for a rigid vehicle.
    time_jackknife : float
        When first [s], NaN if never.

    References
    ----------
    Thesis 4.6.1 and 2.5.1 (criteria after Baker 1986 and Cheli et al. 2006); 8.5 (the
    accident wind speed near a tower).
    """

    max_abs_ltr_v: float  # [-]
    max_abs_ltr_f: float  # [-]
    max_abs_ltr_r: float  # [-]
    max_lateral: float  # [m] the course deviation measured (from assessment.deviation_reference)
    max_abs_yaw: float  # [rad]
    min_wheel_fz: float  # [N]
    overturning: bool
    axle_overturning: bool
    wheel_unloading: bool
    course_deviation: bool
    rotation: bool
    time_overturning: float  # [s], NaN if never
    time_axle_overturning: float
    time_wheel_unloading: float
    time_course_deviation: float
    time_rotation: float
    max_wind_in_window: float = math.nan  # [m/s] largest |lateral wind| at the vehicle in the window
    accident_wind_speed: float = math.nan  # [m/s] the same up to the first overturning or course deviation
    max_lane_offset: float = math.nan  # [m] largest |offset of the cg from its lane centre| in the window
    lane_offset_at_entry: float = math.nan  # [m] the cg's offset from its lane centre on entering the window
    status: str = "ok"  # RUN_STATUSES
    end_time: float = math.nan  # [s] time of the run's last state
    time_lost: float = math.nan  # [s] when the cg left its lane (or the vehicle rolled over), NaN if never
    loss_cause: str = ""  # LOSS_CAUSES: why the vehicle was lost ('' when it was not)
    loss_friction_use: float = math.nan  # [-] the larger axle's friction use |sum F_y| / (mu sum F_z) before the loss
    max_abs_ltr_combination: float = math.nan  # [-] an articulated lorry's, all its wheels; NaN for a rigid one
    max_lateral_trailer: float = math.nan  # [m] the trailer's course deviation
    max_abs_articulation: float = math.nan  # [rad]
    max_abs_articulation_rate: float = math.nan  # [rad/s]
    jackknife: bool = False  # the articulation angle passed its limit
    time_jackknife: float = math.nan  # [s], NaN if never

    def as_dict(self) -> dict[str, float | bool | str]:
        """The metrics as a dict.

        Returns
        -------
        dict
            Field name to value (units as ``METRIC_UNITS``).
        """
        return {name: getattr(self, name) for name in _METRIC_FIELDS}  # asdict's values: all immutable scalars

    def failed(self, criterion: str) -> bool:
        """Whether the run fails a criterion.

        Parameters
        ----------
        criterion : str
            One of ``CRITERIA`` (e.g. "overturning").

        Returns
        -------
        bool
            The verdict.
        """
        return bool(getattr(self, criterion))

    @property
    def assessed(self) -> bool:
        """Whether the verdicts count (the run stayed assessable up to its window)."""
        return self.status in ASSESSED_STATUSES


_METRIC_FIELDS = tuple(f.name for f in fields(SafetyMetrics))

METRIC_UNITS = {
    "max_abs_ltr_v": "1",
    "max_abs_ltr_f": "1",
    "max_abs_ltr_r": "1",
    "max_lateral": "m",
    "max_abs_yaw": "rad",
    "min_wheel_fz": "N",
    "overturning": "1",
    "axle_overturning": "1",
    "wheel_unloading": "1",
    "course_deviation": "1",
    "rotation": "1",
    "time_overturning": "s",
    "time_axle_overturning": "s",
    "time_wheel_unloading": "s",
    "time_course_deviation": "s",
    "time_rotation": "s",
    "max_wind_in_window": "m/s",
    "accident_wind_speed": "m/s",
    "max_lane_offset": "m",
    "lane_offset_at_entry": "m",
    "status": "",
    "end_time": "s",
    "time_lost": "s",
    "loss_cause": "",
    "loss_friction_use": "1",
    "max_abs_ltr_combination": "1",
    "max_lateral_trailer": "m",
    "max_abs_articulation": "rad",
    "max_abs_articulation_rate": "rad/s",
    "jackknife": "1",
    "time_jackknife": "s",
}

LOSS_CAUSES = ("rollover", "tyre_saturation_front", "tyre_saturation_rear", "driver_loop")
"""Why a vehicle was lost (``SafetyMetrics.loss_cause``):

* ``rollover``: its roll passed the tipping angle;
* ``tyre_saturation_front`` / ``_rear``: that axle's tyres reached their grip (friction use
  >= ``SATURATED_USE``) while the vehicle was still within ``HELD_OFFSET`` of its lane, in the
  ``LOSS_LOOKBACK`` before it left, or the mean wind alone asks that much of the axle (its
  steady demand, :func:`~crosswind_cli.vehicle.steady_wind.steady_demand`): the wind asked
  more than they hold;
* ``driver_loop``: it drifted or weaved off its lane with grip to spare on both axles (their
  grip ran out, if at all, only once it was already more than ``HELD_OFFSET`` off): the
  driver-vehicle loop failed to hold it (neither the tyres nor the body gave out first).
"""

HELD_OFFSET = 0.5
"""[m] The lane offset within which a vehicle still counts as held when its tyres saturate: a
vehicle that had drifted further (a weak or weaving driver loop) saturates its tyres on the way
out of the lane, which is then not their cause."""

LOSS_LOOKBACK = 2.0
"""[s] before the loss over which the axles' friction use is taken."""

SATURATED_USE = 0.9
"""Friction use |sum F_y| / (mu sum F_z) of an axle from which its tyres are at their grip:
Dugoff's tangent stiffness is 4 C (1 - use)^2 there, 4 % of the linear one (and one wheel of
the axle, the more lightly loaded, saturates before the axle's sum does)."""


def axle_friction_use(wheel_fy: np.ndarray, wheel_fz: np.ndarray, mu_front: float, mu_rear: float
                      ) -> tuple[np.ndarray, np.ndarray]:
    """The front and rear axles' friction use |F_y1 + F_y3| / (mu_f (F_z1 + F_z3)) and
    |F_y2 + F_y4| / (mu_r (F_z2 + F_z4)) [-]; 1 where the axle carries nothing.

    Parameters
    ----------
    wheel_fy, wheel_fz : ndarray (n, 4)
        Tyre lateral and normal forces of W1..W4 [N].
    mu_front, mu_rear : float
        The axles' friction coefficients [-].

    Returns
    -------
    (ndarray, ndarray)
        The front and the rear axle's use, shape (n,).
    """
    out = []
    for a, b, mu in ((0, 2, mu_front), (1, 3, mu_rear)):
        load = mu * (wheel_fz[:, a] + wheel_fz[:, b])
        force = np.abs(wheel_fy[:, a] + wheel_fy[:, b])
        out.append(np.divide(force, load, out=np.ones_like(load), where=load > 0))
    return out[0], out[1]


def loss_cause(t: np.ndarray, wheel_fy: np.ndarray, wheel_fz: np.ndarray, mu: tuple[float, float], t_lost: float,
               rolled: bool, offset: np.ndarray | None = None,
               steady_use: tuple[float, float] | None = None) -> tuple[str, float]:
    """Why a vehicle was lost, and the axles' friction use before it.

    Parameters
    ----------
    t : ndarray (n,)
        Time [s].
    wheel_fy, wheel_fz : ndarray (n, 4)
        Tyre lateral and normal forces of W1..W4 [N].
    mu : (float, float)
        The front and rear axles' friction coefficients [-].
    t_lost : float
        When the vehicle was lost [s].
    rolled : bool
        Whether it rolled over.
    offset : ndarray (n,), optional
        The cg's offset from its lane's centre [m]; a saturation counts only where its
        magnitude is within ``HELD_OFFSET`` (default: everywhere).
    steady_use : (float, float), optional
        The front and rear axles' steady tyre demand in the mean wind [-]; an axle at
        ``SATURATED_USE`` or more cannot hold the mean wind, and its tyres are the cause however
        far the vehicle drifted before they saturated (with no steady course it drifts from the
        start, its slip building only as it goes).

    Returns
    -------
    (str, float)
        The cause (``LOSS_CAUSES``) and the larger axle's largest friction use over the
        ``LOSS_LOOKBACK`` before ``t_lost`` [-].
    """
    sel = (t >= t_lost - LOSS_LOOKBACK) & (t <= t_lost + 1e-12)
    if not sel.any():
        sel = t <= t_lost + 1e-12
    front, rear = axle_friction_use(wheel_fy[sel], wheel_fz[sel], *mu)
    use = max(float(front.max()), float(rear.max()))
    if rolled:
        return "rollover", use
    held = np.ones(front.shape, dtype=bool) if offset is None else np.abs(offset[sel]) <= HELD_OFFSET
    use_f = float(front[held].max()) if held.any() else 0.0
    use_r = float(rear[held].max()) if held.any() else 0.0
    if steady_use is not None and max(steady_use) >= SATURATED_USE:
        use_f, use_r = max(use_f, steady_use[0]), max(use_r, steady_use[1])
    if max(use_f, use_r) >= SATURATED_USE:
        return ("tyre_saturation_front" if use_f >= use_r else "tyre_saturation_rear"), use
    return "driver_loop", use


def _first_time(t: np.ndarray, flags: np.ndarray) -> float:
    idx = np.flatnonzero(flags)
    return float(t[idx[0]]) if idx.size else math.nan


def window_reference(values: np.ndarray, sel: np.ndarray) -> np.ndarray:
    """For every sample, ``values`` at the first sample of the window segment it lies in
    (each contiguous run of ``sel`` is one segment, e.g. one tower's window).

    Parameters
    ----------
    values : numpy.ndarray
        Samples [any unit], shape (n,).
    sel : array_like of bool
        The samples in the window, shape (n,).

    Returns
    -------
    numpy.ndarray
        Shape (n,), in the unit of ``values``; samples before the first segment get
        ``values[0]``.

    References
    ----------
    Thesis 4.6.1 (the deviation a gust causes, after Baker 1986) and 8.5 (one window per
    tower).
    """
    sel = np.asarray(sel, dtype=bool)
    starts = sel & ~np.concatenate(([False], sel[:-1]))
    idx = np.where(starts, np.arange(sel.size), 0)
    np.maximum.accumulate(idx, out=idx)
    return values[idx]


def not_assessed(status: str, end_time: float, time_lost: float = math.nan) -> SafetyMetrics:
    """The metrics of a run whose verdicts do not count: NaN values, no accident flagged.

    Parameters
    ----------
    status : str
        How the run ended (``RUN_STATUSES``), e.g. "lost_before_window".
    end_time : float
        Time of the run's last state [s].
    time_lost : float
        When the vehicle was lost [s], NaN if never.

    Returns
    -------
    SafetyMetrics
    """
    nan = math.nan
    return SafetyMetrics(
        max_abs_ltr_v=nan, max_abs_ltr_f=nan, max_abs_ltr_r=nan, max_lateral=nan, max_abs_yaw=nan,
        min_wheel_fz=nan, overturning=False, axle_overturning=False, wheel_unloading=False,
        course_deviation=False, rotation=False, time_overturning=nan, time_axle_overturning=nan,
        time_wheel_unloading=nan, time_course_deviation=nan, time_rotation=nan, status=status,
        end_time=end_time, time_lost=time_lost,
    )


def assess_safety(
    t: np.ndarray,
    lateral: np.ndarray,
    yaw: np.ndarray,
    wheel_fz: np.ndarray,
    window: tuple[float, float],
    thresholds: Thresholds,
    mask: np.ndarray | None = None,
    wind: np.ndarray | None = None,
    reference: str = "window_entry",
    ltr: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None,
) -> SafetyMetrics:
    """Evaluate the criteria of thesis 4.6.1 within ``window``.

    Parameters
    ----------
    t : ndarray (n,)
        Time [s].
    lateral : ndarray (n,)
        Lateral offset of the body's cg from its lane centre [m].
    yaw : ndarray (n,)
        Yaw angle [rad].
    wheel_fz : ndarray (n, 4)
        Tyre normal forces of W1..W4 [N].
    window : (float, float)
        Assessment window [s], both ends included.
    thresholds : Thresholds
        Criteria thresholds.
    mask : ndarray (n,) of bool, optional
        The samples to assess instead of ``window`` (e.g. the cg near a tower, thesis 8.5).
    wind : ndarray (n,), optional
        Lateral wind at the vehicle [m/s]: gives the largest |wind| in the window and, when
        the vehicle overturns or deviates there, up to that moment (the thesis's accident
        or critical gust wind speed, 8.5).
    reference : {'window_entry', 'lane_centre'}
        What the course deviation is measured from: the cg's lateral position on entering
        the window (each contiguous part of ``mask`` its own entry), i.e. the deviation the
        gust or the tower causes (Baker 1986), or the lane centre.
    ltr : (ndarray, ndarray, ndarray), optional
        LTR_f, LTR_r and LTR_v of ``wheel_fz`` (`load_transfer_ratios`), when already
        computed [-], shape (n,) each.

    Returns
    -------
    SafetyMetrics
        The maxima [-, m, rad], the smallest wheel force [N], the verdicts, the first time of
        each [s] and, with ``wind``, the largest and the accident wind speeds [m/s]; status
        "ok" (the caller sets how the run ended).

    Raises
    ------
    ValueError
        If the window (or ``mask``) holds no time step, or ``reference`` is unknown.

    References
    ----------
    Thesis 4.6.1, equations 4.53 and 4.54, and 2.5.1 (criteria after Baker 1986 and Cheli
    et al. 2006); 8.5 (the window around a tower and the critical wind speed).
    """
    if mask is not None:
        sel = np.asarray(mask, dtype=bool)
        if not sel.any():
            raise ValueError("the assessment window holds no time step (the vehicle never reaches a tower's window)")
    else:
        sel = (t >= window[0] - 1e-12) & (t <= window[1] + 1e-12)
    if not sel.any():
        raise ValueError(f"assessment window {window} holds no time step")
    if reference not in ("window_entry", "lane_centre"):
        raise ValueError(f"reference must be 'window_entry' or 'lane_centre', got {reference!r}")
    tw = t[sel]
    ltr_f, ltr_r, ltr_v = (x[sel] for x in (load_transfer_ratios(wheel_fz) if ltr is None else ltr))
    offset = np.asarray(lateral, dtype=float)
    entry = window_reference(offset, sel)[sel]
    lane = np.abs(offset[sel])
    lat = np.abs(offset[sel] - entry) if reference == "window_entry" else lane
    ayaw = np.abs(yaw[sel])
    fz = wheel_fz[sel]
    min_fz = fz.min(axis=1)
    thr = thresholds
    over = np.abs(ltr_v) > thr.ltr
    axle = (np.abs(ltr_f) > thr.ltr) | (np.abs(ltr_r) > thr.ltr)
    unload = min_fz <= thr.wheel_load
    course = lat > thr.lateral_deviation
    rot = ayaw > thr.yaw
    max_wind = accident_wind = math.nan
    if wind is not None:
        w = np.abs(np.asarray(wind, dtype=float)[sel])
        max_wind = float(w.max())
        first = np.flatnonzero(over | course)
        if first.size:
            accident_wind = float(w[: first[0] + 1].max())
    return SafetyMetrics(
        max_abs_ltr_v=float(np.abs(ltr_v).max()),
        max_abs_ltr_f=float(np.abs(ltr_f).max()),
        max_abs_ltr_r=float(np.abs(ltr_r).max()),
        max_lateral=float(lat.max()),
        max_abs_yaw=float(ayaw.max()),
        min_wheel_fz=float(min_fz.min()),
        overturning=bool(over.any()),
        axle_overturning=bool(axle.any()),
        wheel_unloading=bool(unload.any()),
        course_deviation=bool(course.any()),
        rotation=bool(rot.any()),
        time_overturning=_first_time(tw, over),
        time_axle_overturning=_first_time(tw, axle),
        time_wheel_unloading=_first_time(tw, unload),
        time_course_deviation=_first_time(tw, course),
        time_rotation=_first_time(tw, rot),
        max_wind_in_window=max_wind,
        accident_wind_speed=accident_wind,
        max_lane_offset=float(lane.max()),
        lane_offset_at_entry=float(entry[0]),
        end_time=float(t[-1]),
    )
