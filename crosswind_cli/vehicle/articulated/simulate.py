"""A run of the articulated lorry on the ground (or past a tower by the practical method): the
case packed once into the kernel's arrays, integrated, and its per-unit criteria
(docs/articulated.md, "Criteria").

The case's road, wind, towers, driver and simulation settings are the rigid lorry's
(:mod:`crosswind_cli.vehicle.simulate`); the vehicle is the case's (``vehicle.source``: a
packaged combination, ``crosswind_cli/data/articulated``, or the user's file).
"""

from __future__ import annotations

import numpy as np

from ...config.models import CaseConfig
from ...wind.inputs import build_wind_input
from .. import layout as L
from ..model import pack_run, place_road, road_arrays
from ..simulate import road_for, vehicle_wind_field, wind_field_for
from . import layout as A
from .driver import place_combination_driver
from .kernel import integrate_combination
from .model import (
    case_sets,
    check_combination_time_step,
    nominal_state,
    pack_combination,
    static_equilibrium,
)
from .steady_course import steady_course_from_rest


def prepare_combination(case: CaseConfig, seed: int, road_seed: int | None = None, min_length: float = 0.0):
    """The kernel's arrays for a case with an articulated lorry (``vehicle.parameters``,
    ``aerodynamics.vehicle`` the tractor's sets and ``aerodynamics.trailer``), the wind field
    covering at least ``min_length`` [m] of road (a crossing's approach and deck).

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
