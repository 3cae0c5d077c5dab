"""A run of the articulated lorry on the ground (or past a tower by the practical method): the
case packed once into the kernel's arrays, integrated, and its per-unit criteria
(docs/articulated.md, "Criteria").

The case's road, wind, towers, driver and simulation settings are the rigid lorry's
(:mod:`crosswind_cli.vehicle.simulate`); the vehicle is a packaged combination
(``crosswind_cli/data/articulated``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...assessment.safety import load_transfer_ratios
from ...config.models import CaseConfig
from ...constants import JACKKNIFE_ANGLE
from ...wind.inputs import build_wind_input
from .. import layout as L
from ..model import pack_run, place_road, road_arrays
from ..simulate import road_for, tower_window_mask, vehicle_wind_field, wind_field_for
from . import layout as A
from .driver import place_combination_driver
from .kernel import integrate_combination
from .model import (
    articulated_preset,
    case_sets,
    check_combination_time_step,
    nominal_state,
    pack_combination,
    static_equilibrium,
)
from .steady_course import steady_course_from_rest


@dataclass(frozen=True)
class CombinationRun:
    """A run's output channels (articulated.layout.OA_* after the tractor's lorry channels), how
    it ended (layout.END_*, articulated.layout.END_JACKKNIFED) and its per-unit criteria.

    Attributes: ``out`` (n, N_OUT); ``end``; ``ltr_tractor``, ``ltr_trailer``,
    ``ltr_combination``: the largest |LTR| of each unit's wheel sets and of all of them in the
    window [-]; ``deviation_tractor``, ``deviation_trailer``: the largest |lateral offset| of
    each cg from its place on entering the window [m]; ``articulation``: the largest
    |articulation angle| [rad] and ``articulation_rate`` its rate [rad/s] in the window;
    ``jackknife``: the articulation passed ``limit``.
    """

    out: np.ndarray
    end: int
    ltr_tractor: float
    ltr_trailer: float
    ltr_combination: float
    deviation_tractor: float
    deviation_trailer: float
    articulation: float
    articulation_rate: float
    jackknife: bool


def prepare_combination(case: CaseConfig, seed: int, road_seed: int | None = None, name: str | None = None,
                        min_length: float = 0.0):
    """The kernel's arrays for a case with an articulated lorry: the case's own
    (``vehicle.parameters``, ``aerodynamics.vehicle`` the tractor's sets and
    ``aerodynamics.trailer``), or the packaged combination ``name`` in its place; the wind
    field covering at least ``min_length`` [m] of road (a crossing's approach and deck).

    Returns
    -------
    p : ndarray (articulated.layout.N_PARAM,)
    road_z : ndarray
    wind : WindInput
    s0 : ndarray
        The state at the start: the static equilibrium in still air (``simulation.start: rest``),
        or the steady straight course in the mean wind (``steady_course``,
        :func:`~crosswind_cli.vehicle.articulated.steady_course.steady_course_from_rest`; the
        static equilibrium where it has none, the wind then on from t = 0, as the rigid lorry's).

    Raises
    ------
    ConfigError
        If the time step is beyond the combination's RK4 stability
        limit, or the combination has no static equilibrium.
    """
    if name is not None:
        ap, sets = articulated_preset(name)
    else:
        ap, sets = case.vehicle.parameters, case_sets(case.aerodynamics)
    if case.bridge is not None and case.bridge.crossing.vehicle_coefficients == "ground":
        sets = {**sets, "tractor_on_deck": sets["tractor"], "trailer_on_deck": sets["trailer"]}  # (6.25)
    wind = build_wind_input(case.wind, vehicle_wind_field(case, wind_field_for(case, seed, min_length)),
                            case.mean_wind_speed)
    shared = np.zeros(L.N_PARAM)
    pack_run(shared, case, wind, ap.tractor.head)
    road_z, road_geom = road_arrays(road_for(case, seed if road_seed is None else road_seed))
    place_road(shared, road_geom)
    p = pack_combination(ap, sets, shared)
    if case.simulation.rollover_angle is not None:
        for u in (A.TRACTOR, A.TRAILER):
            p[A.P_UNIT + u * A.N_UNIT + A.U_ROLL_LIMIT] = case.simulation.rollover_angle
    check_combination_time_step(case, p)
    s0 = static_equilibrium(p, road_z, wind.field_u, wind.field_w)
    if case.driver.enabled and case.driver.model == "preview":
        place_combination_driver(p, s0, case.driver, case.simulation.time_step)
    p[L.P_STEER_START] = 0.0
    if case.simulation.start == "steady_course" and p[L.P_WIND_MEAN] != 0.0:
        course = steady_course_from_rest(p, nominal_state(p))  # (on a level road: the same for every road)
        if course is not None:
            s0, steer = course
            if case.driver.enabled and case.driver.model == "preview":
                p[L.P_STEER_START] = steer
    return p, road_z, wind, s0


def assess_combination(case: CaseConfig, out: np.ndarray, end: int, limit: float = JACKKNIFE_ANGLE) -> CombinationRun:
    """The per-unit criteria of a run in the case's window (the gust's or the tower's)."""
    t = out[:, L.O_T]
    if case.assessment.window == "towers":
        sel = tower_window_mask(case, out[:, L.O_X])
    else:
        lo, hi = case.window_bounds()
        sel = (t >= lo - 1e-12) & (t <= hi + 1e-12)
    if not sel.any():
        sel = np.ones_like(t, dtype=bool)
    fz1 = out[:, L.O_FZ: L.O_FZ + 4]
    fz2 = out[:, A.OA_FZ2: A.OA_FZ2 + A.N_TRAILER_WHEELS]
    _, _, ltr1 = load_transfer_ratios(fz1)
    right2, left2 = fz2[:, 0::2].sum(axis=1), fz2[:, 1::2].sum(axis=1)
    ltr2 = (right2 - left2) / np.maximum(right2 + left2, 1e-9)
    right = fz1[:, 0] + fz1[:, 1] + right2
    left = fz1[:, 2] + fz1[:, 3] + left2
    ltr = (right - left) / np.maximum(right + left, 1e-9)
    i0 = int(np.flatnonzero(sel)[0])
    dev1 = np.abs(out[:, L.O_Y] - out[i0, L.O_Y])
    dev2 = np.abs(out[:, A.OA_Y2] - out[i0, A.OA_Y2])
    gamma = np.abs(out[:, A.OA_ARTICULATION])
    return CombinationRun(out=out, end=int(end), ltr_tractor=float(np.max(np.abs(ltr1[sel]))),
                          ltr_trailer=float(np.max(np.abs(ltr2[sel]))), ltr_combination=float(np.max(np.abs(ltr[sel]))),
                          deviation_tractor=float(np.max(dev1[sel])), deviation_trailer=float(np.max(dev2[sel])),
                          articulation=float(np.max(gamma[sel])),
                          articulation_rate=float(np.max(np.abs(out[sel, A.OA_ARTICULATION_RATE]))),
                          jackknife=bool(end == A.END_JACKKNIFED or np.max(gamma[sel]) > limit))


def simulate_combination(case: CaseConfig, name: str | None = None, seed: int | None = None) -> CombinationRun:
    """Run the case's articulated lorry (or the packaged combination ``name`` in its place)
    through the case (its road, wind, towers, driver and time settings) and assess it per unit.

    Parameters
    ----------
    case : CaseConfig
        The case (``simulation.start: rest``).
    name : str, optional
        ``articulated_laden`` or ``articulated_empty`` in place of the case's vehicle.
    seed : int, optional
        The run's seed (``case.seed`` by default).
    """
    seed = case.seed if seed is None else seed
    p, road_z, wind, s0 = prepare_combination(case, seed, name=name)
    dt = case.simulation.time_step
    n = int(round(case.end_time() / dt))
    out, _, end = integrate_combination(s0, p, road_z, wind.field_u, wind.field_w, n, dt)
    return assess_combination(case, out, end)


def simulate_articulated(case: CaseConfig, seed: int, road_seed: int | None = None):
    """A run of the case's articulated lorry on the ground (or past its towers) as every
    vehicle's run: a :class:`~crosswind_cli.vehicle.simulate.VehicleRun` whose histories hold
    the tractor's channels under the lorry's names and the trailer's and the coupling's
    (``ARTICULATED_CHANNELS``), whose metrics are the thesis's criteria per unit and the
    combination's (:func:`~crosswind_cli.vehicle.simulate.assess_run`) and whose comfort is
    the driver's seat in the tractor."""
    from ..simulate import vehicle_run

    p, road_z, wind, s0 = prepare_combination(case, seed, road_seed=road_seed)
    dt = case.simulation.time_step
    n = int(round(case.end_time() / dt))
    out, _, end = integrate_combination(s0, p, road_z, wind.field_u, wind.field_w, n, dt)
    n_sets = 2 * (int(p[A.P_N_AXLES]) - A.TRACTOR_AXLES)
    return vehicle_run(case, seed, out, s0, end, combination=(n_sets, s0[A.N_BODY + A.B_Y]))
