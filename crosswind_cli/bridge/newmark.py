"""Newmark-beta time integration of M u'' + C u' + K u = P(t) (thesis 6.7; Newmark 1959).

The effective stiffness K_eff = K + M / (beta dt^2) + gamma C / (beta dt) is factorised once
(LU, scipy); the time loop is one Numba kernel that does the forward and back substitution
every step, so no Python runs per step. Average acceleration (beta = 1/4, gamma = 1/2,
unconditionally stable, no numerical damping) is the default. The same kernel serves a
modal system (diagonal matrices) and the full finite-element system (verification).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _lu_solve(lu, piv, b, x):
    """Solve (P L U) x = b with LAPACK getrf factors (lu, piv as scipy.linalg.lu_factor gives)."""
    n = b.shape[0]
    for i in range(n):
        x[i] = b[i]
    for i in range(n):  # row interchanges, in order
        j = piv[i]
        if j != i:
            tmp = x[i]
            x[i] = x[j]
            x[j] = tmp
    for i in range(n):  # L y = Pb, unit lower
        s = x[i]
        for k in range(i):
            s -= lu[i, k] * x[k]
        x[i] = s
    for i in range(n - 1, -1, -1):  # U x = y
        s = x[i]
        for k in range(i + 1, n):
            s -= lu[i, k] * x[k]
        x[i] = s / lu[i, i]


@njit(cache=True, inline="always")
def newmark_constants(dt, beta, gamma):
    """The six integration constants of Newmark-beta (Newmark 1959; Chopra, Table 5.4.2).

    Parameters
    ----------
    dt : float
        Time step [s].
    beta, gamma : float
        Newmark parameters [-].

    Returns
    -------
    c1, c2, c3, c4, c5, c6 : float
        1 / (beta dt^2) [1/s^2], 1 / (beta dt) [1/s], 1 / (2 beta) - 1 [-],
        gamma / (beta dt) [1/s], gamma / beta - 1 [-] and dt (gamma / (2 beta) - 1) [s].

    References
    ----------
    Newmark, N. M. (1959). A method of computation for structural dynamics. *J. Eng. Mech.
    Div.*, ASCE, 85(EM3), 67-94; Chopra, A. K. *Dynamics of Structures*, Table 5.4.2.
    """
    return (
        1.0 / (beta * dt * dt),
        1.0 / (beta * dt),
        1.0 / (2.0 * beta) - 1.0,
        gamma / (beta * dt),
        gamma / beta - 1.0,
        dt * (gamma / (2.0 * beta) - 1.0),
    )


@njit(cache=True, nogil=True)
def newmark_history_load(M, C, E, al, be, up, vp, ap, zeta, dt, beta, gamma, mterm, cterm, out):
    """The effective load of a Newmark step from the previous step's state, without P:

        out = M (c1 u + c2 v + c3 a) + C (c4 u + c5 v + c6 a) + sum_l E_l (al_l zeta_l - be_l u)

    with the constants of :func:`newmark_constants` and the lag states of
    :func:`newmark_kernel` (``E`` with zero lags for none).

    Parameters
    ----------
    M, C : ndarray (n, n)
        Mass [kg] and damping [N s/m] (or their modal counterparts).
    E : ndarray (n_lags, n, n)
        Lag-state matrices (n_lags = 0 for none).
    al, be : ndarray (n_lags,)
        Lag-state update coefficients [-] (:meth:`~crosswind_cli.bridge.modal.ModalSystem.lag_coefficients`).
    up, vp, ap : ndarray (n,)
        Displacement [m], velocity [m/s] and acceleration [m/s^2] of the previous step.
    zeta : ndarray (n_lags, n)
        Lag states of the previous step [m].
    dt : float
        Time step [s].
    beta, gamma : float
        Newmark parameters [-].
    mterm, cterm : ndarray (n,)
        Scratch space.
    out : ndarray (n,)
        Receives the effective load [N] (add P at the new time before solving).

    References
    ----------
    Newmark (1959); thesis 6.7.
    """
    n = up.shape[0]
    c1, c2, c3, c4, c5, c6 = newmark_constants(dt, beta, gamma)
    for i in range(n):
        mterm[i] = c1 * up[i] + c2 * vp[i] + c3 * ap[i]
        cterm[i] = c4 * up[i] + c5 * vp[i] + c6 * ap[i]
    n_lags = E.shape[0]
    for i in range(n):
        acc = 0.0
        for k in range(n):
            acc += M[i, k] * mterm[k] + C[i, k] * cterm[k]
        for lg in range(n_lags):
            for k in range(n):
                acc += E[lg, i, k] * (al[lg] * zeta[lg, k] - be[lg] * up[k])
        out[i] = acc


@njit(cache=True, nogil=True)
def newmark_velocity_acceleration(x, up, vp, ap, dt, beta, gamma, v, a):
    """Velocity and acceleration that go with the new displacement of a Newmark step.

    a = c1 (x - up) - c2 vp - c3 ap and v = vp + dt ((1 - gamma) ap + gamma a).

    Parameters
    ----------
    x : ndarray (n,)
        New displacement [m].
    up, vp, ap : ndarray (n,)
        Displacement [m], velocity [m/s] and acceleration [m/s^2] of the previous step.
    dt : float
        Time step [s].
    beta, gamma : float
        Newmark parameters [-].
    v, a : ndarray (n,)
        Receive the new velocity [m/s] and acceleration [m/s^2].

    References
    ----------
    Newmark (1959).
    """
    c1, c2, c3, _, _, _ = newmark_constants(dt, beta, gamma)
    for i in range(x.shape[0]):
        a[i] = c1 * (x[i] - up[i]) - c2 * vp[i] - c3 * ap[i]
        v[i] = vp[i] + dt * ((1.0 - gamma) * ap[i] + gamma * a[i])


@njit(cache=True, nogil=True)
def newmark_lag_update(zeta, al, be, up, u):
    """Advance the lag states by the trapezoidal rule: zeta_l = al_l zeta_l + be_l (u - up).

    Parameters
    ----------
    zeta : ndarray (n_lags, n)
        Lag states [m], updated in place.
    al, be : ndarray (n_lags,)
        Update coefficients [-].
    up, u : ndarray (n,)
        Displacements of the previous and the new step [m].

    References
    ----------
    Thesis 2.3.1.3, equation 2.11 (first-order lag filters of the self-excited loads).
    """
    for lg in range(zeta.shape[0]):
        for i in range(u.shape[0]):
            zeta[lg, i] = al[lg] * zeta[lg, i] + be[lg] * (u[i] - up[i])


@njit(cache=True, nogil=True)
def newmark_kernel(M, C, lu, piv, P, dt, u0, v0, a0, beta, gamma, E, al, be):
    """The Newmark loop on dense arrays.

    Optional lag states (``E`` of shape (n_lags, n, n), ``al``, ``be`` of length n_lags; pass
    n_lags = 0 for none) add the force sum_l E_l z_l with z_l integrated by the trapezoidal
    rule, z_l,s = al_l z_l,s-1 + be_l (u_s - u_s-1); the part ``-sum_l be_l E_l`` of it must
    already be in the factorised effective stiffness (``self_excited`` does this). The lag
    states start at zero.

    Parameters
    ----------
    M, C : ndarray (n, n)
        Mass [kg] and damping [N s/m] (or their modal counterparts).
    lu, piv : ndarray
        LU factors of the effective stiffness (``scipy.linalg.lu_factor``; ``piv`` int64).
    P : ndarray (n_steps, n)
        Load history [N] at t_s = s dt.
    dt : float
        Time step [s].
    u0, v0, a0 : ndarray (n,)
        Initial displacement [m], velocity [m/s] and acceleration [m/s^2].
    beta, gamma : float
        Newmark parameters [-].
    E : ndarray (n_lags, n, n)
        Lag-state matrices.
    al, be : ndarray (n_lags,)
        Lag-state update coefficients [-].

    Returns
    -------
    U, V, A : ndarray (n_steps, n)
        Displacements [m], velocities [m/s] and accelerations [m/s^2].

    References
    ----------
    Thesis 6.7; Newmark (1959).
    """
    n_steps, n = P.shape
    U = np.empty((n_steps, n))
    V = np.empty((n_steps, n))
    A = np.empty((n_steps, n))
    for i in range(n):
        U[0, i] = u0[i]
        V[0, i] = v0[i]
        A[0, i] = a0[i]
    zeta = np.zeros((E.shape[0], n))
    rhs = np.empty(n)
    mterm = np.empty(n)
    cterm = np.empty(n)
    for s in range(1, n_steps):
        newmark_history_load(M, C, E, al, be, U[s - 1], V[s - 1], A[s - 1], zeta, dt, beta, gamma, mterm, cterm, rhs)
        for i in range(n):
            rhs[i] += P[s, i]
        _lu_solve(lu, piv, rhs, U[s])
        newmark_velocity_acceleration(U[s], U[s - 1], V[s - 1], A[s - 1], dt, beta, gamma, V[s], A[s])
        newmark_lag_update(zeta, al, be, U[s - 1], U[s])
    return U, V, A


def _dense(a) -> np.ndarray:
    import scipy.sparse  # loaded when a full FE system is integrated, not with the package

    if scipy.sparse.issparse(a):
        a = a.toarray()
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64))


def newmark(M, C, K, P, dt, u0, v0, beta: float = 0.25, gamma: float = 0.5):
    """Integrate M u'' + C u' + K u = P(t) by Newmark-beta.

    Parameters
    ----------
    M, C, K : array_like or scipy.sparse matrix (n, n)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices (or their generalised,
        modal counterparts). Sparse matrices are converted to dense.
    P : array_like (n_steps, n)
        Load history [N] at t_s = s dt, s = 0..n_steps-1.
    dt : float
        Time step [s].
    u0, v0 : array_like (n,)
        Initial displacement [m] and velocity [m/s]; the initial acceleration follows from
        the equation of motion at t = 0.
    beta, gamma : float
        Newmark parameters (1/4, 1/2: average acceleration).

    Returns
    -------
    u, v, a : ndarray (n_steps, n)
        Displacements [m], velocities [m/s] and accelerations [m/s^2].

    Raises
    ------
    ValueError
        If the matrices are not n x n and P not n_steps x n, or dt, beta or gamma is not
        positive.

    References
    ----------
    Thesis 6.7 (the bridge's equation 6.11 by the Newmark-beta method); Newmark, N. M.
    (1959). A method of computation for structural dynamics. *J. Eng. Mech. Div.*, ASCE,
    85(EM3), 67-94.
    """
    Md, Cd, Kd = _dense(M), _dense(C), _dense(K)
    P = np.ascontiguousarray(np.asarray(P, dtype=np.float64))
    if P.ndim == 1:
        P = P[:, None]
    n = Kd.shape[0]
    if Md.shape != (n, n) or Cd.shape != (n, n) or P.shape[1] != n:
        raise ValueError("M, C, K must be n x n and P n_steps x n")
    if not (dt > 0 and beta > 0 and gamma > 0):
        raise ValueError("dt, beta and gamma must be positive")
    u0 = np.asarray(u0, dtype=np.float64).reshape(n)
    v0 = np.asarray(v0, dtype=np.float64).reshape(n)
    a0 = np.linalg.solve(Md, P[0] - Cd @ v0 - Kd @ u0)
    k_eff = Kd + Md / (beta * dt * dt) + gamma * Cd / (beta * dt)
    import scipy.linalg

    lu, piv = scipy.linalg.lu_factor(k_eff)
    no_lags = np.zeros((0, n, n))
    return newmark_kernel(Md, Cd, lu, piv.astype(np.int64), P, float(dt), u0, v0, a0, float(beta), float(gamma),
                          no_lags, np.zeros(0), np.zeros(0))
