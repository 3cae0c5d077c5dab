"""A sprung mass crossing a bridge, by the same partitioned scheme as the lorry (thesis 6.7):
the verification model of vehicle-bridge interaction.

The textbook vehicle of Biggs (1964) and Yang and Yau (1997): a mass m_v on a spring k_v and
a dashpot c_v, moving at constant speed v along the deck axis. With z its displacement from
the static position and w the deck's vertical displacement under it (the same Hermite
interpolation and deck window as the lorry's tyres, :func:`~crosswind_cli.vehicle.kernel.deck_surface`),

    m_v z'' = k_v (w - z) + c_v (dw/dt - z'),   dw/dt = w_,t + v w_,x,

and the deck carries the downward contact force m_v g + k_v (w - z) + c_v (dw/dt - z') at
the contact point. Within every step the vehicle's RK4 step and the bridge's Newmark-beta
step are iterated until the modal displacements converge, exactly as in
:func:`~crosswind_cli.coupling.kernel.integrate_crossing`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..bridge.deck_surface import N_SURFACE_COLS, deck_surface
from ..bridge.newmark import _lu_solve, newmark_history_load, newmark_velocity_acceleration
from ..constants import GRAVITY
from ..vehicle.kernel import stage_window
from ..vehicle.layout import N_WINDOW_COLS
from .kernel import accept_iterate, deck_window, shape_values


@njit(cache=True, error_model="numpy")
def _contact(win, n, x, z, zd, speed, k, c, mass):
    """Spring-damper force on the mass (upward, from its static position) and the total
    downward force on the deck; zero deck motion off the deck (``win``: the surface window
    of n nodes)."""
    found, w, wxd, _, wt, _ = deck_surface(win, n, x, 0.0, 0.0)
    if not found:
        w = 0.0
        wxd = 0.0
        wt = 0.0
    f = k * (w - z) + c * (wt + speed * wxd - zd)
    return f, mass * GRAVITY + f


@njit(cache=True, error_model="numpy")
def _accel(win, n, x, z, zd, speed, k, c, mass):
    f, _ = _contact(win, n, x, z, zd, speed, k, c, mass)
    return f / mass


@njit(cache=True, error_model="numpy")
def _solve_with_contact(lu, piv, base, deck_x, phi, x, force, buf, rhs, out):
    """Newmark step's displacements with the downward contact ``force`` at ``x`` (none off the deck)."""
    for r in range(base.shape[0]):
        rhs[r] = base[r]
    if 0.0 <= x <= deck_x[deck_x.shape[0] - 1]:
        shape_values(deck_x, phi, x, 0.0, 0.0, buf)
        for r in range(base.shape[0]):
            rhs[r] -= force * buf[1, r]
    _lu_solve(lu, piv, rhs, out)


@njit(cache=True, nogil=True, error_model="numpy")
def cross_sprung_mass(deck_x, phi, Me, Ce, lu, piv, mass, stiffness, damping, speed, x_start, n_steps, dt,
                      tol, max_iter):
    """Integrate the sprung mass crossing the deck.

    The mass starts at rest in its static position with the deck at rest; within every step
    the RK4 step of the mass and the Newmark step of the bridge (average acceleration) are
    iterated until the modal displacements converge.

    Parameters
    ----------
    deck_x : ndarray (n_deck,)
        Deck nodes from the first [m].
    phi : ndarray (n_deck, 4, N)
        Mass-normalised deck shapes uy, uz [m], rx, ry [rad] per unit modal coordinate.
    Me, Ce : ndarray (N, N)
        Modal mass [-] and damping [1/s] per unit modal mass; ``lu``, ``piv`` the effective
        stiffness's LU factors (average acceleration, beta = 1/4, gamma = 1/2).
    mass, stiffness, damping : float
        m_v [kg], k_v [N/m], c_v [N s/m].
    speed : float
        v [m/s].
    x_start : float
        Position of the mass at t = 0 along the deck axis (negative: on the approach) [m].
    n_steps, dt, tol, max_iter
        Steps [-], step [s], relative convergence tolerance of the modal displacements [-]
        and iteration limit [-].

    Returns
    -------
    q : ndarray (n_steps + 1, N)
        Modal displacements [unit of the modal coordinate].
    vehicle : ndarray (n_steps + 1, 3)
        z [m], z' [m/s], z'' [m/s^2] of the mass, from its static position, up positive.
    iterations : ndarray (n_steps,) of int64
        Iterations used in each step [-].
    failed_step : int
        -1, or the step that did not converge (the outputs end there).

    References
    ----------
    Thesis 6.7 (the partitioned iteration) and 2.3.2 (the vehicle as a lumped mass on a
    spring-dashpot unit); Biggs, J. M. (1964). *Introduction to Structural Dynamics*;
    Yang, Y. B. and Yau, J. D. (1997). Vehicle-bridge interaction element for dynamic
    analysis. *J. Struct. Eng.*, ASCE, 123(11), 1512-1518.
    """
    beta = 0.25
    gamma = 0.5
    n_modes = Me.shape[0]
    n_deck = deck_x.shape[0]
    q = np.zeros((n_steps + 1, n_modes))
    v = np.zeros(n_modes)
    a = np.zeros(n_modes)
    veh = np.zeros((n_steps + 1, 3))
    iterations = np.zeros(n_steps, dtype=np.int64)
    guess = np.empty(n_modes)
    qn = np.empty(n_modes)
    vn = np.empty(n_modes)
    an = np.empty(n_modes)
    base = np.empty(n_modes)
    rhs = np.empty(n_modes)
    mterm = np.empty(n_modes)
    cterm = np.empty(n_modes)
    buf = np.empty((2, n_modes))
    no_lags = np.zeros((0, n_modes, n_modes))
    no_coef = np.zeros(0)
    zeta = np.zeros((0, n_modes))
    wx = np.empty(n_deck)
    win0 = np.empty((n_deck, N_WINDOW_COLS))
    win1 = np.empty((n_deck, N_WINDOW_COLS))
    win = np.zeros((max(n_deck, 2), N_SURFACE_COLS))
    z = 0.0
    zd = 0.0
    f_prev = GRAVITY * mass
    for n in range(n_steps):
        x0 = x_start + speed * n * dt
        x1 = x0 + speed * dt
        deck_window(deck_x, phi, q[n], v, 0, n_deck, wx, win0)
        newmark_history_load(Me, Ce, no_lags, no_coef, no_coef, q[n], v, a, zeta, dt, beta, gamma, mterm, cterm, base)
        # first guess from the previous contact force
        _solve_with_contact(lu, piv, base, deck_x, phi, x0, f_prev, buf, rhs, guess)
        converged = False
        it = 0
        while it < max_iter:
            it += 1
            newmark_velocity_acceleration(guess, q[n], v, a, dt, beta, gamma, vn, an)
            deck_window(deck_x, phi, guess, vn, 0, n_deck, wx, win1)
            # RK4 of the mass over the moving deck (linear in time between the step's ends)
            stage_window(wx, win0, win1, n_deck, 0.0, win)
            k1z = zd
            k1v = _accel(win, n_deck, x0, z, zd, speed, stiffness, damping, mass)
            stage_window(wx, win0, win1, n_deck, 0.5, win)
            xm = x0 + 0.5 * speed * dt
            k2z = zd + 0.5 * dt * k1v
            k2v = _accel(win, n_deck, xm, z + 0.5 * dt * k1z, k2z, speed, stiffness, damping, mass)
            k3z = zd + 0.5 * dt * k2v
            k3v = _accel(win, n_deck, xm, z + 0.5 * dt * k2z, k3z, speed, stiffness, damping, mass)
            stage_window(wx, win0, win1, n_deck, 1.0, win)
            k4z = zd + dt * k3v
            k4v = _accel(win, n_deck, x1, z + dt * k3z, k4z, speed, stiffness, damping, mass)
            z1 = z + dt / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z)
            zd1 = zd + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
            _, f1 = _contact(win, n_deck, x1, z1, zd1, speed, stiffness, damping, mass)
            _solve_with_contact(lu, piv, base, deck_x, phi, x1, f1, buf, rhs, qn)
            if accept_iterate(qn, guess, tol):
                converged = True
                break
        iterations[n] = it
        if not converged:
            return q[: n + 1], veh[: n + 1], iterations[: n + 1], n
        newmark_velocity_acceleration(qn, q[n], v, a, dt, beta, gamma, vn, an)
        for r in range(n_modes):
            q[n + 1, r] = qn[r]
            v[r] = vn[r]
            a[r] = an[r]
        z = z1
        zd = zd1
        f_prev = f1
        veh[n + 1, 0] = z
        veh[n + 1, 1] = zd
        veh[n + 1, 2] = (f1 - mass * GRAVITY) / mass
    return q, veh, iterations, -1
