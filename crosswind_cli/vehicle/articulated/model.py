"""Packing the articulated lorry into its kernel's arrays, and the static equilibrium it starts
from (docs/articulated.md; the rigid lorry's, :mod:`crosswind_cli.vehicle.model`, per unit).

The static loads follow from the units' weights: the trailer's body weight splits between the
king pin and its axle group by the lever rule, shared equally by the group's axles (a
load-sharing suspension), the tractor's body weight and the king-pin load between its two axles;
each suspension's preload is its set's share, so that at rest on a level road the suspensions
are undeflected. The equilibrium is then solved on the kernel's own right-hand side.
"""

from __future__ import annotations

import functools
import math
from importlib import resources

import numpy as np
import yaml
from scipy import optimize

from ...aerodynamics.coefficients import pack_coefficients
from ...config.articulated import ArticulatedParameters, UnitParameters
from ...config.models import CaseConfig, CoefficientSet
from ...config.presets import ARTICULATED_PRESETS, load_coefficient_source
from ...config.units import kmh
from ...constants import GRAVITY
from ...errors import ConfigError
from .. import layout as L
from ..kernel import no_deck
from . import layout as A
from .kernel import combination_rhs

SET_KEYS = {"tractor": "vehicle", "tractor_on_deck": "vehicle_on_deck", "trailer": "trailer",
            "trailer_on_deck": "trailer_on_deck"}
"""The combination's coefficient sets (:func:`pack_combination`'s keys) and the config's keys
they come from (``aerodynamics.<key>``: ``vehicle`` is the tractor's)."""


@functools.lru_cache(maxsize=8)
def _preset_data(name: str) -> dict:
    if name not in ARTICULATED_PRESETS:
        raise ConfigError(f"unknown articulated lorry {name!r}; presets: {', '.join(ARTICULATED_PRESETS)}")
    return yaml.safe_load((resources.files("crosswind_cli") / "data" / "articulated" / f"{name}.yaml").read_text())


def articulated_preset(name: str) -> tuple[ArticulatedParameters, dict[str, CoefficientSet]]:
    """A packaged articulated lorry: its parameters and its four coefficient sets (``tractor``,
    ``tractor_on_deck``, ``trailer``, ``trailer_on_deck``), new objects at every call (the
    file's text is read once)."""
    data = _preset_data(name)
    params = ArticulatedParameters(**data["parameters"])
    sets = {k: CoefficientSet(**load_coefficient_source(data["aerodynamics"][v])) for k, v in SET_KEYS.items()}
    return params, sets


def case_sets(aerodynamics) -> dict[str, CoefficientSet]:
    """The combination's coefficient sets of a case's ``aerodynamics`` (``SET_KEYS``)."""
    return {k: getattr(aerodynamics, v) for k, v in SET_KEYS.items()}


def articulated_summary() -> list[str]:
    """One line per packaged combination: its name, gross mass and coefficient sets."""
    lines = []
    for name in ARTICULATED_PRESETS:
        ap, _ = articulated_preset(name)
        sets = {k: _preset_data(name)["aerodynamics"][v] for k, v in SET_KEYS.items()}
        mass = sum(u.body_mass + 2.0 * sum(a.wheel_mass for a in u.axles) for u in (ap.tractor, ap.trailer))
        lines.append(f"{name} ({mass:.0f} kg, 2 + {len(ap.trailer.axles)} axles; sets {sets['tractor']} / "
                     f"{sets['tractor_on_deck']}, {sets['trailer']} / {sets['trailer_on_deck']})")
    return lines


def unit_static_loads(ap: ArticulatedParameters) -> tuple[float, float, float, list[float]]:
    """The static loads of the sprung masses: on the king pin, and per axle (front to rear, the
    tractor's two then the trailer's) [N].

    Returns
    -------
    king_pin : float
        The trailer body's weight on the king pin [N].
    front, rear : float
        The tractor's axles' shares of its body weight and the king-pin load [N].
    trailer : list of float
        Each trailer axle's share, equal (a load-sharing group) [N].
    """
    tr, tc, c = ap.trailer, ap.tractor, ap.coupling
    w2 = tr.body_mass * GRAVITY
    group = float(np.mean([a.position for a in tr.axles]))
    on_axles = w2 * c.trailer_position / (c.trailer_position - group)
    king_pin = w2 - on_axles
    xf, xr = tc.axles[0].position, tc.axles[1].position
    w1 = tc.body_mass * GRAVITY
    front = (w1 * (0.0 - xr) + king_pin * (c.tractor_position - xr)) / (xf - xr)
    rear = w1 + king_pin - front
    return king_pin, front, rear, [on_axles / len(tr.axles)] * len(tr.axles)


def tipping_angle(unit: UnitParameters) -> float:
    """A unit's static tipping angle atan(b / h): the roll at which its cg (h above the road)
    passes over the wheel sets of one side (b the mean half-track of its axles) [rad] (as the
    lorry's, :func:`~crosswind_cli.vehicle.model.tipping_angle`)."""
    b = float(np.mean([a.half_track for a in unit.axles]))
    return math.atan(b / unit.cg_height)


def _pack_unit(p: np.ndarray, u: int, unit: UnitParameters, ground: CoefficientSet, deck: CoefficientSet,
               first_axle: int) -> None:
    ub = A.P_UNIT + u * A.N_UNIT
    p[ub + A.U_MASS] = unit.body_mass
    p[ub + A.U_IXX] = unit.roll_inertia
    p[ub + A.U_IYY] = unit.pitch_inertia
    p[ub + A.U_IZZ] = unit.yaw_inertia
    p[ub + A.U_IXZ] = unit.roll_yaw_product_inertia
    inertia = np.array([[unit.roll_inertia, 0.0, -unit.roll_yaw_product_inertia],
                        [0.0, unit.pitch_inertia, 0.0],
                        [-unit.roll_yaw_product_inertia, 0.0, unit.yaw_inertia]])
    p[ub + A.U_IINV: ub + A.U_IINV + 9] = np.linalg.inv(inertia).ravel()
    p[ub + A.U_AF] = unit.reference_area
    p[ub + A.U_LV] = unit.reference_length
    for cs, c0, d0, y0 in ((ground, A.U_COEF, A.U_DCOEF, A.U_YAW_MIN), (deck, A.U_DECK_COEF, A.U_DECK_DCOEF,
                                                                        A.U_DECK_YAW_MIN)):
        coef, dcoef, ymin, ymax, scale = pack_coefficients(cs)
        p[ub + c0: ub + c0 + 20] = coef
        p[ub + d0: ub + d0 + 20] = dcoef
        p[ub + y0: ub + y0 + 3] = ymin, ymax, scale
    p[ub + A.U_HEAD] = unit.head
    p[ub + A.U_ROLL_LIMIT] = tipping_angle(unit)
    p[ub + A.U_TOTAL_MASS] = unit.body_mass + 2.0 * sum(a.wheel_mass for a in unit.axles)
    p[ub + A.U_FIRST_AXLE] = first_axle
    p[ub + A.U_AXLES] = len(unit.axles)
    p[ub + A.U_AERO_X] = unit.moment_point
    height = unit.moment_point_height if unit.moment_point_height is not None else unit.cg_height
    p[ub + A.U_AERO_Z] = height - unit.cg_height
    for k, axle in enumerate(unit.axles):
        ab = A.P_AXLE + (first_axle + k) * A.N_AXLE
        p[ab + A.A_X] = axle.position
        p[ab + A.A_HALF_TRACK] = axle.half_track
        p[ab + A.A_ZS] = -(unit.cg_height - axle.tyre_radius)
        p[ab + A.A_MW] = axle.wheel_mass
        p[ab + A.A_KUZ] = axle.suspension_vertical_stiffness
        p[ab + A.A_CUZ] = axle.suspension_vertical_damping
        p[ab + A.A_KUY] = axle.suspension_lateral_stiffness
        p[ab + A.A_CUY] = axle.suspension_lateral_damping
        p[ab + A.A_KLZ] = axle.tyres * axle.tyre_vertical_stiffness
        p[ab + A.A_CLZ] = axle.tyres * axle.tyre_vertical_damping
        p[ab + A.A_HA] = axle.tyre_radius
        p[ab + A.A_CY] = axle.tyres * axle.tyre_cornering_stiffness
        p[ab + A.A_MU] = axle.tyre_friction_coefficient
        p[ab + A.A_STEERED] = 1.0 if axle.steered else 0.0
        p[ab + A.A_UNIT] = u


def pack_combination(ap: ArticulatedParameters, sets: dict[str, CoefficientSet], shared: np.ndarray) -> np.ndarray:
    """The articulated kernel's parameters.

    Parameters
    ----------
    ap : ArticulatedParameters
        The combination.
    sets : dict of str to CoefficientSet
        Its coefficient sets: ``tractor``, ``trailer`` and (optional, else those) their
        ``_on_deck`` sets.
    shared : ndarray (layout.N_PARAM,)
        The lorry layout's block with the run's entries (:func:`~crosswind_cli.vehicle.model.pack_run`:
        speed, air, wind, towers, driver, limits, grids).

    Returns
    -------
    ndarray (articulated.layout.N_PARAM,)
        The parameters; the tractor's seat at the lorry's ``P_SEAT``, each unit's tipping angle
        its rollover limit (``U_ROLL_LIMIT``; the lorry block's body entries, ``P_MASS`` ..
        ``P_ROLL_LIMIT``, stay unused and zero).
    """
    p = np.zeros(A.N_PARAM)
    p[: L.N_PARAM] = shared
    n_trailer = len(ap.trailer.axles)
    p[A.P_N_AXLES] = A.TRACTOR_AXLES + n_trailer
    p[A.P_ARTICULATION_LIMIT] = ap.articulation_limit
    _pack_unit(p, A.TRACTOR, ap.tractor, sets["tractor"], sets.get("tractor_on_deck", sets["tractor"]), 0)
    _pack_unit(p, A.TRAILER, ap.trailer, sets["trailer"], sets.get("trailer_on_deck", sets["trailer"]),
               A.TRACTOR_AXLES)
    _, front, rear, trailer = unit_static_loads(ap)
    loads = [front, rear, *trailer]
    for a, load in enumerate(loads):
        p[A.P_AXLE + a * A.N_AXLE + A.A_PRELOAD] = 0.5 * load
    c = ap.coupling
    h = A.P_HITCH
    p[h + A.H_X1] = c.tractor_position
    p[h + A.H_Z1] = c.height - ap.tractor.cg_height
    p[h + A.H_X2] = c.trailer_position
    p[h + A.H_Z2] = c.height - ap.trailer.cg_height
    p[h + A.H_K] = c.joint_stiffness
    p[h + A.H_C] = c.joint_damping
    p[h + A.H_KROLL] = c.roll_stiffness
    p[h + A.H_CROLL] = c.roll_damping
    p[h + A.H_LASH] = c.roll_lash
    p[L.P_SEAT: L.P_SEAT + 3] = ap.seat_x, ap.seat_y, ap.seat_z
    return p


def n_axles(p: np.ndarray) -> int:
    """Axles in all of a packed combination."""
    return int(p[A.P_N_AXLES])


def nominal_state(p: np.ndarray, lateral_position: float = 0.0) -> np.ndarray:
    """The state at rest on a level road, suspensions undeflected (the equilibrium's guess):
    each unit level at its cg height less its tyres' mean static deflection, the trailer's
    king pin on the fifth wheel, at the forward speed."""
    n = n_axles(p)
    s = np.zeros(A.n_state(n))
    g = p[L.P_G]
    for u in range(A.N_UNITS):
        ub = A.P_UNIT + u * A.N_UNIT
        first, count = int(p[ub + A.U_FIRST_AXLE]), int(p[ub + A.U_AXLES])
        sink = []
        for a in range(first, first + count):
            ab = A.P_AXLE + a * A.N_AXLE
            sink.append((p[ab + A.A_PRELOAD] + p[ab + A.A_MW] * g) / p[ab + A.A_KLZ])
        b = u * A.N_BODY
        s[b + A.B_Z] = -p[A.P_AXLE + first * A.N_AXLE + A.A_ZS] + p[A.P_AXLE + first * A.N_AXLE + A.A_HA] - float(
            np.mean(sink))
        s[b + A.B_Y] = lateral_position
        s[b + A.B_VX] = p[L.P_SPEED]
    h = A.P_HITCH
    s[A.N_BODY + A.B_X] = p[h + A.H_X1] - p[h + A.H_X2]
    return s


def _level_velocity(s: np.ndarray, speed: float) -> None:
    """Body velocities that move both units level at the tractor's earth speed (the tractor's
    forward speed held along its pitched x axis, as the lorry's; the trailer the same earth
    velocity in its own axes)."""
    phi1, th1 = s[A.B_ROLL], s[A.B_PITCH]
    s[A.B_VX] = speed
    s[A.B_VY] = 0.0
    s[A.B_VZ] = math.sin(th1) * speed / (math.cos(phi1) * math.cos(th1))
    # the tractor's earth velocity, carried into the trailer's axes
    from ..kernel import earth_to_vehicle

    T1 = np.array(earth_to_vehicle(phi1, th1, s[A.B_YAW])).reshape(3, 3)
    ve = T1.T @ np.array([speed, 0.0, s[A.B_VZ]])
    b = A.N_BODY
    T2 = np.array(earth_to_vehicle(s[b + A.B_ROLL], s[b + A.B_PITCH], s[b + A.B_YAW])).reshape(3, 3)
    s[b + A.B_VX], s[b + A.B_VY], s[b + A.B_VZ] = T2 @ ve


def _unknowns(n: int) -> tuple[np.ndarray, np.ndarray]:
    b = A.N_BODY
    wheels_z = [A.s_wheel(a, side, L.WHEEL_Z) for a in range(n) for side in range(2)]
    wheels_vz = [A.s_wheel(a, side, L.WHEEL_VZ) for a in range(n) for side in range(2)]
    unknowns = [A.B_Z, A.B_ROLL, A.B_PITCH, b + A.B_X, b + A.B_Z, b + A.B_ROLL, b + A.B_PITCH] + wheels_z
    residuals = [A.B_VZ, A.B_WX, A.B_WY, b + A.B_VX, b + A.B_VZ, b + A.B_WX, b + A.B_WY] + wheels_vz
    return np.array(unknowns, dtype=np.intp), np.array(residuals, dtype=np.intp)


def static_equilibrium(p: np.ndarray, road_z: np.ndarray, wind_u: np.ndarray, wind_w: np.ndarray,
                       lateral_position: float = 0.0) -> np.ndarray:
    """The combination's static equilibrium at the forward speed in still air (as the lorry's,
    :func:`~crosswind_cli.vehicle.model.static_equilibrium`): both units' heights, rolls and
    pitches, the trailer's place along the road and every wheel set's vertical deflection such
    that the vertical, roll, pitch, the trailer's longitudinal and the wheels' vertical
    accelerations vanish, on the road under the wheels (the level road's when that has none).

    Parameters
    ----------
    p : ndarray (articulated.layout.N_PARAM,)
        Packed parameters, with the road's and the field's grids.
    road_z, wind_u, wind_w : ndarray
        The road's heights and the field (:func:`~crosswind_cli.vehicle.kernel.vehicle_rhs`).
    lateral_position : float
        Lateral position Y of both cgs [m].

    Returns
    -------
    ndarray
        The state.

    Raises
    ------
    ConfigError
        Where the combination has no static equilibrium on the level road either.
    """
    n = n_axles(p)
    s0 = nominal_state(p, lateral_position)
    unknowns, residual_idx = _unknowns(n)
    ds = np.zeros(s0.shape[0])
    deck, rows = no_deck()
    speed = p[L.P_SPEED]

    def state(x):
        s = s0.copy()
        s[unknowns] = x
        _level_velocity(s, speed)
        return s

    def residual(x, road=road_z):
        combination_rhs(-1e-9, state(x), 0.0, p, road, wind_u, wind_w, deck, rows, ds)
        return ds[residual_idx]

    for road in (road_z, np.zeros_like(road_z)):
        for method in ("hybr", "lm"):
            sol = optimize.root(residual, s0[unknowns], args=(road,), method=method, tol=1e-12)
            if sol.success and np.max(np.abs(residual(sol.x, road))) <= 1e-6:
                return state(sol.x)
    raise ConfigError("vehicle.parameters: the articulated lorry has no static equilibrium on the road at the start "
                      f"({sol.message.strip()}); check the masses, stiffnesses and the tyre radii")


def stable_time_step(p: np.ndarray) -> float:
    """The RK4 stability limit of the time step for a packed combination (cached), as the
    lorry's (:func:`~crosswind_cli.vehicle.stability.stable_time_step`): the eigenvalues of
    the kernel's Jacobian at its static equilibrium on a level road in still air, driver off.

    Returns
    -------
    float
        The largest stable time step [s] (the fifth wheel's compliant joint is the stiffest
        mode: about 4 ms at its 5e7 N/m).
    """
    q = np.array(p, dtype=np.float64)
    for k in (L.P_GUST_SPEED, L.P_FIELD_ON, L.P_WIND_MEAN, L.P_WIND_VERT, L.P_DRIVER_ON, L.P_TOWERS):
        q[k] = 0.0
    q[L.P_WIND_ALONG], q[L.P_WIND_ACROSS] = 0.0, 1.0
    q[L.P_ROAD: L.P_DECK + L.N_DECK_GEOM] = 0.0
    q[L.P_FIELD: L.P_FIELD + L.N_FIELD_GEOM] = (0.0, 1.0, 0.0, 1.0)
    q[A.P_STEER_INPUT + A.SI_KIND] = A.STEER_NONE
    return _limit_of(q.tobytes())


@functools.lru_cache(maxsize=256)
def _limit_of(p_bytes: bytes) -> float:
    from ..jacobian import central_jacobian
    from ..model import place_road
    from ..stability import rk4_step_limit

    p = np.frombuffer(p_bytes, dtype=np.float64).copy()
    place_road(p, np.array([0.0, 1000.0, 0.0, 1.0]))  # a level road (the lorry's check's)
    level, field = np.zeros((1, 2)), np.zeros((1, 1))
    s0 = static_equilibrium(p, level, field, field)
    deck, rows = no_deck()

    def rhs(s, out):
        combination_rhs(-1e-9, s, 0.0, p, level, field, field, deck, rows, out)
        return out

    J = central_jacobian(rhs, s0)
    return rk4_step_limit(np.linalg.eigvals(J))


def check_combination_time_step(case: CaseConfig, p: np.ndarray | None = None, where: str = "") -> float:
    """The combination's RK4 stability limit (:func:`stable_time_step`),
    checked against ``simulation.time_step`` as the lorry's
    (:func:`~crosswind_cli.vehicle.simulate.check_time_step`)."""
    if p is None:
        from ...wind.inputs import build_wind_input
        from ..model import pack_run

        wind = build_wind_input(case.wind, None, case.mean_wind_speed)
        shared = np.zeros(L.N_PARAM)
        pack_run(shared, case, wind, case.vehicle.parameters.tractor.head)
        p = pack_combination(case.vehicle.parameters, case_sets(case.aerodynamics), shared)
    limit = stable_time_step(p)
    dt = case.simulation.time_step
    if dt > limit:
        prefix = f"{where}: " if where else ""
        raise ConfigError(
            f"{prefix}simulation.time_step: {dt:g} s is beyond the RK4 stability limit {limit:.4g} s of this "
            f"articulated lorry (its stiffest mode, at {kmh(case.vehicle.speed):.4g} km/h); use at most {limit:.4g} s")
    return limit
