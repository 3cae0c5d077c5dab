"""The articulated lorry crossing the bridge: the coupled time loop of
:func:`~crosswind_cli.coupling.kernel.integrate_crossing_diagonal` (thesis 6.7, steps 1 to 7;
the bridge's step in the eigen-coordinates of its Newmark recursion) with the combination's RK4
step (:mod:`crosswind_cli.vehicle.articulated.kernel`) and all its wheel sets' tyre forces on the
modes: the tractor's four and the trailer's two per axle (docs/articulated.md, "On the bridge").

The loop is written out again rather than shared with the rigid lorry's: Numba would dispatch
a function passed as an argument once per stage (the note in vehicle/articulated/kernel.py).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..bridge.modal_state import (
    GUESS,
    I_WIN_HI,
    I_WIN_LO,
    MAX_LOAD_NODES,
    NEW,
    accept,
    commit,
    deck_loads_at,
    point_loads,
    predict,
    rebuild_window,
    window_start,
    window_trial,
)
from ..vehicle import layout as L
from ..vehicle.articulated import layout as A
from ..vehicle.articulated.kernel import end_state, record_state, rk4_steps
from .kernel import window_nodes


@njit(cache=True, nogil=True, error_model="numpy")
def combination_tyre_loads(out, n, deck_geom, n_trailer_sets, xd, yd, fy, fz):
    """All the combination's tyres' contact points on the deck (along it from its first node,
    across it from its axis [m]) and their forces on it [N], from step n's output channels:
    the tractor's four (W1..W4) then the trailer's sets. Returns their count."""
    for i in range(4):
        xd[i] = out[n, L.O_XW + i] - deck_geom[L.D_X0]
        yd[i] = out[n, L.O_YW + i] + deck_geom[L.D_LANE_Y]
        fy[i] = out[n, L.O_DECK_FY + i]
        fz[i] = out[n, L.O_DECK_FZ + i]
    for k in range(n_trailer_sets):
        xd[4 + k] = out[n, A.OA_XW2 + k] - deck_geom[L.D_X0]
        yd[4 + k] = out[n, A.OA_YW2 + k] + deck_geom[L.D_LANE_Y]
        fy[4 + k] = out[n, A.OA_DECK_FY2 + k]
        fz[4 + k] = out[n, A.OA_DECK_FZ2 + k]
    return 4 + n_trailer_sets


@njit(cache=True, nogil=True, error_model="numpy")
def integrate_combination_crossing(s0, p, road_z, wind_u, wind_w, deck_geom, tables, state, r_seg, seg_len, j_min,
                                   influence_on, centre, reach, n_steps, dt, tol, max_iter):
    """The coupled crossing of the articulated lorry, the bridge's step diagonal.

    Parameters
    ----------
    s0, p : ndarray
        The combination's state and parameters (``p``'s deck block: ``deck_geom``).
    road_z, wind_u, wind_w, deck_geom, tables, state, r_seg, seg_len, j_min, influence_on
        As :func:`~crosswind_cli.coupling.kernel.integrate_crossing_diagonal`.
    centre : float
        The middle of the combination's wheels ahead of the tractor's cg at rest [m] (negative:
        behind): where the deck window and the vehicle's influence on the deck's wind are centred.
    reach : float
        Half the deck window's length about ``centre`` [m] (every wheel within it).
    n_steps, dt, tol, max_iter
        As :func:`~crosswind_cli.coupling.kernel.integrate_crossing_diagonal`.

    Returns
    -------
    out, bridge, iterations, failed_step, end
        As :func:`~crosswind_cli.coupling.kernel.integrate_crossing_diagonal`; ``out`` the
        combination's channels (articulated.layout.N_OUT).
    """
    mu, n_real, c_q, c_abs, rows_q, rows_v, node_in, psi, flex, phi, deck_x, pts_phi, pts_rows, wind, \
        nodal_wind, consts = tables
    z, u, zp, e0, e1, w, z_ref, q_ref, ints, counts, scal, fac, wrows, y, wdisp, wvel, wbuf, load_node, \
        load_val, load_n, t_slot = state
    dz = deck_geom[L.D_SURFACE_DZ]
    m = s0.shape[0]
    n_trailer_sets = 2 * (int(p[A.P_N_AXLES] + 0.5) - A.TRACTOR_AXLES)
    n_tyres = 4 + n_trailer_sets
    if 2 * n_tyres > MAX_LOAD_NODES:
        raise ValueError("integrate_combination_crossing: MAX_LOAD_NODES cannot hold the combination's tyres' nodes")
    out = np.zeros((n_steps + 1, A.N_OUT))
    bridge = np.zeros((n_steps + 1, 3))
    iterations = np.zeros(n_steps, dtype=np.int64)
    s = s0.copy()
    trial = np.empty(m)
    k1 = np.zeros(A.N_RESULT)
    k2 = np.empty(m)
    k3 = np.empty(m)
    k4 = np.empty(m)
    tmp = np.empty(m)
    max_win = wdisp.shape[0] // 4
    wx = np.empty(max_win)
    win0_all = np.empty((max_win, L.N_WINDOW_COLS))
    win1_all = np.empty((max_win, L.N_WINDOW_COLS))
    surface = np.zeros((max(max_win, 2), L.N_SURFACE_COLS))
    xd = np.zeros(n_tyres)
    yd = np.zeros(n_tyres)
    fy = np.zeros(n_tyres)
    fz = np.zeros(n_tyres)
    pts = np.zeros(pts_phi.shape[0])
    speed = p[L.P_SPEED]

    start = np.int64(0)
    record_state(start, dt, s, p, road_z, wind_u, wind_w, wx, win0_all, start, surface, out, k1)
    for c in range(3):
        acc = 0.0
        for r in range(q_ref.shape[0]):
            acc += pts_phi[c, r] * q_ref[r]
        bridge[0, c] = acc

    for n in range(n_steps):
        t1 = (n + 1) * dt
        xc = s[A.B_X] + centre - deck_geom[L.D_X0]
        lo, hi = window_nodes(deck_x, xc, reach, speed * dt)
        nw = hi - lo
        for j in range(nw):
            wx[j] = deck_x[lo + j]
        deck_loads_at(t1, xc + speed * dt, r_seg, seg_len, j_min, influence_on, deck_x, wind, nodal_wind, node_in,
                      consts, fac, e0, e1, ints, counts, scal)
        if lo != ints[I_WIN_LO] or hi != ints[I_WIN_HI]:
            if nw > max_win:
                raise ValueError("integrate_combination_crossing: the deck window outgrew the state's max_window")
            rebuild_window(lo, hi, rows_q, rows_v, pts_rows, c_q, z, wrows, wdisp, wvel, ints, counts)
        predict(mu, n_real, z, u, e0, e1, scal, zp, wrows, y, ints)
        window_start(wdisp, wvel, ints, win0_all)
        combination_tyre_loads(out, n, deck_geom, n_trailer_sets, xd, yd, fy, fz)
        point_loads(GUESS, xd, yd, fy, fz, n_tyres, dz, deck_x, psi, load_node, load_val, load_n, t_slot)
        converged = False
        it = 0
        while it < max_iter:
            it += 1
            window_trial(GUESS, flex, phi, psi, consts, y, wdisp, wvel, wbuf, load_node, load_val, load_n, ints,
                         win1_all)
            for j in range(m):
                trial[j] = s[j]
            rk4_steps(n, n + 1, dt, trial, p, road_z, wind_u, wind_w, wx, win0_all, win1_all, nw, surface, out,
                      k1, k2, k3, k4, tmp)
            if end_state(trial, p) == L.END_NON_FINITE:
                return out[: n + 1], bridge[: n + 1], iterations[:n], -1, L.END_NON_FINITE
            record_state(n + 1, dt, trial, p, road_z, wind_u, wind_w, wx, win1_all, nw, surface, out, k1)
            combination_tyre_loads(out, n + 1, deck_geom, n_trailer_sets, xd, yd, fy, fz)
            point_loads(NEW, xd, yd, fy, fz, n_tyres, dz, deck_x, psi, load_node, load_val, load_n, t_slot)
            if accept(tol, c_q, c_abs, zp, y, z_ref, q_ref, t_slot, wrows, load_node, load_val, load_n, ints,
                      counts):
                converged = True
                break
        iterations[n] = it
        if not converged:
            return out[: n + 2], bridge[: n + 2], iterations[: n + 1], n, L.END_COMPLETED
        for j in range(m):
            s[j] = trial[j]
        commit(node_in, flex, phi, psi, pts_phi, consts, zp, e0, e1, scal, z, u, w, y, wdisp, wvel, wbuf, load_node,
               load_val, load_n, t_slot, ints, pts)
        for c in range(3):
            bridge[n + 1, c] = pts[c]
        end = end_state(s, p)
        if end != L.END_COMPLETED:
            return out[: n + 2], bridge[: n + 2], iterations[: n + 1], -1, end
    return out, bridge, iterations, -1, L.END_COMPLETED
