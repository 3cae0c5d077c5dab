"""The articulated lorry's steady straight course in the mean wind (``simulation.start:
steady_course``, as the rigid lorry's :mod:`crosswind_cli.vehicle.steady_course`): both units
crabbing at constant yaw, roll and pitch, the articulation angle constant, every wheel set at
rest on its springs, the tractor's front wheels at the steady steer that holds the course.
"""

from __future__ import annotations

import hashlib

import numpy as np
from scipy import optimize

from ...assessment.safety import SATURATED_USE
from ...cache import KeyedCache
from .. import layout as L
from ..kernel import no_deck
from ..steady_course import mean_wind_parameters
from . import layout as A
from .kernel import combination_rhs

_EVAL_TIME = 1.0
_LEVEL = np.zeros((2, 2))
_NO_FIELD = np.zeros((1, 1))
_T = A.N_BODY  # the trailer's body block


def _indices(n_axles: int) -> tuple[np.ndarray, np.ndarray]:
    """The unknowns (then the steer) and the residuals of the steady course: the tractor's
    height, roll, pitch, yaw and body velocities across (its forward speed held); the trailer's
    place, angles and body velocities; every wheel set's deflections. What vanishes: the
    tractor cg's lateral and vertical earth velocities and its accelerations but along x (its
    traction holds the speed), the trailer's accelerations, its lateral and vertical earth
    velocities and its earth speed less the tractor's, every wheel set's accelerations."""
    wheels = [A.s_wheel(a, side, k) for a in range(n_axles) for side in range(2) for k in (L.WHEEL_Y, L.WHEEL_Z)]
    rates = [A.s_wheel(a, side, k) for a in range(n_axles) for side in range(2) for k in (L.WHEEL_VY, L.WHEEL_VZ)]
    unknowns = [A.B_Z, A.B_ROLL, A.B_PITCH, A.B_YAW, A.B_VY, A.B_VZ,
                _T + A.B_X, _T + A.B_Y, _T + A.B_Z, _T + A.B_ROLL, _T + A.B_PITCH, _T + A.B_YAW,
                _T + A.B_VX, _T + A.B_VY, _T + A.B_VZ] + wheels
    residuals = [A.B_Y, A.B_Z, A.B_VY, A.B_VZ, A.B_WX, A.B_WY, A.B_WZ,
                 _T + A.B_X, _T + A.B_Y, _T + A.B_Z, _T + A.B_VX, _T + A.B_VY, _T + A.B_VZ, _T + A.B_WX,
                 _T + A.B_WY, _T + A.B_WZ] + rates
    return np.array(unknowns, dtype=np.intp), np.array(residuals, dtype=np.intp)


def _conditions(p: np.ndarray) -> np.ndarray:
    q = mean_wind_parameters(p)
    q[A.P_STEER_INPUT + A.SI_KIND] = A.STEER_NONE
    return q


def combination_steady_course(p: np.ndarray, rest: np.ndarray) -> tuple[np.ndarray, float] | None:
    """The steady straight course of the packed combination in its mean wind, solved on the
    kernel's right-hand side from ``rest`` (its static equilibrium in still air), or None where
    the solver finds none within the model's range (a yaw, roll, pitch or steer beyond 0.5 rad)
    or an axle would need ``SATURATED_USE`` of its grip (a drift, not a course).

    Returns
    -------
    (ndarray, float) or None
        The state (X = Y = 0 for the tractor) and the road-wheel angle [rad].
    """
    q = _conditions(p)
    n = int(p[A.P_N_AXLES])
    unknowns, residual_idx = _indices(n)
    base = np.array(rest, dtype=np.float64)
    dy = base[_T + A.B_Y] - base[A.B_Y]
    base[A.B_X] = 0.0
    base[A.B_Y] = 0.0
    base[_T + A.B_Y] = dy
    ds = np.zeros(base.shape[0])
    deck, rows = no_deck()

    def state(x):
        s = base.copy()
        s[unknowns] = x[:-1]
        return s

    def residual(x):
        combination_rhs(_EVAL_TIME, state(x), float(x[-1]), q, _LEVEL, _NO_FIELD, _NO_FIELD, deck, rows, ds)
        r = ds[residual_idx].copy()
        r[7] -= ds[A.B_X]  # the trailer's earth speed along the road less the tractor's
        return r

    x0 = np.append(base[unknowns], 0.0)
    for method in ("lm", "hybr"):
        sol = optimize.root(residual, x0, method=method, tol=1e-12)
        if sol.success and np.all(np.isfinite(sol.x)) and np.max(np.abs(residual(sol.x))) <= 1e-6:
            break
    else:
        return None
    found = state(sol.x)
    angles = [sol.x[-1]] + [found[b + k] for b in (0, _T) for k in (A.B_ROLL, A.B_PITCH, A.B_YAW)]
    if max(abs(a) for a in angles) > 0.5:
        return None
    if max(axle_friction_use(q, found, float(sol.x[-1]))) >= SATURATED_USE:
        return None
    return found, float(sol.x[-1])


def axle_friction_use(q: np.ndarray, state: np.ndarray, steer: float) -> list[float]:
    """Each axle's friction use |sum F_y| / (mu sum F_z) at a state of the steady conditions
    ``q`` [-], front to rear (1 where an axle carries nothing)."""
    res = np.zeros(A.N_RESULT)
    deck, rows = no_deck()
    combination_rhs(_EVAL_TIME, state, steer, q, _LEVEL, _NO_FIELD, _NO_FIELD, deck, rows, res)
    R = A.R_OUT
    use = []
    for a in range(int(q[A.P_N_AXLES])):
        mu = q[A.P_AXLE + a * A.N_AXLE + A.A_MU]
        if a < A.TRACTOR_AXLES:
            idx = [R + L.O_FY + a, R + L.O_FY + a + 2], [R + L.O_FZ + a, R + L.O_FZ + a + 2]
        else:
            k = 2 * (a - A.TRACTOR_AXLES)
            idx = [R + A.OA_FY2 + k, R + A.OA_FY2 + k + 1], [R + A.OA_FZ2 + k, R + A.OA_FZ2 + k + 1]
        fy, fz = res[idx[0]].sum(), res[idx[1]].sum()
        use.append(abs(fy) / (mu * fz) if fz > 0 else 1.0)
    return use


COURSES: KeyedCache[tuple[np.ndarray, float] | None] = KeyedCache(1024, "articulated steady courses")
"""Steady courses found (or None), by the steady conditions and the rest state."""


def steady_course_from_rest(p: np.ndarray, rest: np.ndarray) -> tuple[np.ndarray, float] | None:
    """:func:`combination_steady_course`, cached on the steady conditions and the rest state
    (a sweep's realisations share one solve per speed and mean wind, in any order, on any
    worker)."""
    key = hashlib.sha256(_conditions(p).tobytes() + np.asarray(rest, dtype=np.float64).tobytes()).hexdigest()
    hit = COURSES.get(key, lambda: combination_steady_course(p, rest))
    return None if hit is None else (hit[0].copy(), hit[1])
