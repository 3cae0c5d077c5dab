"""The bridge's Newmark step in the eigen-coordinates of its recursion: O(modes) per step
(thesis 6.7; Newmark 1959).

With average acceleration (beta = 1/4, gamma = 1/2) and the trapezoidal lag update of
:mod:`.newmark`, the modal step of :class:`~crosswind_cli.bridge.modal.ModalSystem`

    Me q'' + Ce q' + Ke q - sum_l E_l zeta_l = f,      zeta_l' = -lam_l zeta_l + q',

is the trapezoidal rule on the first-order system y' = F y + G f in the state
y = (q, q', zeta_1 .. zeta_L) of m = (2 + L) N coordinates:

    y_n+1 = A y_n + B (f_n + f_n+1),   A = (I - h F)^-1 (I + h F),   B = (I - h F)^-1 h G,

h = dt / 2 (the dense kernel's acceleration is the equation of motion at every step, so it
need not be carried; q_n+1 responds to f_n+1 through K_eff^-1, the dense kernel's effective
stiffness). The system is linear and time-invariant: F = V S V^-1 is diagonalised once,
A = V mu V^-1 with mu = (1 + h s) / (1 - h s), and the step is

    z_n+1 = mu z_n + V^-1 B (f_n + f_n+1),      y = V z,

O(m) per step. In real arithmetic: a real eigenvalue keeps one real coordinate, a conjugate
pair (s, conj s) one complex coordinate stored as its real and imaginary parts,
y = sum_real v z + sum_pairs 2 Re(v z).

What a crossing needs per step then costs O(m) per deck quantity instead of O(N^2):

* the deck's nodal displacements in the window under the vehicle: rows of Phi V (m each)
  on the step's prediction, once per step; within the vehicle-bridge iteration the tyres'
  own contribution through a banded node-to-node table Phi K_eff^-1 Phi^T (independent of
  N), and the nodal rates by Newmark's v_n+1 = (2 / dt) (u_n+1 - u_n) - v_n;
* the tyre forces into the state: columns of V^-1 B Phi^T (m each) per loaded node and
  component, and their modal displacements K_eff^-1 Phi^T (N each) for the convergence test;
* the deck's wind loads (static plus buffeting): V^-1 B f_wind(t_k) at all wind samples by
  one matrix product before the loop; the vehicle's influence on them (6.16 to 6.23) is kept
  in the two samples around the step and updated where a node changes segment;
* the iteration's convergence test, max |q_new - q_guess| <= tol max |q_new| as in the dense
  kernel, decided exactly from O(m) bounds: q_new - q_guess is the tyre loads' difference
  (O(N)), max |q_new| is at least |q_new[r*]| (one row; r* the largest modal displacement at
  the last exact evaluation) and within max |q_ref + t| -+ sum_k c_k |p_k - z_ref_k| of a state
  z_ref whose q_ref is known; only a decision the bounds leave open costs the N m product
  (counted in ``counts[K_EXACT]``; none in the thesis crossing, which converges in one pass
  far from the tolerance).

The decomposition's conditioning is checked (:func:`diagonalise`): cond(V), and what matters
for the step, the componentwise condition of reading q and q' from z,
kappa = max_r (|c| |V^-1| 1)_r (rounding z by eps moves q, q' by at most eps kappa max |y|),
with a short run against the dense recursion in y; :func:`bridge_step_tables` declines when
kappa or that run's error is too large, and the caller keeps the dense step. The lag states'
eigenvalues cluster at -lam_l (about half of them within 1e-9), so cond(V) grows with the
modes (2-norm: 450 at 50 modes, 8e7 at 200 modes of the thesis bridge) while kappa stays
small (19 at 50 modes, 31 at 200): the nearly parallel eigenvectors are lag states that barely
reach q and q'. Results equal the dense kernel's to rounding, not bit for bit (another order
of operations; the dense kernel's acceleration, c1 (q_n+1 - q_n) - ..., loses digits to the
static deflection, so the diagonal step is the closer of the two to exact arithmetic).

The per-step functions take plain arrays (a NamedTuple's members cost Numba a reference
count each at every call); :class:`BridgeStepTables` and :class:`BridgeStepState` hold them
and a kernel unpacks them once per run.

References
----------
Thesis 6.7 (Newmark-beta for the bridge, the vehicle-bridge iteration); thesis 6.4.3 and
2.3.1.3 (self-excited loads by rational-function lag states, equations 6.24, 2.9-2.11);
6.6.1-6.6.2 (equations 6.28-6.34, the tyres on the deck); Newmark, N. M. (1959). A method
of computation for structural dynamics. *J. Eng. Mech. Div.*, ASCE, 85(EM3), 67-94.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit

from .shape_functions import hermite_cubic

# deck-node components of the tables, as coupling.kernel's phi[node, c, mode]
C_UY, C_UZ, C_RX, C_RY = 0, 1, 2, 3
N_COMP = 4
# the tyre-load slots: the iteration's guess and its new iterate
GUESS, NEW = 0, 1
MAX_LOAD_NODES = 24
"""Loaded deck nodes per slot (a point load loads the two nodes of its element): twelve loads,
the articulated lorry's ten wheel sets with room for a fourth trailer axle's."""
# BridgeStepState.ints
I_CELL, I_WIN_LO, I_WIN_HI, I_RSTAR, I_NCOLS, I_INF_LO, I_INF_HI, I_SCRATCH = 0, 1, 2, 3, 4, 5, 6, 7
# BridgeStepState.counts
K_EXACT, K_WINDOW, K_SAMPLE, K_FACTOR = 0, 1, 2, 3
# BridgeStepState.scal
S_WT, S_SCRATCH = 0, 1
# BridgeStepTables.consts
T_DT, T_WIND_T0, T_WIND_DT, T_C4 = 0, 1, 2, 3

DEFAULT_MAX_CONDITION = 1.0e4
"""Componentwise condition of q, q' from z above which :func:`bridge_step_tables` declines."""
DEFAULT_MAX_CHECK_ERROR = 1.0e-10
"""Self-check error above which :func:`bridge_step_tables` declines (the dense step is kept)."""


# ---------------------------------------------------------------- the decomposition (Python)


@dataclass
class ModalDiagonal:
    """The diagonalised Newmark recursion of a modal system (module docstring).

    Attributes
    ----------
    dt : float
        Time step [s].
    n_modes, n_lags : int
        N modes and L lag states per mode; the state has m = (2 + L) N coordinates.
    n_real, n_pairs : int
        Real eigenvalues and conjugate pairs (n_real + 2 n_pairs = m).
    s : ndarray (n_real + n_pairs,) complex
        Eigenvalues of F [1/s]: the real ones, then the pairs' members with Im s > 0.
    mu : ndarray (m,)
        Step factors mu = (1 + h s) / (1 - h s): the real ones, then the pairs' real parts,
        then their imaginary parts [-].
    V, V_inv : ndarray (m, m)
        Real eigenvector matrix, y = V z (columns v; 2 Re v, -2 Im v), and its inverse.
    B : ndarray (m, N)
        V^-1 B: the coordinates' input per modal force, applied to f_n + f_n+1.
    c_q, c_v : ndarray (N, m)
        The rows of V that give the modal displacements q and velocities q'.
    condition : float
        Condition number of V in the 1-norm, ||V||_1 ||V^-1||_1 [-].
    output_condition : float
        Componentwise condition of q and q' read from z, max over the rows r of c_q and c_v of
        (|c| |V^-1| 1)_r [-] (1 for an orthogonal V).
    residual : float
        ||A V - V mu||_F / (||A||_F ||V||_F) [-].
    check_error : float
        Largest difference of q and q' between the diagonal and the dense recursion in y over
        a short run from a random state under random loads, relative to their largest value
        [-].
    """

    dt: float
    n_modes: int
    n_lags: int
    n_real: int
    n_pairs: int
    s: np.ndarray
    mu: np.ndarray
    V: np.ndarray
    V_inv: np.ndarray
    B: np.ndarray
    c_q: np.ndarray
    c_v: np.ndarray
    condition: float
    output_condition: float
    residual: float
    check_error: float

    @property
    def dim(self) -> int:
        """m, the number of real coordinates of the state."""
        return self.n_real + 2 * self.n_pairs

    def state(self, q, v, zeta=None) -> np.ndarray:
        """Coordinates z = V^-1 y of a state.

        Parameters
        ----------
        q, v : ndarray (N,)
            Modal displacements and velocities.
        zeta : ndarray (L, N), optional
            Lag states (zero by default).

        Returns
        -------
        ndarray (m,)
            The coordinates.
        """
        n = self.n_modes
        y = np.zeros(self.dim)
        y[:n] = q
        y[n:2 * n] = v
        if zeta is not None and self.n_lags:
            y[2 * n:] = np.asarray(zeta, dtype=float).reshape(-1)
        return self.V_inv @ y


def first_order_matrices(Me, Ce, Ke, E, lam):
    """F and G of y' = F y + G f for y = (q, q', zeta_1 .. zeta_L).

    Parameters
    ----------
    Me, Ce, Ke : ndarray (N, N)
        Modal mass [-], damping [1/s] and stiffness [1/s^2] per unit modal mass
        (self-excited parts included).
    E : ndarray (L, N, N)
        Lag-state matrices [1/s^2].
    lam : ndarray (L,)
        Lag rates [1/s].

    Returns
    -------
    F : ndarray (m, m)
        System matrix, m = (2 + L) N.
    G : ndarray (m, N)
        Input matrix (Me^-1 in the velocity rows).

    References
    ----------
    Thesis 6.4.3 and 2.3.1.3, equations 6.24 and 2.9-2.11 (zeta_l' = -lam_l zeta_l + q').
    """
    n = Me.shape[0]
    n_lags = E.shape[0]
    m = (2 + n_lags) * n
    Mi = np.linalg.inv(Me)
    F = np.zeros((m, m))
    F[:n, n:2 * n] = np.eye(n)
    F[n:2 * n, :n] = -Mi @ Ke
    F[n:2 * n, n:2 * n] = -Mi @ Ce
    for lg in range(n_lags):
        cols = slice((2 + lg) * n, (3 + lg) * n)
        F[n:2 * n, cols] = Mi @ E[lg]
        F[cols, n:2 * n] = np.eye(n)
        F[cols, cols] = -lam[lg] * np.eye(n)
    G = np.zeros((m, n))
    G[n:2 * n] = Mi
    return F, G


def diagonalise(system, dt: float, beta: float = 0.25, gamma: float = 0.5, check_steps: int = 64) -> ModalDiagonal:
    """Diagonalise the Newmark recursion of a modal system with its lag states.

    Parameters
    ----------
    system : ModalSystem
        Me, Ce, Ke [per unit modal mass], E [1/s^2] and lam [1/s]
        (:func:`~crosswind_cli.bridge.buffeting.modal_system`).
    dt : float
        Time step [s].
    beta, gamma : float
        Newmark parameters; only average acceleration (1/4, 1/2) is the trapezoidal rule.
    check_steps : int
        Steps of the self-check against the dense recursion in y (0: none).

    Returns
    -------
    ModalDiagonal
        Step factors, eigenvectors, projected input and outputs, and the checks: cond(V),
        the componentwise condition of q and q', the residual of A V = V mu and the
        self-check's error.

    Raises
    ------
    ValueError
        If (beta, gamma) is not (1/4, 1/2) or dt is not positive.
    numpy.linalg.LinAlgError
        If the eigenvalues do not come in conjugate pairs.

    References
    ----------
    Thesis 6.7; Newmark (1959).
    """
    import scipy.linalg

    if beta != 0.25 or gamma != 0.5:
        raise ValueError("the diagonal step is Newmark's average acceleration only (beta = 1/4, gamma = 1/2)")
    if not dt > 0:
        raise ValueError("dt must be positive")
    Me, Ce, Ke = (np.asarray(a, dtype=float) for a in (system.Me, system.Ce, system.Ke))
    n = Me.shape[0]
    E = np.asarray(system.E, dtype=float).reshape(-1, n, n)
    lam = np.asarray(system.lam, dtype=float).reshape(-1)
    F, G = first_order_matrices(Me, Ce, Ke, E, lam)
    m = F.shape[0]
    h = 0.5 * dt
    s, vec = scipy.linalg.eig(F)
    real = np.flatnonzero(s.imag == 0.0)
    upper = np.flatnonzero(s.imag > 0.0)
    if len(real) + 2 * len(upper) != m:
        raise np.linalg.LinAlgError("eigenvalues of a real matrix not in conjugate pairs")
    nr, npair = len(real), len(upper)
    V = np.concatenate([vec[:, real].real, 2.0 * vec[:, upper].real, -2.0 * vec[:, upper].imag], axis=1)
    V_inv = np.linalg.inv(V)
    mu_r = ((1.0 + h * s[real]) / (1.0 - h * s[real])).real
    mu_p = (1.0 + h * s[upper]) / (1.0 - h * s[upper])
    lhs = np.eye(m) - h * F
    A = np.linalg.solve(lhs, np.eye(m) + h * F)
    B = V_inv @ np.linalg.solve(lhs, h * G)
    VL = np.empty_like(V)  # V mu
    VL[:, :nr] = V[:, :nr] * mu_r
    re, im = V[:, nr:nr + npair], V[:, nr + npair:]
    VL[:, nr:nr + npair] = re * mu_p.real + im * mu_p.imag
    VL[:, nr + npair:] = im * mu_p.real - re * mu_p.imag
    residual = float(np.linalg.norm(A @ V - VL) / (np.linalg.norm(A) * np.linalg.norm(V)))
    row_sums = np.abs(V_inv).sum(axis=1)
    kappa = float(np.max(np.abs(V[:2 * n]) @ row_sums))
    mu = np.ascontiguousarray(np.concatenate([mu_r, mu_p.real, mu_p.imag]))
    check = _self_check(A, np.linalg.solve(lhs, h * G), V, V_inv, B, mu, nr, n, check_steps, seed=0)
    return ModalDiagonal(dt=float(dt), n_modes=n, n_lags=E.shape[0], n_real=nr, n_pairs=npair,
                         s=np.concatenate([s[real], s[upper]]), mu=mu, V=V, V_inv=V_inv,
                         B=np.ascontiguousarray(B), c_q=np.ascontiguousarray(V[:n]),
                         c_v=np.ascontiguousarray(V[n:2 * n]),
                         condition=float(np.linalg.norm(V, 1) * np.linalg.norm(V_inv, 1)),
                         output_condition=kappa, residual=residual, check_error=check)


def _self_check(A, By, V, V_inv, B, mu, n_real, n, n_steps, seed):
    """max |(q, q') diagonal - (q, q') dense| / max |(q, q') dense| over n_steps of the two
    recursions from a random state under random loads."""
    if n_steps <= 0:
        return 0.0
    rng = np.random.default_rng(seed)
    m = A.shape[0]
    f = rng.standard_normal((n_steps + 1, B.shape[1]))
    y = rng.standard_normal(m)
    z = V_inv @ y
    z1 = np.empty(m)
    worst = 0.0
    scale = 0.0
    for k in range(n_steps):
        y = A @ y + By @ (f[k] + f[k + 1])
        propagate(mu, n_real, z, B @ (f[k] + f[k + 1]), z1)
        z, z1 = z1, z
        yd = V[:2 * n] @ z
        worst = max(worst, float(np.max(np.abs(yd - y[:2 * n]))))
        scale = max(scale, float(np.max(np.abs(y[:2 * n]))))
    return worst / scale


def consistent_force(system, q0, v0, a0) -> np.ndarray:
    """The modal force that the dense kernel's start (q0, v0, a0, zero lag states) stands for.

    The dense step carries the acceleration, the trapezoidal recursion the force:
    f_0 = Me a0 + Ce v0 + Ke q0, so that both start alike even when a0 is not the equation
    of motion under the first load sample.

    Parameters
    ----------
    system : ModalSystem
        The modal matrices.
    q0, v0, a0 : ndarray (N,)
        Initial modal displacements, velocities and accelerations.

    Returns
    -------
    ndarray (N,)
        f_0 [per unit modal mass].
    """
    return system.Me @ np.asarray(a0, float) + system.Ce @ np.asarray(v0, float) + system.Ke @ np.asarray(q0, float)


@njit(cache=True, nogil=True, error_model="numpy")
def propagate(mu, n_real, z, u, out):
    """out = mu z + u on the coordinates (the real ones, then the pairs' real and imaginary
    parts).

    Parameters
    ----------
    mu : ndarray (m,)
        Step factors (:attr:`ModalDiagonal.mu`) [-].
    n_real : int
        Real eigenvalues.
    z : ndarray (m,)
        Coordinates at t_n.
    u : ndarray (m,)
        Input added, V^-1 B (f_n + f_n+1).
    out : ndarray (m,)
        Receives the coordinates at t_n+1 (not ``z`` itself).

    References
    ----------
    Thesis 6.7; Newmark (1959).
    """
    m = z.shape[0]
    npair = (m - n_real) // 2
    for k in range(n_real):
        out[k] = mu[k] * z[k] + u[k]
    for j in range(npair):
        i = n_real + j
        a = z[i]
        b = z[i + npair]
        out[i] = mu[i] * a - mu[i + npair] * b + u[i]
        out[i + npair] = mu[i + npair] * a + mu[i] * b + u[i + npair]


@njit(cache=True, nogil=True, error_model="numpy")
def _history(mu, n_real, g, z_first, Z):
    """Z[0] = z_first, Z[s] = mu Z[s-1] + g[s-1] + g[s]: one chunk of the recursion."""
    n_steps = g.shape[0]
    m = z_first.shape[0]
    u = np.empty(m)
    for i in range(m):
        Z[0, i] = z_first[i]
    for s in range(1, n_steps):
        for i in range(m):
            u[i] = g[s - 1, i] + g[s, i]
        propagate(mu, n_real, Z[s - 1], u, Z[s])


def integrate_loads(diag: ModalDiagonal, system, f, q0, v0, a0, chunk: int = 4096):
    """The bridge alone under a modal load history, by the diagonal recursion.

    The step of :func:`~crosswind_cli.bridge.newmark.newmark_kernel` with the lag states
    (from q0, v0, a0 and zero lag states): O(m) per step in the loop, the loads and the
    outputs transformed chunk-wise by matrix products.

    Parameters
    ----------
    diag : ModalDiagonal
        :func:`diagonalise` of ``system`` at the load's time step.
    system : ModalSystem
        The modal matrices (the start's force, :func:`consistent_force`).
    f : ndarray (n_steps, N)
        Modal forces at t_s = s dt [per unit modal mass].
    q0, v0, a0 : ndarray (N,)
        Initial modal displacements, velocities and accelerations.
    chunk : int
        Steps per chunk of the matrix products (memory: chunk x m doubles).

    Returns
    -------
    q, v : ndarray (n_steps, N)
        Modal displacements and velocities.

    References
    ----------
    Thesis 6.7; Newmark (1959).
    """
    f = np.ascontiguousarray(np.asarray(f, dtype=float))
    n_steps, n = f.shape
    q = np.empty((n_steps, n))
    v = np.empty((n_steps, n))
    z_last = diag.state(q0, v0)
    g_last = None
    s0 = 0
    while s0 < n_steps:
        s1 = min(n_steps, s0 + chunk)
        g = np.ascontiguousarray(f[s0:s1] @ diag.B.T)
        if s0 == 0:
            g[0] = diag.B @ consistent_force(system, q0, v0, a0)  # the start's force stands for f_0
            z_first = z_last
        else:
            z_first = np.empty_like(z_last)
            propagate(diag.mu, diag.n_real, z_last, g_last + g[0], z_first)
        Z = np.empty((s1 - s0, diag.dim))
        _history(diag.mu, diag.n_real, g, z_first, Z)
        q[s0:s1] = Z @ diag.c_q.T
        v[s0:s1] = Z @ diag.c_v.T
        z_last = Z[-1].copy()
        g_last = g[-1].copy()
        s0 = s1
    return q, v


# ---------------------------------------------------------------- a crossing's arrays (Python)


class BridgeStepTables(NamedTuple):
    """Read-only arrays of the diagonal bridge step in a crossing (module docstring).

    Attributes
    ----------
    mu : ndarray (m,)
        Step factors (:attr:`ModalDiagonal.mu`).
    n_real : int
        Real eigenvalues.
    c_q : ndarray (N, m)
        Modal displacements from z.
    c_abs : ndarray (m,)
        max_r |c_q[r, k]| (the convergence test's upper bound).
    rows_q, rows_v : ndarray (n_deck * 4, m)
        Deck nodal displacements uy, uz [m], rx, ry [rad] and their rates from z (Phi V),
        row node * 4 + component.
    node_in : ndarray (n_deck * 4, m)
        z's input per unit nodal force [N] or moment [N m] (V^-1 B Phi^T).
    psi : ndarray (n_deck * 4, N)
        Modal displacements within the same step per unit nodal load (K_eff^-1 Phi^T).
    flex : ndarray (n_deck * 4, (2 b + 1) * 4)
        Nodal displacements within the same step per unit nodal load (Phi K_eff^-1 Phi^T):
        row k * 4 + c' (the load's node and component), column d * 4 + c (component c of
        node k + d - b).
    phi : ndarray (n_deck, 4, N)
        Deck shapes uy, uz [m], rx, ry [rad] per unit modal coordinate.
    deck_x : ndarray (n_deck,)
        Deck nodes' positions from the first [m], increasing.
    pts_phi : ndarray (n_pts, N)
        Shapes of the points recorded every step (e.g. midspan uy, uz, rx).
    pts_rows : ndarray (n_pts, m)
        Their rows of Phi V.
    wind : ndarray (n_t, m)
        V^-1 B f_wind(t_k) at the wind samples.
    nodal_wind : ndarray (n_deck, 3, n_t)
        Nodal wind loads: Y force [N], Z force [N], moment about X [N m].
    consts : ndarray (4,)
        dt [s], first wind sample's time [s], the samples' spacing [s], 2 / dt [1/s]
        (``T_*``).
    """

    mu: np.ndarray
    n_real: int
    c_q: np.ndarray
    c_abs: np.ndarray
    rows_q: np.ndarray
    rows_v: np.ndarray
    node_in: np.ndarray
    psi: np.ndarray
    flex: np.ndarray
    phi: np.ndarray
    deck_x: np.ndarray
    pts_phi: np.ndarray
    pts_rows: np.ndarray
    wind: np.ndarray
    nodal_wind: np.ndarray
    consts: np.ndarray


class BridgeStepState(NamedTuple):
    """Mutable arrays of the diagonal bridge step in a crossing (one set per run).

    Attributes
    ----------
    z : ndarray (m,)
        Coordinates at t_n.
    u : ndarray (m,)
        V^-1 B f_n: the last step's total load, the trapezoid's first half.
    p : ndarray (m,)
        The prediction at t_n+1 without the tyre loads of t_n+1.
    e0, e1 : ndarray (m,)
        V^-1 B of the deck's wind loads (with the influence factors) at the two wind samples
        around t_n+1.
    w : ndarray (m,)
        Scratch (the tyre loads' input).
    z_ref : ndarray (m,)
        A state whose modal displacements ``q_ref`` (N,) are known exactly.
    q_ref : ndarray (N,)
        Those displacements.
    ints : ndarray (8,) of int64
        Wind sample loaded, window [lo, hi), r*, columns of ``wrows``, influence range,
        scratch (``I_*``).
    counts : ndarray (4,) of int64
        Exact evaluations of the convergence test, window rebuilds, wind-sample loads and
        influence-factor changes (``K_*``).
    scal : ndarray (2,)
        Weight of the second wind sample at t_n+1; scratch.
    fac : ndarray (n_deck * 3,)
        Factor R - 1 on each node's Y, Z and X-moment wind loads.
    wrows : ndarray (m * n_cols,)
        The window's and the points' rows of Phi V and the row r* of c_q, k-major.
    y : ndarray (n_cols,)
        Those rows times p.
    wdisp, wvel : ndarray (max_window * 4,)
        The window's nodal displacements and rates at t_n.
    wbuf : ndarray (max_window * 4,)
        Scratch.
    load_node : ndarray (2, MAX_LOAD_NODES) of int64
        The deck nodes loaded in the slots GUESS and NEW.
    load_val : ndarray (2, MAX_LOAD_NODES, 4)
        Their nodal loads uy, uz [N], rx, ry [N m] (the point loads' work-equivalent).
    load_n : ndarray (2,) of int64
        Nodes per slot.
    t : ndarray (2, N)
        The slots' modal displacements (psi times the nodal loads).
    """

    z: np.ndarray
    u: np.ndarray
    p: np.ndarray
    e0: np.ndarray
    e1: np.ndarray
    w: np.ndarray
    z_ref: np.ndarray
    q_ref: np.ndarray
    ints: np.ndarray
    counts: np.ndarray
    scal: np.ndarray
    fac: np.ndarray
    wrows: np.ndarray
    y: np.ndarray
    wdisp: np.ndarray
    wvel: np.ndarray
    wbuf: np.ndarray
    load_node: np.ndarray
    load_val: np.ndarray
    load_n: np.ndarray
    t: np.ndarray


def window_band(deck_x, width: float) -> int:
    """Half-width b in nodes of the flexibility table that covers every deck window.

    Parameters
    ----------
    deck_x : ndarray (n_deck,)
        Deck nodes' positions [m], increasing.
    width : float
        Longest span of a window along the deck [m] (2 reach + speed dt in a crossing).

    Returns
    -------
    int
        The most nodes in any interval of that length, plus the window's two outer nodes.
    """
    x = np.asarray(deck_x, dtype=float)
    ends = np.searchsorted(x, x + width, side="right")
    return int(min(len(x) - 1, np.max(ends - np.arange(len(x))) + 2))


def bridge_step_tables(diag: ModalDiagonal, phi, deck_x, lu, piv, f_wind=None, wind_t0: float = 0.0,
                       wind_dt: float = 1.0, nodal_wind=None, pts_phi=None, band: int = 8,
                       max_condition: float = DEFAULT_MAX_CONDITION,
                       max_check_error: float = DEFAULT_MAX_CHECK_ERROR) -> BridgeStepTables | None:
    """The tables of the diagonal bridge step in a crossing, or None when ill-conditioned.

    Parameters
    ----------
    diag : ModalDiagonal
        :func:`diagonalise` of the modal system.
    phi : ndarray (n_deck, 4, N)
        Deck shapes uy, uz [m], rx, ry [rad] per unit modal coordinate.
    deck_x : ndarray (n_deck,)
        Deck nodes' positions from the first [m].
    lu, piv : ndarray
        LU factors of the effective stiffness (:meth:`ModalSystem.effective_stiffness_lu`).
    f_wind : ndarray (n_t, N), optional
        Modal wind loads at the wind samples (none by default).
    wind_t0, wind_dt : float
        First wind sample's time and the samples' spacing [s].
    nodal_wind : ndarray (n_deck, 3, n_t), optional
        Nodal wind loads for the influence factors (none by default).
    pts_phi : ndarray (n_pts, N), optional
        Shapes of the points recorded every step (the midspan's uy, uz, rx).
    band : int
        Half-width of the flexibility table in nodes (:func:`window_band`).
    max_condition : float
        Largest componentwise condition of q, q' from z accepted
        (:attr:`ModalDiagonal.output_condition`) [-].
    max_check_error : float
        Largest self-check error accepted (:attr:`ModalDiagonal.check_error`) [-].

    Returns
    -------
    BridgeStepTables or None
        None, with a RuntimeWarning naming the numbers, when the decomposition is
        ill-conditioned (the caller keeps the dense step).

    References
    ----------
    Thesis 6.6.1-6.6.2 (equations 6.28-6.34) and 6.7.
    """
    import scipy.linalg

    if not (diag.output_condition <= max_condition and diag.check_error <= max_check_error):
        warnings.warn(f"bridge: the eigen-decomposition of the Newmark step is ill-conditioned (componentwise "
                      f"condition {diag.output_condition:.3g}, limit {max_condition:.3g}; self-check error "
                      f"{diag.check_error:.3g}, limit {max_check_error:.3g}; cond(V) = {diag.condition:.3g}); "
                      "the dense step is used", RuntimeWarning, stacklevel=2)
        return None
    phi = np.ascontiguousarray(np.asarray(phi, dtype=float))
    n_deck, _, n = phi.shape
    flat = phi.reshape(n_deck * N_COMP, n)
    psi = np.ascontiguousarray(scipy.linalg.lu_solve((lu, piv), flat.T).T)
    band = int(min(max(band, 0), n_deck - 1))
    flex = np.zeros((n_deck, N_COMP, 2 * band + 1, N_COMP))  # [load node k, c', d, c]
    shapes = flat.reshape(n_deck, N_COMP, n)
    resp = psi.reshape(n_deck, N_COMP, n)
    for d in range(-band, band + 1):  # displacements of node k + d
        lo, hi = max(0, -d), min(n_deck, n_deck - d)
        if hi > lo:
            flex[lo:hi, :, d + band, :] = np.einsum("kar,kcr->kac", resp[lo:hi], shapes[lo + d:hi + d])
    if pts_phi is None:
        pts_phi = np.zeros((0, n))
    pts_phi = np.ascontiguousarray(np.asarray(pts_phi, dtype=float).reshape(-1, n))
    if f_wind is None:
        f_wind = np.zeros((1, n))
    wind = np.ascontiguousarray(np.asarray(f_wind, dtype=float) @ diag.B.T)
    if nodal_wind is None:
        nodal_wind = np.zeros((n_deck, 3, wind.shape[0]))
    return BridgeStepTables(
        mu=diag.mu, n_real=int(diag.n_real), c_q=diag.c_q,
        c_abs=np.ascontiguousarray(np.max(np.abs(diag.c_q), axis=0)),
        rows_q=np.ascontiguousarray(flat @ diag.c_q), rows_v=np.ascontiguousarray(flat @ diag.c_v),
        node_in=np.ascontiguousarray(flat @ diag.B.T), psi=psi,
        flex=np.ascontiguousarray(flex.reshape(n_deck * N_COMP, (2 * band + 1) * N_COMP)), phi=phi,
        deck_x=np.ascontiguousarray(np.asarray(deck_x, dtype=float)), pts_phi=pts_phi,
        pts_rows=np.ascontiguousarray(pts_phi @ diag.c_q), wind=wind,
        nodal_wind=np.ascontiguousarray(np.asarray(nodal_wind, dtype=float)),
        consts=np.array([diag.dt, float(wind_t0), float(wind_dt), 2.0 / diag.dt]))


def bridge_step_state(tables: BridgeStepTables, diag: ModalDiagonal, system, q0, v0, a0,
                      max_window: int | None = None) -> BridgeStepState:
    """The state of the diagonal bridge step at t = 0: the dense kernel's q0, v0, a0 and zero
    lag states.

    Parameters
    ----------
    tables : BridgeStepTables
        :func:`bridge_step_tables`.
    diag : ModalDiagonal
        The decomposition of the tables.
    system : ModalSystem
        The modal matrices (the start's force, :func:`consistent_force`).
    q0, v0, a0 : ndarray (N,)
        Initial modal displacements, velocities and accelerations.
    max_window : int, optional
        Most deck nodes in a window (all by default; ``window_band(...) + 1`` suffices).

    Returns
    -------
    BridgeStepState
        Fresh arrays; the window and the wind samples load at the first step.
    """
    n_deck = tables.deck_x.shape[0]
    n, m = tables.c_q.shape
    if max_window is None:
        max_window = n_deck
    n_cols = N_COMP * max_window + tables.pts_rows.shape[0] + 1
    q0 = np.asarray(q0, dtype=float)
    ints = np.zeros(8, dtype=np.int64)
    ints[I_CELL] = -1
    ints[I_WIN_LO] = -1
    ints[I_WIN_HI] = -1
    ints[I_RSTAR] = int(np.argmax(np.abs(q0)))
    z = diag.state(q0, v0)
    return BridgeStepState(
        z=z, u=diag.B @ consistent_force(system, q0, v0, a0), p=np.zeros(m), e0=np.zeros(m), e1=np.zeros(m),
        w=np.zeros(m), z_ref=z.copy(), q_ref=q0.copy(), ints=ints, counts=np.zeros(4, dtype=np.int64),
        scal=np.zeros(2), fac=np.zeros(n_deck * 3), wrows=np.zeros(m * n_cols), y=np.zeros(n_cols),
        wdisp=np.zeros(N_COMP * max_window), wvel=np.zeros(N_COMP * max_window),
        wbuf=np.zeros(N_COMP * max_window), load_node=np.zeros((2, MAX_LOAD_NODES), dtype=np.int64),
        load_val=np.zeros((2, MAX_LOAD_NODES, N_COMP)), load_n=np.zeros(2, dtype=np.int64), t=np.zeros((2, n)))


# ---------------------------------------------------------------- per step (Numba, plain arrays)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _cell(f, n):
    """Cell (i, i1) and weight of the fractional index f on n samples, clamped: the same as
    ``vehicle.kernel.grid_cell`` (which the bridge layer may not import)."""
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


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _search(x, v, right):
    """np.searchsorted(x, v, side='right' if right else 'left') on increasing x, by bisection
    (a call numba may not prune the reference counts around, see :func:`predict`)."""
    lo = 0
    hi = x.shape[0]
    while lo < hi:
        mid = (lo + hi) // 2
        if x[mid] < v or (right and x[mid] == v):
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _dot_row(A, i, x):
    """sum_k A[i, k] x[k], four partial sums."""
    m = x.shape[0]
    s0 = 0.0
    s1 = 0.0
    s2 = 0.0
    s3 = 0.0
    k = 0
    while k + 4 <= m:
        s0 += A[i, k] * x[k]
        s1 += A[i, k + 1] * x[k + 1]
        s2 += A[i, k + 2] * x[k + 2]
        s3 += A[i, k + 3] * x[k + 3]
        k += 4
    while k < m:
        s0 += A[i, k] * x[k]
        k += 1
    return (s0 + s2) + (s1 + s3)


@njit(cache=True, nogil=True, error_model="numpy")
def deck_loads_at(t1, xc, r_seg, seg_len, j_min, influence_on, deck_x, wind, nodal_wind, node_in, consts,
                  fac, e0, e1, ints, counts, scal):
    """The deck's wind loads at t_n+1 for :func:`predict`: static plus buffeting, with the
    vehicle's influence factors on the segments around it.

    The loads are linear between wind samples, so their projection is kept at the two samples
    around t_n+1 (reloaded when t_n+1 passes one) and corrected only where a node's factor
    changes. The factors are those of ``coupling.kernel.influence_modal_forces``: node at x in
    segment j = round((x - xc) / seg_len) - j_min, (R_j - 1) times its loads.

    Parameters
    ----------
    t1 : float
        Time t_n+1 [s].
    xc : float
        The vehicle's centre along the deck [m].
    r_seg : ndarray (3, n_seg)
        Influence factors R of the drag, lift and moment per segment [-].
    seg_len : float
        Segment length [m].
    j_min : int
        Number of the first segment.
    influence_on : float
        > 0 to apply the factors.
    deck_x, wind, nodal_wind, node_in, consts : ndarray
        :class:`BridgeStepTables` members.
    fac, e0, e1, ints, counts, scal : ndarray
        :class:`BridgeStepState` members, updated.

    References
    ----------
    Thesis 6.4.1-6.4.2, equations 6.14-6.23.
    """
    n_t = wind.shape[0]
    m = wind.shape[1]
    k, k1, wt = _cell((t1 - consts[T_WIND_T0]) / consts[T_WIND_DT], n_t)
    reload = k != ints[I_CELL]
    old_lo = ints[I_INF_LO]
    old_hi = ints[I_INF_HI]
    lo = 0
    hi = 0
    if influence_on > 0.0:
        n_seg = r_seg.shape[1]
        reach = (n_seg // 2 + 0.5) * seg_len
        lo = _search(deck_x, xc - reach, False)
        hi = _search(deck_x, xc + reach, True)
    a = lo
    b = hi
    if old_hi > old_lo:
        a = min(lo, old_lo) if hi > lo else old_lo
        b = max(hi, old_hi) if hi > lo else old_hi
    for node in range(a, b):
        j = -1
        if lo <= node < hi:
            j = int(np.rint((deck_x[node] - xc) / seg_len)) - j_min
            if j >= r_seg.shape[1]:
                j = -1
        for c in range(3):
            new = r_seg[c, j] - 1.0 if j >= 0 else 0.0
            old = fac[node * 3 + c]
            if new != old:
                fac[node * 3 + c] = new
                counts[K_FACTOR] += 1
                if not reload:
                    row = node * N_COMP + c
                    d0 = nodal_wind[node, c, k] * (new - old)
                    d1 = nodal_wind[node, c, k1] * (new - old)
                    if d0 != 0.0:
                        for i in range(m):
                            e0[i] += d0 * node_in[row, i]
                    if d1 != 0.0:
                        for i in range(m):
                            e1[i] += d1 * node_in[row, i]
    ints[I_INF_LO] = lo
    ints[I_INF_HI] = hi
    if reload:  # both samples afresh: the table's rows and the factors' corrections
        for i in range(m):
            e0[i] = wind[k, i]
            e1[i] = wind[k1, i]
        for node in range(lo, hi):
            for c in range(3):
                f = fac[node * 3 + c]
                if f != 0.0:
                    row = node * N_COMP + c
                    l0 = nodal_wind[node, c, k] * f
                    l1 = nodal_wind[node, c, k1] * f
                    if l0 != 0.0:
                        for i in range(m):
                            e0[i] += l0 * node_in[row, i]
                    if l1 != 0.0:
                        for i in range(m):
                            e1[i] += l1 * node_in[row, i]
        ints[I_CELL] = k
        counts[K_SAMPLE] += 1
    scal[S_WT] = wt
    # every array's last use outside the branches, so that its reference counts prune (predict)
    scal[S_SCRATCH] = (e0[0] + e1[0] + node_in[0, 0] + nodal_wind[0, 0, 0] + wind[0, 0] + fac[0] + r_seg[0, 0]
                       + deck_x[0] + consts[0] + counts[0] + ints[0])


@njit(cache=True, nogil=True, error_model="numpy")
def rebuild_window(lo, hi, rows_q, rows_v, pts_rows, c_q, z, wrows, wdisp, wvel, ints, counts):
    """Make the deck nodes [lo, hi) the window: its rows of Phi V (k-major) with the recorded
    points' and r*'s, and its nodal values at t_n from z. Called before :func:`predict` when
    the window changes (``lo != ints[I_WIN_LO] or hi != ints[I_WIN_HI]``; every few hundred
    steps in a crossing).

    Parameters
    ----------
    lo, hi : int
        The window: deck nodes lo .. hi - 1 (hi = lo for none).
    rows_q, rows_v, pts_rows, c_q : ndarray
        :class:`BridgeStepTables` members.
    z, wrows, wdisp, wvel, ints, counts : ndarray
        :class:`BridgeStepState` members (z at t_n).

    Raises
    ------
    ValueError
        If the window has more nodes than the state's ``max_window``.
    """
    if N_COMP * (hi - lo) > wdisp.shape[0]:
        raise ValueError("modal_state.rebuild_window: the window has more nodes than the state's max_window")
    m = z.shape[0]
    n_pts = pts_rows.shape[0]
    nw = hi - lo
    n_cols = N_COMP * nw + n_pts + 1
    for i in range(N_COMP * nw):
        row = lo * N_COMP + i
        wdisp[i] = _dot_row(rows_q, row, z)
        wvel[i] = _dot_row(rows_v, row, z)
        for k in range(m):
            wrows[k * n_cols + i] = rows_q[row, k]
    for j in range(n_pts):
        for k in range(m):
            wrows[k * n_cols + N_COMP * nw + j] = pts_rows[j, k]
    r = ints[I_RSTAR]
    for k in range(m):
        wrows[k * n_cols + n_cols - 1] = c_q[r, k]
    ints[I_WIN_LO] = lo
    ints[I_WIN_HI] = hi
    ints[I_NCOLS] = n_cols
    counts[K_WINDOW] += 1


@njit(cache=True, nogil=True, error_model="numpy")
def predict(mu, n_real, z, u, e0, e1, scal, p, wrows, y, ints):
    """The prediction at t_n+1 without the tyre loads of t_n+1, and what the step reads of it.

    p = mu z + V^-1 B (f_n + f_wind(t_n+1)); then, on p, the window's nodal displacements,
    the recorded points and the convergence test's row r* (O(m) each), in the window of
    :func:`rebuild_window`.

    Parameters
    ----------
    mu, n_real : ndarray, int
        :class:`BridgeStepTables` members.
    z, u, e0, e1, scal, p, wrows, y, ints : ndarray
        :class:`BridgeStepState` members (after :func:`deck_loads_at` for t_n+1); p and y
        are set.

    Notes
    -----
    The per-step functions call nothing that is not inlined and raise nothing, so that numba's
    reference counts of their array arguments prune away (see ``vehicle.kernel``): two
    atomic operations per array and call otherwise.

    References
    ----------
    Thesis 6.7, steps 1-2; Newmark (1959).
    """
    m = z.shape[0]
    wt = scal[S_WT]
    w0 = 1.0 - wt
    npair = (m - n_real) // 2
    for k in range(n_real):
        p[k] = mu[k] * z[k] + (u[k] + (w0 * e0[k] + wt * e1[k]))
    for j in range(npair):
        i = n_real + j
        i2 = i + npair
        a = z[i]
        b = z[i2]
        p[i] = mu[i] * a - mu[i2] * b + (u[i] + (w0 * e0[i] + wt * e1[i]))
        p[i2] = mu[i2] * a + mu[i] * b + (u[i2] + (w0 * e0[i2] + wt * e1[i2]))
    n_cols = ints[I_NCOLS]
    for i in range(n_cols):
        y[i] = 0.0
    k = 0
    while k + 4 <= m:
        p0 = p[k]
        p1 = p[k + 1]
        p2 = p[k + 2]
        p3 = p[k + 3]
        b0 = k * n_cols
        b1 = b0 + n_cols
        b2 = b1 + n_cols
        b3 = b2 + n_cols
        for i in range(n_cols):
            y[i] += (wrows[b0 + i] * p0 + wrows[b1 + i] * p1) + (wrows[b2 + i] * p2 + wrows[b3 + i] * p3)
        k += 4
    while k < m:
        pk = p[k]
        b0 = k * n_cols
        for i in range(n_cols):
            y[i] += wrows[b0 + i] * pk
        k += 1


@njit(cache=True, nogil=True, error_model="numpy")
def window_start(wdisp, wvel, ints, win0):
    """The window's nodal values at t_n into ``win0``.

    Parameters
    ----------
    wdisp, wvel, ints : ndarray
        :class:`BridgeStepState` members (after :func:`predict`).
    win0 : ndarray (at least hi - lo, 8)
        Receives, in its first hi - lo rows, uy, uz [m], rx, ry [rad] and their rates
        (columns ``deck_surface.W_*``).
    """
    for j in range(ints[I_WIN_HI] - ints[I_WIN_LO]):
        for c in range(N_COMP):
            win0[j, c] = wdisp[j * N_COMP + c]
            win0[j, N_COMP + c] = wvel[j * N_COMP + c]


@njit(cache=True, nogil=True, error_model="numpy")
def point_loads(slot, xd, yd, fy, fz, n_loads, dz, deck_x, psi, load_node, load_val, load_n, t):
    """Point loads on the road surface as nodal loads of the slot, and their modal
    displacements within the step.

    A load (lateral fy and vertical fz at xd along the deck and yd across it, on the surface
    dz above the axis) acts through its element's shape functions, linear for uy and rx,
    Hermite cubic for uz and -ry (6.30, 6.31), a rotation rx moving the point by
    (-dz rx, yd rx); a zero load or one off the deck is skipped (as
    ``coupling.kernel.tyre_modal_forces``). Then t = K_eff^-1 Phi^T F (O(N) per loaded node
    and component).

    Parameters
    ----------
    slot : int
        GUESS or NEW (overwritten).
    xd, yd, fy, fz : ndarray (n_loads,)
        Positions along [m] and across [m] the deck, lateral and vertical forces [N].
    n_loads : int
        Loads used (at most MAX_LOAD_NODES / 2; not checked here, see :meth:`CrossingBridge.point_loads`).
    dz : float
        Height of the road surface above the deck's axis [m].
    deck_x, psi : ndarray
        :class:`BridgeStepTables` members.
    load_node, load_val, load_n, t : ndarray
        :class:`BridgeStepState` members.

    References
    ----------
    Thesis 6.6.1-6.6.2, equations 6.28 and 6.30-6.31.
    """
    n_deck = deck_x.shape[0]
    length = deck_x[n_deck - 1]
    nn = 0
    for i in range(n_loads):
        if fy[i] == 0.0 and fz[i] == 0.0:
            continue
        if xd[i] < 0.0 or xd[i] > length:
            continue
        k = _search(deck_x, xd[i], False) - 1
        if k < 0:
            k = 0
        elif k > n_deck - 2:
            k = n_deck - 2
        le = deck_x[k + 1] - deck_x[k]
        xi = (xd[i] - deck_x[k]) / le
        h1, h2, h3, h4 = hermite_cubic(xi, le)
        rot = fz[i] * yd[i] - fy[i] * dz
        for side in range(2):
            node = k + side
            j = 0
            while j < nn and load_node[slot, j] != node:
                j += 1
            if j == nn:  # (n_loads <= MAX_LOAD_NODES / 2: room for both nodes of every load)
                load_node[slot, j] = node
                for c in range(N_COMP):
                    load_val[slot, j, c] = 0.0
                nn += 1
            lin = 1.0 - xi if side == 0 else xi
            hz = h1 if side == 0 else h3
            hr = h2 if side == 0 else h4
            load_val[slot, j, C_UY] += fy[i] * lin
            load_val[slot, j, C_UZ] += fz[i] * hz
            load_val[slot, j, C_RY] -= fz[i] * hr
            load_val[slot, j, C_RX] += rot * lin
    load_n[slot] = nn
    n = t.shape[1]
    for r in range(n):
        t[slot, r] = 0.0
    for j in range(nn):
        base = load_node[slot, j] * N_COMP
        for c in range(N_COMP):
            val = load_val[slot, j, c]
            if val != 0.0:
                for r in range(n):
                    t[slot, r] += val * psi[base + c, r]


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _window_disp(slot, flex, phi, psi, y, load_node, load_val, load_n, ints, out):
    """out = the window's nodal displacements at t_n+1 under the slot's loads: the prediction
    plus each nodal load's row of the flexibility table (through the modal displacements
    where the table does not reach)."""
    lo = ints[I_WIN_LO]
    nw = ints[I_WIN_HI] - lo
    band = (flex.shape[1] // N_COMP - 1) // 2
    n = psi.shape[1]
    for i in range(N_COMP * nw):
        out[i] = y[i]
    for e in range(load_n[slot]):
        node = load_node[slot, e]
        j0 = max(lo, node - band)
        j1 = min(lo + nw, node + band + 1)
        base = (j0 - node + band) * N_COMP
        o = (j0 - lo) * N_COMP
        for cl in range(N_COMP):
            val = load_val[slot, e, cl]
            if val == 0.0:
                continue
            idx = node * N_COMP + cl
            for i in range((j1 - j0) * N_COMP):
                out[o + i] += flex[idx, base + i] * val
            if j0 > lo or j1 < lo + nw:  # nodes the table does not reach
                for j in range(nw):
                    nd = lo + j
                    if nd < j0 or nd >= j1:
                        for c in range(N_COMP):
                            acc = 0.0
                            for r in range(n):
                                acc += phi[nd, c, r] * psi[idx, r]
                            out[j * N_COMP + c] += val * acc


@njit(cache=True, nogil=True, error_model="numpy")
def window_trial(slot, flex, phi, psi, consts, y, wdisp, wvel, wbuf, load_node, load_val, load_n, ints, win1):
    """The window at t_n+1 under the slot's tyre loads (the deck the vehicle meets in this
    iteration): nodal displacements, and rates by v_n+1 = (2 / dt) (u_n+1 - u_n) - v_n.

    Parameters
    ----------
    slot : int
        GUESS or NEW (after :func:`point_loads`).
    flex, phi, psi, consts : ndarray
        :class:`BridgeStepTables` members.
    y, wdisp, wvel, wbuf, load_node, load_val, load_n, ints : ndarray
        :class:`BridgeStepState` members (after :func:`predict`).
    win1 : ndarray (at least hi - lo, 8)
        Receives, in its first hi - lo rows, uy, uz [m], rx, ry [rad] and their rates
        (columns ``deck_surface.W_*``).

    References
    ----------
    Thesis 6.7, steps 2-3; Newmark (1959).
    """
    c4 = consts[T_C4]
    _window_disp(slot, flex, phi, psi, y, load_node, load_val, load_n, ints, wbuf)
    for j in range(ints[I_WIN_HI] - ints[I_WIN_LO]):
        for c in range(N_COMP):
            i = j * N_COMP + c
            win1[j, c] = wbuf[i]
            win1[j, N_COMP + c] = c4 * (wbuf[i] - wdisp[i]) - wvel[i]


@njit(cache=True, nogil=True, error_model="numpy")
def accept(tol, c_q, c_abs, p, y, z_ref, q_ref, t, wrows, load_node, load_val, load_n, ints, counts):
    """The vehicle-bridge iteration's convergence test, as the dense kernel's: max |q_new -
    q_guess| <= tol max |q_new| on the modal displacements (or nothing moved).

    q_new - q_guess is the slots' difference (the prediction is common to both). max |q_new| is
    at least |q_new[r*]| and lies within max |q_ref + t_new| -+ delta, delta =
    sum_k c_k |p_k - z_ref_k|; it is computed (N m) only when these do not decide, and then
    (q_ref, z_ref) and r* are renewed. When not converged, the new iterate becomes the guess.

    Parameters
    ----------
    tol : float
        Relative tolerance [-].
    c_q, c_abs : ndarray
        :class:`BridgeStepTables` members.
    p, y, z_ref, q_ref, t, wrows, load_node, load_val, load_n, ints, counts : ndarray
        :class:`BridgeStepState` members (after :func:`point_loads` of NEW).

    Returns
    -------
    bool
        True when converged.

    References
    ----------
    Thesis 6.7, step 7 (repeat until convergence).
    """
    n = t.shape[1]
    m = p.shape[0]
    change = 0.0
    for r in range(n):
        change = max(change, abs(t[NEW, r] - t[GUESS, r]))
    rstar = ints[I_RSTAR]
    n_cols = ints[I_NCOLS]
    ok = change == 0.0
    decided = ok
    if not decided and change <= tol * abs(y[n_cols - 1] + t[NEW, rstar]):
        ok = True
        decided = True
    if not decided:
        # |q_new - (q_ref + t_new)| <= delta componentwise
        delta = 0.0
        for k in range(m):
            delta += c_abs[k] * abs(p[k] - z_ref[k])
        mid = 0.0
        for r in range(n):
            mid = max(mid, abs(q_ref[r] + t[NEW, r]))
        if change <= tol * (mid - delta):
            ok = True
            decided = True
        elif change > tol * (mid + delta):
            decided = True
    if not decided:
        counts[K_EXACT] += 1
        scale = 0.0
        best = 0
        for r in range(n):
            s0 = 0.0
            s1 = 0.0
            s2 = 0.0
            s3 = 0.0
            k = 0
            while k + 4 <= m:  # as _dot_row
                s0 += c_q[r, k] * p[k]
                s1 += c_q[r, k + 1] * p[k + 1]
                s2 += c_q[r, k + 2] * p[k + 2]
                s3 += c_q[r, k + 3] * p[k + 3]
                k += 4
            while k < m:
                s0 += c_q[r, k] * p[k]
                k += 1
            qp = (s0 + s2) + (s1 + s3)
            q_ref[r] = qp
            a = abs(qp + t[NEW, r])
            if a > scale:
                scale = a
                best = r
        for k in range(m):
            z_ref[k] = p[k]
        ok = change <= tol * scale
        if best != rstar:
            ints[I_RSTAR] = best
            for k in range(m):
                wrows[k * n_cols + n_cols - 1] = c_q[best, k]
            y[n_cols - 1] = q_ref[best]
    if not ok:
        n_load = load_n[NEW]
        for e in range(n_load):
            load_node[GUESS, e] = load_node[NEW, e]
            for c in range(N_COMP):
                load_val[GUESS, e, c] = load_val[NEW, e, c]
        load_n[GUESS] = n_load
        for r in range(n):
            t[GUESS, r] = t[NEW, r]
    # every array's last use outside the branches, so that its reference counts prune (predict)
    ints[I_SCRATCH] = (np.int64((c_q[0, 0] + c_abs[0] + p[0] + y[0] + z_ref[0] + q_ref[0] + wrows[0] + load_val[0, 0, 0])
                                != 0.0) + load_node[0, 0] + load_n[0] + counts[0])
    return ok


@njit(cache=True, nogil=True, error_model="numpy")
def commit(node_in, flex, phi, psi, pts_phi, consts, p, e0, e1, scal, z, u, w, y, wdisp, wvel, wbuf, load_node,
           load_val, load_n, t, ints, pts_out):
    """Close the step with the NEW slot's tyre loads: z_n+1, the next step's load term, the
    window's nodal values at t_n+1 and the recorded points.

    Parameters
    ----------
    node_in, flex, phi, psi, pts_phi, consts : ndarray
        :class:`BridgeStepTables` members.
    p, e0, e1, scal, z, u, w, y, wdisp, wvel, wbuf, load_node, load_val, load_n, t, ints : ndarray
        :class:`BridgeStepState` members (the iteration converged).
    pts_out : ndarray (n_pts,)
        Receives the points' displacements at t_n+1 (the midspan's uy, uz [m], rx [rad]).

    References
    ----------
    Thesis 6.7, steps 4-6; Newmark (1959).
    """
    m = z.shape[0]
    for k in range(m):
        w[k] = 0.0
    for e in range(load_n[NEW]):
        base = load_node[NEW, e] * N_COMP
        for c in range(N_COMP):
            val = load_val[NEW, e, c]
            if val != 0.0:
                for k in range(m):
                    w[k] += val * node_in[base + c, k]
    wt = scal[S_WT]
    w0 = 1.0 - wt
    for k in range(m):
        z[k] = p[k] + w[k]
        u[k] = (w0 * e0[k] + wt * e1[k]) + w[k]
    lo = ints[I_WIN_LO]
    nw = ints[I_WIN_HI] - lo
    c4 = consts[T_C4]
    _window_disp(NEW, flex, phi, psi, y, load_node, load_val, load_n, ints, wbuf)  # (nothing for nw = 0)
    for i in range(N_COMP * nw):
        wvel[i] = c4 * (wbuf[i] - wdisp[i]) - wvel[i]
        wdisp[i] = wbuf[i]
    n = t.shape[1]
    for j in range(pts_out.shape[0]):
        acc = 0.0
        for r in range(n):
            acc += pts_phi[j, r] * t[NEW, r]
        pts_out[j] = y[N_COMP * nw + j] + acc


# ---------------------------------------------------------------- a Python driver (tests, examples)


class CrossingBridge:
    """The per-step calls of the diagonal bridge step in the order of a crossing's step, from
    Python (tests and examples; a kernel calls the functions directly with the arrays).

    Parameters
    ----------
    tables : BridgeStepTables
        :func:`bridge_step_tables`.
    state : BridgeStepState
        :func:`bridge_step_state`.
    """

    def __init__(self, tables: BridgeStepTables, state: BridgeStepState):
        self.tab = tables
        self.st = state

    def loads(self, t1, xc, r_seg, seg_len, j_min, influence_on):
        """:func:`deck_loads_at`."""
        tb, s = self.tab, self.st
        deck_loads_at(t1, xc, r_seg, seg_len, j_min, influence_on, tb.deck_x, tb.wind, tb.nodal_wind, tb.node_in,
                      tb.consts, s.fac, s.e0, s.e1, s.ints, s.counts, s.scal)

    def predict(self, lo, hi):
        """:func:`rebuild_window` when the window changes, then :func:`predict`."""
        tb, s = self.tab, self.st
        if lo != s.ints[I_WIN_LO] or hi != s.ints[I_WIN_HI]:
            rebuild_window(lo, hi, tb.rows_q, tb.rows_v, tb.pts_rows, tb.c_q, s.z, s.wrows, s.wdisp, s.wvel, s.ints,
                           s.counts)
        predict(tb.mu, tb.n_real, s.z, s.u, s.e0, s.e1, s.scal, s.p, s.wrows, s.y, s.ints)

    def window_start(self, win0):
        """:func:`window_start`."""
        window_start(self.st.wdisp, self.st.wvel, self.st.ints, win0)

    def point_loads(self, slot, xd, yd, fy, fz, dz):
        """:func:`point_loads`."""
        s = self.st
        if 2 * len(xd) > MAX_LOAD_NODES:
            raise ValueError(f"modal_state.point_loads: {len(xd)} loads; at most {MAX_LOAD_NODES // 2}")
        point_loads(slot, np.asarray(xd, float), np.asarray(yd, float), np.asarray(fy, float),
                    np.asarray(fz, float), len(xd), dz, self.tab.deck_x, self.tab.psi, s.load_node, s.load_val,
                    s.load_n, s.t)

    def window_trial(self, slot, win1):
        """:func:`window_trial`."""
        tb, s = self.tab, self.st
        window_trial(slot, tb.flex, tb.phi, tb.psi, tb.consts, s.y, s.wdisp, s.wvel, s.wbuf, s.load_node,
                     s.load_val, s.load_n, s.ints, win1)

    def accept(self, tol) -> bool:
        """:func:`accept`."""
        tb, s = self.tab, self.st
        return bool(accept(tol, tb.c_q, tb.c_abs, s.p, s.y, s.z_ref, s.q_ref, s.t, s.wrows, s.load_node, s.load_val,
                           s.load_n, s.ints, s.counts))

    def commit(self, pts_out):
        """:func:`commit`."""
        tb, s = self.tab, self.st
        commit(tb.node_in, tb.flex, tb.phi, tb.psi, tb.pts_phi, tb.consts, s.p, s.e0, s.e1, s.scal, s.z, s.u, s.w,
               s.y, s.wdisp, s.wvel, s.wbuf, s.load_node, s.load_val, s.load_n, s.t, s.ints, pts_out)


__all__ = [
    "BridgeStepState",
    "BridgeStepTables",
    "CrossingBridge",
    "GUESS",
    "ModalDiagonal",
    "NEW",
    "accept",
    "bridge_step_state",
    "bridge_step_tables",
    "commit",
    "consistent_force",
    "deck_loads_at",
    "diagonalise",
    "first_order_matrices",
    "integrate_loads",
    "point_loads",
    "predict",
    "propagate",
    "rebuild_window",
    "window_band",
    "window_start",
    "window_trial",
]
