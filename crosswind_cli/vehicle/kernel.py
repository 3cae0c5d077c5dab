"""Numba kernels of the lorry model: the equations of motion and the RK4 time loop.

Implements thesis 4.2 to 4.5:

* body: lateral, vertical, roll, pitch and yaw in the body-fixed frame (VCS) at constant
  forward speed, Newton-Euler equations 4.13 to 4.16 with the product of inertia I_xz and
  the gyroscopic terms, gravity transformed into body axes with T_ve (4.4), Euler angles
  integrated from the body rates (4.6), no small-angle assumption;
* four wheel-tyre sets with lateral and vertical degrees of freedom relative to the body
  (4.17 to 4.28): linear suspension springs and dampers (4.12), tyre normal force zero when
  the tyre leaves the road (4.20, 4.21), Dugoff lateral force (4.24 to 4.26) on the slip
  angle of each wheel's own velocity in its own frame (4.23), front-wheel steer, camber
  from the axle's inclination;
* quasi-steady aerodynamic loads on the wind relative to the moving, rotating body
  (4.36 to 4.43), multiplied near a bridge tower by the shielding ratios (8.4 to 8.8);
* the delayed driver (4.52), with the delay exact on the time grid;
* on a bridge deck (thesis 6.2, 6.6.2): the surface under each tyre is the roughness plus
  the deck's vertical displacement plus the lateral offset times its rotation, interpolated
  with the beam's shape functions (6.29 to 6.31, :func:`deck_surface`); the contact point's
  velocity enters the tyre's normal force and slip angle (6.8 to 6.10, 6.32 to 6.34); the
  tyre forces on the deck are recorded for the bridge (6.28).

Everything works on plain float64 arrays laid out as in :mod:`crosswind_cli.vehicle.layout`.
The wheel equations use the exact absolute acceleration of the wheel centre in the rotating
body frame (transport, centripetal and Coriolis terms); the body equations contain no
wheel accelerations, so body accelerations are computed first and the wheel accelerations
follow explicitly (no coupled mass matrix is needed).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..aerodynamics.tower_shielding import tower_shielding
from ..bridge.shape_functions import hermite_cubic, hermite_cubic_slope
from ..road.surface import road_height
from .layout import (
    C_L,
    C_P,
    C_R,
    C_S,
    C_Y,
    D_DECK_AERO,
    D_LANE_Y,
    D_LENGTH,
    D_ON,
    D_SURFACE_DZ,
    D_X0,
    END_COMPLETED,
    END_LEFT_ROAD,
    END_NON_FINITE,
    END_ROLLED_OVER,
    N_DECK_GEOM,
    N_OUT,
    N_STATE,
    N_WINDOW_COLS,
    O_DECK_FY,
    O_DECK_FZ,
    O_DECK_Z,
    O_FY,
    O_FZ,
    O_INT_Y,
    O_ON_DECK,
    O_PITCH,
    O_ROLL,
    O_SEAT_AY,
    O_SEAT_AZ,
    O_SR,
    O_STEER,
    O_T,
    O_U_REL,
    O_VY_EARTH,
    O_VZ_EARTH,
    O_WIND_Y,
    O_X,
    O_XW,
    O_Y,
    O_YAW,
    O_YAW_WIND,
    O_YW,
    O_Z,
    O_ZVT,
    O_ZW,
    P_AF,
    P_CLZ,
    P_COEF,
    P_CUY,
    P_CUZ,
    P_CY,
    P_DCOEF,
    P_DECK_COEF,
    P_DECK_DCOEF,
    P_DECK_YAW_MIN,
    P_DELAY_STEPS,
    P_DRIVER_ON,
    P_FIELD_ON,
    P_G,
    P_GUST_OFF,
    P_GUST_ON,
    P_GUST_SPEED,
    P_H1,
    P_HA,
    P_IINV,
    P_IXX,
    P_IXZ,
    P_IYY,
    P_IZZ,
    P_KLZ,
    P_KUY,
    P_KUZ,
    P_LAMBDA1,
    P_LAMBDA2,
    P_LAMBDA3,
    P_LATERAL_LIMIT,
    P_LV,
    P_MASS,
    P_MU,
    P_MW,
    P_PRELOAD,
    P_RHO,
    P_ROLL_LIMIT,
    P_SEAT,
    P_SPEED,
    P_STEER_RATIO,
    P_TARGET_Y,
    P_TOWERS,
    P_WIND_MEAN,
    P_WIND_ONSET,
    P_WIND_RAMP,
    P_WIND_SIDE,
    P_WIND_VERT,
    P_XW,
    P_YAW_MIN,
    P_YW,
    S_ROLL,
    S_WHEEL0,
    S_Y,
    W_RX,
    W_RY,
    W_UZ,
    W_VRX,
    W_VRY,
    W_VUY,
    W_VUZ,
)


@njit(cache=True, inline="always", error_model="numpy")
def earth_to_vehicle(phi, theta, psi):
    """Entries of T_ve (thesis 4.4), earth -> vehicle, row by row; the rows are the body
    axes in earth components. Yaw-pitch-roll sequence."""
    cf = math.cos(phi)
    sf = math.sin(phi)
    ct = math.cos(theta)
    st = math.sin(theta)
    cp = math.cos(psi)
    sp = math.sin(psi)
    return (
        ct * cp,
        ct * sp,
        -st,
        sf * st * cp - cf * sp,
        sf * st * sp + cf * cp,
        sf * ct,
        cf * st * cp + sf * sp,
        cf * st * sp - sf * cp,
        cf * ct,
    )


@njit(cache=True, error_model="numpy")
def _poly(p, base, k, x):
    """Cubic c0 + c1 x + c2 x^2 + c3 x^3 with constants p[base + 4k : base + 4k + 4]."""
    j = base + 4 * k
    return p[j] + x * (p[j + 1] + x * (p[j + 2] + x * p[j + 3]))


@njit(cache=True, error_model="numpy")
def dugoff_lateral_force(tan_alpha, normal_force, cornering_stiffness, mu):
    """Dugoff lateral tyre force, thesis equations 4.24 to 4.26.

    Parameters
    ----------
    tan_alpha : float
        Tangent of the slip angle, v_y* / v_x* [-].
    normal_force : float
        Tyre normal force f_z* [N] (zero for a wheel off the road).
    cornering_stiffness : float
        C_y [N/rad].
    mu : float
        Friction coefficient [-].

    Returns
    -------
    float
        Lateral force along the wheel's y* axis [N]; saturates at mu * f_z*.
    """
    if normal_force <= 0.0:
        return 0.0
    abs_tan = abs(tan_alpha)
    if abs_tan < 1e-12:
        return -cornering_stiffness * tan_alpha
    lam = mu * normal_force / (2.0 * cornering_stiffness * abs_tan)
    f = (2.0 - lam) * lam if lam < 1.0 else 1.0
    return -cornering_stiffness * tan_alpha * f


@njit(cache=True, error_model="numpy")
def lateral_wind(t, x, p, wind_u, wind_geom):
    """Lateral wind normal to the road at time t and road position x, earth frame [m/s].

    Mean plus sharp-edged gust plus (when given) a turbulent field u(x, t) interpolated
    bilinearly on its grid ``wind_geom = (x0, dx, t0, dt)``; signed by the wind's side.
    """
    u = 0.0
    if t >= p[P_WIND_ONSET]:
        u = p[P_WIND_MEAN]
        if p[P_WIND_RAMP] > 0.0 and t < p[P_WIND_ONSET] + p[P_WIND_RAMP]:
            u *= (t - p[P_WIND_ONSET]) / p[P_WIND_RAMP]
        if p[P_FIELD_ON] > 0.0:
            u += _field(t, x, wind_u, wind_geom)
    if p[P_GUST_ON] <= t < p[P_GUST_OFF]:
        u += p[P_GUST_SPEED]
    return p[P_WIND_SIDE] * u


@njit(cache=True, error_model="numpy")
def vertical_wind(t, x, p, wind_w, wind_geom):
    """Vertical wind (upward positive) at time t and road position x [m/s]."""
    w = 0.0
    if t >= p[P_WIND_ONSET]:
        w = p[P_WIND_VERT]
        if p[P_FIELD_ON] > 0.0:
            w += _field(t, x, wind_w, wind_geom)
    return w


@njit(cache=True, inline="always", error_model="numpy")
def grid_cell(f, n):
    """Cell (i, i1) and weight w of the fractional grid index ``f`` on ``n`` samples, clamped
    to the ends; for one sample i = i1 = 0 and w = 0."""
    if f <= 0.0:
        i = 0
        w = 0.0
    elif f >= n - 1:
        i = n - 2 if n > 1 else 0
        w = 1.0 if n > 1 else 0.0
    else:
        i = int(f)
        w = f - i
    return i, (i + 1 if n > 1 else i), w


@njit(cache=True, error_model="numpy")
def _field(t, x, field, geom):
    ix, ix1, wx = grid_cell((x - geom[0]) / geom[1], field.shape[0])
    it, it1, wt = grid_cell((t - geom[2]) / geom[3], field.shape[1])
    return (
        (1.0 - wx) * ((1.0 - wt) * field[ix, it] + wt * field[ix, it1])
        + wx * ((1.0 - wt) * field[ix1, it] + wt * field[ix1, it1])
    )


@njit(cache=True, error_model="numpy")
def deck_surface(wx, win, xd, yd, dz):
    """Deck motion at a point of the road surface from the nodal values around it.

    Parameters
    ----------
    wx : ndarray (n,)
        Positions along the deck of the window's nodes [m], increasing.
    win : ndarray (n, 8)
        Their uy, uz [m], rx, ry [rad] and the rates of these (layout.W_*).
    xd, yd : float
        Point along the deck [m] and laterally from its axis [m] (Y of the deck's axes).
    dz : float
        Height of the road surface above the deck's axis [m].

    Returns
    -------
    found : bool
        False when the point lies outside the window (no deck contribution).
    zb, dzb_dx, dzb_dy, dzb_dt : float
        Vertical displacement of the surface (6.30) [m], its slopes [-] and its rate at the
        fixed point [m/s].
    vdy : float
        Lateral velocity of the surface point (6.34b) [m/s].

    Notes
    -----
    The vertical displacement of the axis is the beam's cubic Hermite interpolation of the
    two end nodes' uz and slope -ry (6.31a); the rotation rx and the lateral displacement
    are interpolated linearly (6.31b). A rotation rx about the axis moves a point at
    (yd, dz) by (-dz rx, yd rx).
    """
    n = wx.shape[0]
    if n < 2 or xd < wx[0] or xd > wx[n - 1]:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0
    k = 0
    while k < n - 2 and xd > wx[k + 1]:
        k += 1
    le = wx[k + 1] - wx[k]
    xi = (xd - wx[k]) / le
    h1, h2, h3, h4 = hermite_cubic(xi, le)
    g1, g2, g3, g4 = hermite_cubic_slope(xi, le)
    a = win[k]
    b = win[k + 1]
    uz = h1 * a[W_UZ] - h2 * a[W_RY] + h3 * b[W_UZ] - h4 * b[W_RY]
    duz = g1 * a[W_UZ] - g2 * a[W_RY] + g3 * b[W_UZ] - g4 * b[W_RY]
    vuz = h1 * a[W_VUZ] - h2 * a[W_VRY] + h3 * b[W_VUZ] - h4 * b[W_VRY]
    rx = (1.0 - xi) * a[W_RX] + xi * b[W_RX]
    drx = (b[W_RX] - a[W_RX]) / le
    vrx = (1.0 - xi) * a[W_VRX] + xi * b[W_VRX]
    vuy = (1.0 - xi) * a[W_VUY] + xi * b[W_VUY]
    return True, uz + yd * rx, duz + yd * drx, rx, vuz + yd * vrx, vuy - dz * vrx


@njit(cache=True, error_model="numpy")
def vehicle_rhs(t, s, steer, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, deck_win, deck_geom,
                ds, rec):
    """Time derivative of the state; optionally records the output channels.

    Parameters
    ----------
    t : float
        Time [s].
    s : ndarray (27,)
        State (layout.S_*).
    steer : float
        Front-wheel steer angle delta [rad], counter-clockwise about body z positive.
    p : ndarray
        Packed parameters (layout.P_*).
    road_z, road_geom : ndarray
        Road grid heights (ny, nx) [m] and (x0, dx, y0, dy) [m].
    wind_u, wind_w, wind_geom : ndarray
        Turbulent field components (nx, nt) [m/s] and their grid (x0, dx, t0, dt).
    deck_wx, deck_win, deck_geom : ndarray
        The bridge deck around the vehicle at this time (:func:`deck_surface`) and its
        placement (layout.D_*); ``deck_geom[D_ON] == 0`` on the ground.
    ds : ndarray (27,)
        Output: the derivative.
    rec : ndarray (N_OUT,) or (0,)
        When of length N_OUT, receives the output channels at this state.
    """
    V = p[P_SPEED]
    g = p[P_G]
    m = p[P_MASS]
    h1 = p[P_H1]

    X = s[0]
    Y = s[1]
    phi = s[3]
    theta = s[4]
    psi = s[5]
    vy = s[6]
    vz = s[7]
    wx = s[8]
    wy = s[9]
    wz = s[10]

    t00, t01, t02, t10, t11, t12, t20, t21, t22 = earth_to_vehicle(phi, theta, psi)
    cf = math.cos(phi)
    sf = math.sin(phi)
    ct = math.cos(theta)
    st = math.sin(theta)

    # earth "up" in body components (third column of T_ve)
    ux = t02
    uy = t12
    uz = t22

    # ---------------- aerodynamics (4.36 - 4.43) ----------------
    UY = lateral_wind(t, X, p, wind_u, wind_geom)
    UZ = vertical_wind(t, X, p, wind_w, wind_geom)
    # wind in body axes (4.36) minus body velocity (4.37)
    uxe = t01 * UY + t02 * UZ - V
    uye = t11 * UY + t12 * UZ - vy
    uze = t21 * UY + t22 * UZ - vz
    ure2 = uxe * uxe + uye * uye + uze * uze
    ure = math.sqrt(ure2)
    lat = math.sqrt(uye * uye + uze * uze)
    has_deck = deck_geom[D_ON] > 0.0
    on_deck = has_deck and 0.0 <= X - deck_geom[D_X0] <= deck_geom[D_LENGTH]
    cb = P_COEF
    db = P_DCOEF
    yb = P_YAW_MIN
    if on_deck and deck_geom[D_DECK_AERO] > 0.0:  # the set of the vehicle on the deck (6.25, Table 6.4)
        cb = P_DECK_COEF
        db = P_DECK_DCOEF
        yb = P_DECK_YAW_MIN
    yaw_rad = math.atan2(lat, -uxe)
    alpha = yaw_rad * p[yb + 2]  # yaw (4.39), in the table's unit
    if alpha < p[yb]:
        alpha = p[yb]
    elif alpha > p[yb + 1]:
        alpha = p[yb + 1]
    beta = math.atan2(uze, abs(uye))  # incidence (4.40), from below positive
    # lateral share of the crossflow, cos(beta) signed by the side (docs/assumptions.md):
    # S, Y and R follow the lateral relative wind and vanish, continuously, without it
    side = uye / lat if lat > 0.0 else 0.0
    q = 0.5 * p[P_RHO] * ure2 * p[P_AF]
    qL = q * p[P_LV]
    # side-dependent coefficients are odd in the lateral wind: C(alpha) - C(0) (docs/assumptions.md)
    cS = _poly(p, cb, C_S, alpha) - p[cb + 4 * C_S] + _poly(p, db, C_S, alpha) * beta
    cL = _poly(p, cb, C_L, alpha) + _poly(p, db, C_L, alpha) * beta
    cP = _poly(p, cb, C_P, alpha) + _poly(p, db, C_P, alpha) * beta
    cY = _poly(p, cb, C_Y, alpha) - p[cb + 4 * C_Y] + _poly(p, db, C_Y, alpha) * beta
    cR = _poly(p, cb, C_R, alpha) - p[cb + 4 * C_R] + _poly(p, db, C_R, alpha) * beta
    # passing a tower (8.4, 8.5): C_it = C_i SR_i(alpha_w, z_vt)
    zvt = math.nan
    sr_s = sr_l = sr_p = sr_y = sr_r = 1.0
    if p[P_TOWERS] > 0.0:
        zvt, sr_s, sr_l, sr_p, sr_y, sr_r = tower_shielding(p, P_TOWERS, X, yaw_rad * 57.29577951308232)
        cS *= sr_s
        cL *= sr_l
        cP *= sr_p
        cY *= sr_y
        cR *= sr_r
    Fy = q * cS * side
    Fz = q * cL
    Mx = qL * cR * side
    My = qL * cP
    Mz = qL * cY * side

    # gravity on the body in body axes: T_ve (0, 0, -m g)
    Fy += -m * g * uy
    Fz += -m * g * uz

    # ---------------- wheels: suspension forces on the body ----------------
    for i in range(4):
        b = 11 + 4 * i
        # force of the suspension on the wheel (4.12), with the static preload; its
        # reaction acts on the body at the suspension point SP_i = (x_i, y_i0, -h1)
        fby = p[P_KUY] * s[b] + p[P_CUY] * s[b + 2]
        fbz = p[P_KUZ] * s[b + 1] + p[P_CUZ] * s[b + 3] + p[P_PRELOAD + i]
        xs = p[P_XW + i]
        ys = p[P_YW + i]
        Fy += fby
        Fz += fbz
        Mx += ys * fbz + h1 * fby
        My += -xs * fbz
        Mz += xs * fby

    # ---------------- body accelerations (4.13 - 4.16) ----------------
    Ixx = p[P_IXX]
    Iyy = p[P_IYY]
    Izz = p[P_IZZ]
    Ixz = p[P_IXZ]
    # angular momentum H = I w with I = [[Ixx,0,-Ixz],[0,Iyy,0],[-Ixz,0,Izz]]
    hx = Ixx * wx - Ixz * wz
    hy = Iyy * wy
    hz = -Ixz * wx + Izz * wz
    # M - w x H
    gx = Mx - (wy * hz - wz * hy)
    gy = My - (wz * hx - wx * hz)
    gz = Mz - (wx * hy - wy * hx)
    dwx = p[P_IINV + 0] * gx + p[P_IINV + 1] * gy + p[P_IINV + 2] * gz
    dwy = p[P_IINV + 3] * gx + p[P_IINV + 4] * gy + p[P_IINV + 5] * gz
    dwz = p[P_IINV + 6] * gx + p[P_IINV + 7] * gy + p[P_IINV + 8] * gz
    # absolute acceleration of the cg in body axes: x is held (constant forward speed)
    acy = Fy / m
    acz = Fz / m
    dvy = acy - (wz * V - wx * vz)
    dvz = acz - (wx * vy - wy * V)

    # ---------------- kinematics (4.6 and 4.1) ----------------
    tt = st / ct
    ds[3] = wx + sf * tt * wy + cf * tt * wz
    ds[4] = cf * wy - sf * wz
    ds[5] = (sf * wy + cf * wz) / ct
    # earth velocity = T_ev v = T_ve^T v
    ds[0] = t00 * V + t10 * vy + t20 * vz
    ds[1] = t01 * V + t11 * vy + t21 * vz
    ds[2] = t02 * V + t12 * vy + t22 * vz
    ds[6] = dvy
    ds[7] = dvz
    ds[8] = dwx
    ds[9] = dwy
    ds[10] = dwz

    # ---------------- wheels: tyres and wheel equations (4.17 - 4.28) ----------------
    cd = math.cos(steer)
    sd = math.sin(steer)
    for i in range(4):
        b = 11 + 4 * i
        xw = p[P_XW + i]
        yw = p[P_YW + i] + s[b]
        zw = -h1 + s[b + 1]
        fsy = -p[P_KUY] * s[b] - p[P_CUY] * s[b + 2]
        fsz = -p[P_KUZ] * s[b + 1] - p[P_CUZ] * s[b + 3] - p[P_PRELOAD + i]
        ydw = s[b + 2]
        zdw = s[b + 3]
        mw = p[P_MW + i]
        # wheel-centre velocity in body axes: v + w x r + r_dot
        vwx = V + (wy * zw - wz * yw)
        vwy = vy + (wz * xw - wx * zw) + ydw
        vwz = vz + (wx * yw - wy * xw) + zdw
        # earth position and velocity of the wheel centre
        Xw = X + t00 * xw + t10 * yw + t20 * zw
        Yw = Y + t01 * xw + t11 * yw + t21 * zw
        Zw = s[2] + t02 * xw + t12 * yw + t22 * zw
        dXw = t00 * vwx + t10 * vwy + t20 * vwz
        dYw = t01 * vwx + t11 * vwy + t21 * vwz
        dZw = t02 * vwx + t12 * vwy + t22 * vwz
        h, hX, hY = road_height(road_z, road_geom[0], road_geom[1], road_geom[2], road_geom[3], Xw, Yw)
        # on the deck (6.29 to 6.34): the deck's displacement adds to the roughness, the
        # contact point moves with the deck
        ht = 0.0
        vdy = 0.0
        vdz = 0.0
        wheel_on_deck = False
        if has_deck:
            wheel_on_deck, zb, zbx, zby, ht, vdy = deck_surface(
                deck_wx, deck_win, Xw - deck_geom[D_X0], Yw + deck_geom[D_LANE_Y], deck_geom[D_SURFACE_DZ])
            if wheel_on_deck:
                h += zb
                hX += zbx
                hY += zby
                vdz = ht
        # normal force (4.20, 4.21): compression of the tyre of undeformed radius h_a
        comp = p[P_HA] - (Zw - h)
        N = 0.0
        if comp > 0.0:
            N = p[P_KLZ] * comp - p[P_CLZ] * (dZw - (hX * dXw + hY * dYw + ht))
            if N < 0.0:
                N = 0.0
        # wheel frame (WCS): spin axis y* along the axle (from the right to the left wheel),
        # steered about body z for the front wheels; x* horizontal in the wheel plane;
        # z* = x* x y*. Both wheels of an axle share it: computed for W1 (front), W2 (rear).
        if i < 2:
            if i == 0:
                ay = p[P_YW + 2] + s[19] - p[P_YW + 0] - s[11]
                az = s[20] - s[12]
            else:
                ay = p[P_YW + 3] + s[23] - p[P_YW + 1] - s[15]
                az = s[24] - s[16]
            an = math.sqrt(ay * ay + az * az)
            ay /= an
            az /= an
            if i == 0:
                yx = -ay * sd
                yy = ay * cd
            else:
                yx = 0.0
                yy = ay
            yz = az
            # x* = y* x up
            xx = yy * uz - yz * uy
            xy = yz * ux - yx * uz
            xz = yx * uy - yy * ux
            xn = math.sqrt(xx * xx + xy * xy + xz * xz)
            xx /= xn
            xy /= xn
            xz /= xn
            # z* = x* x y* (its x component is not needed: the wheel's x motion follows the body, 4.17)
            zy = xz * yx - xx * yz
            zz = xx * yy - xy * yx
            if i == 0:
                f_xx, f_xy, f_xz, f_yx, f_yy, f_yz, f_zy, f_zz = xx, xy, xz, yx, yy, yz, zy, zz
            else:
                r_xx, r_xy, r_xz, r_yx, r_yy, r_yz, r_zy, r_zz = xx, xy, xz, yx, yy, yz, zy, zz
        elif i == 2:
            xx, xy, xz, yx, yy, yz, zy, zz = f_xx, f_xy, f_xz, f_yx, f_yy, f_yz, f_zy, f_zz
        else:
            xx, xy, xz, yx, yy, yz, zy, zz = r_xx, r_xy, r_xz, r_yx, r_yy, r_yz, r_zy, r_zz
        # velocity relative to the contact point (6.8, 6.9): less the deck's, in body axes
        rvx = vwx
        rvy = vwy
        rvz = vwz
        if wheel_on_deck:
            rvx -= t01 * vdy + t02 * vdz
            rvy -= t11 * vdy + t12 * vdz
            rvz -= t21 * vdy + t22 * vdz
        vxs = rvx * xx + rvy * xy + rvz * xz
        vys = rvx * yx + rvy * yy + rvz * yz
        if vxs < 0.1:
            vxs = 0.1
        Fys = dugoff_lateral_force(vys / vxs, N, p[P_CY], p[P_MU])
        # total force on the wheel in body axes: suspension + tyre (T_vw) + gravity (T_ve)
        fwy = fsy + N * zy + Fys * yy - mw * g * uy
        fwz = fsz + N * zz + Fys * yz - mw * g * uz
        # absolute acceleration of the wheel centre less its relative part
        # a_cg + dw x r + w x (w x r) + 2 w x r_dot
        wrx = wy * zw - wz * yw
        wry = wz * xw - wx * zw
        wrz = wx * yw - wy * xw
        tay = acy + (dwz * xw - dwx * zw) + (wz * wrx - wx * wrz) + 2.0 * (wz * 0.0 - wx * zdw)
        taz = acz + (dwx * yw - dwy * xw) + (wx * wry - wy * wrx) + 2.0 * (wx * ydw - wy * 0.0)
        ds[b] = ydw
        ds[b + 1] = zdw
        ds[b + 2] = fwy / mw - tay
        ds[b + 3] = fwz / mw - taz
        if rec.shape[0] > 0:
            rec[O_FZ + i] = N
            rec[O_FY + i] = Fys
            rec[O_ZW + i] = Zw
            rec[O_YW + i] = Yw
            if has_deck:
                rec[O_XW + i] = Xw
            if wheel_on_deck:
                # the tyre's force on the deck (6.28): minus the deck's force on the tyre, earth axes
                zx = xy * yz - xz * yy
                fbx = N * zx + Fys * yx
                fby_t = N * zy + Fys * yy
                fbz_t = N * zz + Fys * yz
                rec[O_DECK_FY + i] = -(t01 * fbx + t11 * fby_t + t21 * fbz_t)
                rec[O_DECK_FZ + i] = -(t02 * fbx + t12 * fby_t + t22 * fbz_t)
            elif has_deck:
                rec[O_DECK_FY + i] = 0.0
                rec[O_DECK_FZ + i] = 0.0

    if rec.shape[0] > 0:
        rec[O_T] = t
        rec[O_X] = X
        rec[O_Y] = Y
        rec[O_Z] = s[2]
        rec[O_ROLL] = phi
        rec[O_PITCH] = theta
        rec[O_YAW] = psi
        rec[O_STEER] = steer
        rec[O_VY_EARTH] = ds[1]
        rec[O_VZ_EARTH] = ds[2]
        rec[O_WIND_Y] = UY
        rec[O_U_REL] = ure
        rec[O_YAW_WIND] = alpha
        # the deck's and the towers' channels only where there are any (the rest stay zero)
        if p[P_TOWERS] > 0.0:
            rec[O_SR + C_S] = sr_s
            rec[O_SR + C_L] = sr_l
            rec[O_SR + C_P] = sr_p
            rec[O_SR + C_Y] = sr_y
            rec[O_SR + C_R] = sr_r
            rec[O_ZVT] = zvt
        if has_deck:
            rec[O_ON_DECK] = 1.0 if on_deck else 0.0
            zc = 0.0
            if on_deck:
                _, zc, _, _, _, _ = deck_surface(deck_wx, deck_win, X - deck_geom[D_X0], Y + deck_geom[D_LANE_Y],
                                                 deck_geom[D_SURFACE_DZ])
            rec[O_DECK_Z] = zc
        # seat acceleration: a_cg + dw x r_s + w x (w x r_s), body axes
        sx = p[P_SEAT]
        sy = p[P_SEAT + 1]
        sz = p[P_SEAT + 2]
        wrx = wy * sz - wz * sy
        wry = wz * sx - wx * sz
        wrz = wx * sy - wy * sx
        rec[O_SEAT_AY] = acy + (dwz * sx - dwx * sz) + (wz * wrx - wx * wrz)
        rec[O_SEAT_AZ] = acz + (dwx * sy - dwy * sx) + (wx * wry - wy * wrx)


@njit(cache=True, error_model="numpy")
def _delayed(out, n, frac, d, dt, col, dcol):
    """Value of channel ``col`` at time (n + frac - d) dt from the recorded history.

    Grid points are taken exactly; half steps use cubic Hermite interpolation with the
    recorded derivative channel ``dcol``. Before the start the initial value holds.
    """
    j = n - d
    if j < 0:
        return out[0, col], out[0, dcol]
    if frac == 0.0:
        return out[j, col], out[j, dcol]
    if frac == 1.0:
        return out[j + 1, col], out[j + 1, dcol]
    y0 = out[j, col]
    y1 = out[j + 1, col]
    m0 = out[j, dcol] * dt
    m1 = out[j + 1, dcol] * dt
    s = frac
    s2 = s * s
    s3 = s2 * s
    value = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * m1
    deriv = ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * y1 + (3 * s2 - 2 * s) * m1) / dt
    return value, deriv


@njit(cache=True, error_model="numpy")
def _steer(p, out, n, frac, dt, s_stage):
    """Driver's steer angle (4.52) for the RK4 stage at (n + frac) dt."""
    if p[P_DRIVER_ON] <= 0.0:
        return 0.0
    d = int(p[P_DELAY_STEPS] + 0.5)
    if d == 0:
        # no delay: the stage state itself
        y = s_stage[1]
        _, t01, _, _, t11, _, _, t21, _ = earth_to_vehicle(s_stage[3], s_stage[4], s_stage[5])
        vy_e = t01 * p[P_SPEED] + t11 * s_stage[6] + t21 * s_stage[7]
    else:
        y, vy_e = _delayed(out, n, frac, d, dt, O_Y, O_VY_EARTH)
    delta = -p[P_LAMBDA1] * (y - p[P_TARGET_Y]) - p[P_LAMBDA2] * vy_e
    if p[P_LAMBDA3] != 0.0:
        # the trim driver: the integral of the lane offset up to the delayed time
        tau = (n + frac - d) * dt
        if d == 0:
            integral = out[n, O_INT_Y] + frac * dt * s_stage[1]
        else:
            integral, _ = _delayed(out, n, frac, d, dt, O_INT_Y, O_Y)
        if tau < 0.0:
            tau = 0.0
        delta -= p[P_LAMBDA3] * (integral - p[P_TARGET_Y] * tau)
    return delta / p[P_STEER_RATIO]


@njit(cache=True, error_model="numpy", inline="always")
def _record_integral(out, n, dt, s):
    """The integral of the cg's lateral position Y up to t = n dt (trapezoidal on the grid)."""
    if n == 0:
        out[0, O_INT_Y] = 0.0
    else:
        out[n, O_INT_Y] = out[n - 1, O_INT_Y] + 0.5 * dt * (out[n - 1, O_Y] + s[1])


MAX_RATE = 50.0
"""Body angular rate [rad/s] and wheel velocity relative to the body [m/s] beyond which a run
has diverged numerically (no physical motion of a road vehicle comes near)."""


@njit(cache=True, error_model="numpy", inline="always")
def end_state(s, p):
    """How the state ``s`` ends a run (layout.END_*): END_COMPLETED while it may go on."""
    acc = 0.0
    for j in range(N_STATE):
        acc += s[j]
    if not math.isfinite(acc):
        return END_NON_FINITE
    # rates no lorry reaches (a numerical instability grows through them within a few steps,
    # long before the state overflows): a body turning at 50 rad/s or a wheel moving at 50 m/s
    # relative to the body
    if abs(s[8]) > MAX_RATE or abs(s[9]) > MAX_RATE or abs(s[10]) > MAX_RATE:
        return END_NON_FINITE
    for i in range(4):
        if abs(s[S_WHEEL0 + 4 * i + 2]) > MAX_RATE or abs(s[S_WHEEL0 + 4 * i + 3]) > MAX_RATE:
            return END_NON_FINITE
    if abs(s[S_ROLL]) > p[P_ROLL_LIMIT]:
        return END_ROLLED_OVER
    if abs(s[S_Y] - p[P_TARGET_Y]) > p[P_LATERAL_LIMIT]:
        return END_LEFT_ROAD
    return END_COMPLETED


@njit(cache=True, error_model="numpy", inline="always")
def _blend(win0, win1, frac, win):
    """The deck window at a fraction of the step: linear in time between its two ends."""
    for r in range(win.shape[0]):
        for c in range(win.shape[1]):
            win[r, c] = (1.0 - frac) * win0[r, c] + frac * win1[r, c]


@njit(cache=True, error_model="numpy", inline="always")
def rk4_step(n, dt, s, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win0, win1, deck_geom, out,
             k1, k2, k3, k4, tmp, win, none):
    """Advance the state ``s`` in place from t = n dt to (n + 1) dt by one RK4 step.

    Stage 1 records the output channels of step n in ``out[n]`` (the driver's history).
    ``win0`` and ``win1`` are the deck window at the two ends of the step (zero rows on the
    ground); the stages see it interpolated linearly in time (``win`` is scratch space;
    ``none`` an empty array, the stages' "record nothing").
    """
    t = n * dt
    half = 0.5 * dt
    _record_integral(out, n, dt, s)
    _blend(win0, win1, 0.0, win)
    d1 = _steer(p, out, n, 0.0, dt, s)
    vehicle_rhs(t, s, d1, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom, k1, out[n])
    for j in range(N_STATE):
        tmp[j] = s[j] + half * k1[j]
    _blend(win0, win1, 0.5, win)
    d2 = _steer(p, out, n, 0.5, dt, tmp)
    vehicle_rhs(t + half, tmp, d2, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom, k2, none)
    for j in range(N_STATE):
        tmp[j] = s[j] + half * k2[j]
    d3 = _steer(p, out, n, 0.5, dt, tmp)
    vehicle_rhs(t + half, tmp, d3, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom, k3, none)
    for j in range(N_STATE):
        tmp[j] = s[j] + dt * k3[j]
    _blend(win0, win1, 1.0, win)
    d4 = _steer(p, out, n, 1.0, dt, tmp)
    vehicle_rhs(t + dt, tmp, d4, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom, k4, none)
    for j in range(N_STATE):
        s[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])


@njit(cache=True, error_model="numpy")
def record_state(n, dt, s, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom, out, k1):
    """Record the output channels of state ``s`` at t = n dt in ``out[n]``."""
    _record_integral(out, n, dt, s)
    d = _steer(p, out, n, 0.0, dt, s)
    vehicle_rhs(n * dt, s, d, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom, k1, out[n])


def no_deck() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The deck arguments of :func:`vehicle_rhs` on the ground."""
    return np.zeros(0), np.zeros((0, N_WINDOW_COLS)), np.zeros(N_DECK_GEOM)


@njit(cache=True, nogil=True, error_model="numpy")
def integrate_vehicle(s0, p, road_z, road_geom, wind_u, wind_w, wind_geom, n_steps, dt):
    """Fixed-step RK4 integration of the lorry on the ground (thesis 4.6.1, Figure 4.9).

    Parameters
    ----------
    s0 : ndarray (27,)
        Initial state.
    p : ndarray
        Packed parameters.
    road_z, road_geom, wind_u, wind_w, wind_geom : ndarray
        Road grid and turbulent wind field, see :func:`vehicle_rhs`.
    n_steps : int
        Number of steps.
    dt : float
        Time step [s].

    Returns
    -------
    out : ndarray (n_end + 1, N_OUT)
        Output channels at every time step, including the initial and final states; a run
        that ends early (``end``) stops at its last state within the model's range (for a
        numerical failure, its last finite state).
    state : ndarray (27,)
        Final state.
    end : int
        How the run ended (layout.END_*): completed, non-finite state, rolled over (|roll|
        past ``p[P_ROLL_LIMIT]``) or off the road (|Y - target| past ``p[P_LATERAL_LIMIT]``).
    """
    out = np.zeros((n_steps + 1, N_OUT))
    s = s0.copy()
    k1 = np.empty(N_STATE)
    k2 = np.empty(N_STATE)
    k3 = np.empty(N_STATE)
    k4 = np.empty(N_STATE)
    tmp = np.empty(N_STATE)
    deck_wx = np.zeros(0)
    win = np.zeros((0, N_WINDOW_COLS))
    deck_geom = np.zeros(N_DECK_GEOM)
    none = np.empty(0)
    for n in range(n_steps):
        rk4_step(n, dt, s, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, win, deck_geom, out,
                 k1, k2, k3, k4, tmp, win, none)
        end = end_state(s, p)
        if end == END_NON_FINITE:
            return out[: n + 1], s, end
        if end != END_COMPLETED:
            record_state(n + 1, dt, s, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom,
                         out, k1)
            return out[: n + 2], s, end
    record_state(n_steps, dt, s, p, road_z, road_geom, wind_u, wind_w, wind_geom, deck_wx, win, deck_geom, out, k1)
    return out, s, END_COMPLETED
