"""Modal superposition of the bridge (thesis 6.7): the first N modes of the FE model, Rayleigh
damping, and a Numba Newmark-beta kernel on the decoupled modal equations

    q_r'' + 2 xi_r w_r q_r' + w_r^2 q_r = f_r(t),   r = 1..N,

with mass-normalised shapes (f = Phi^T P). With Rayleigh damping C = a0 M + a1 K the modal
damping ratios are xi_r = a0 / (2 w_r) + a1 w_r / 2 (6.12, 6.13) and the equations decouple
exactly, so each step costs O(N).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numba import njit

from .damping import rayleigh_coefficients
from .newmark import newmark_constants


def modal_damping(omega: np.ndarray, mode_i: int, mode_j: int, xi_i: float, xi_j: float) -> np.ndarray:
    """Damping ratio of every mode from Rayleigh damping fixed on two modes.

    xi_r = a0 / (2 w_r) + a1 w_r / 2 with a0, a1 from :func:`~crosswind_cli.bridge.damping.rayleigh_coefficients`.

    Parameters
    ----------
    omega : ndarray (N,)
        Circular natural frequencies [rad/s].
    mode_i, mode_j : int
        The two modes the damping is fixed on, 1-based.
    xi_i, xi_j : float
        Their damping ratios [-].

    Returns
    -------
    ndarray (N,)
        Damping ratio of every mode [-].

    Raises
    ------
    ValueError
        If the two modes' frequencies are not positive and distinct.

    References
    ----------
    Thesis 6.3, equations 6.12-6.13, and 6.8 (modes 1 and 2, 1 %).
    """
    a0, a1 = rayleigh_coefficients(float(omega[mode_i - 1]), float(omega[mode_j - 1]), xi_i, xi_j)
    return a0 / (2.0 * omega) + a1 * omega / 2.0


@njit(cache=True, nogil=True)
def modal_newmark(omega, xi, f, dt, q0, v0, beta, gamma):
    """Newmark-beta on decoupled unit-mass modal equations.

    Solves q_r'' + 2 xi_r w_r q_r' + w_r^2 q_r = f_r(t) mode by mode; the initial
    acceleration follows from the equation at t = 0.

    Parameters
    ----------
    omega, xi : ndarray (N,)
        Circular frequencies [rad/s] and damping ratios [-].
    f : ndarray (n_steps, N)
        Modal forces per unit modal mass at t_s = s dt [unit of q / s^2] (with
        mass-normalised shapes, f = Phi^T P).
    dt : float
        Time step [s].
    q0, v0 : ndarray (N,)
        Initial modal displacements [unit of q] and velocities [unit of q / s].
    beta, gamma : float
        Newmark parameters [-] (1/4, 1/2: average acceleration).

    Returns
    -------
    q, v, a : ndarray (n_steps, N)
        Modal displacements [unit of q], velocities [unit of q / s] and accelerations
        [unit of q / s^2].

    References
    ----------
    Thesis 6.7 (Newmark-beta for the bridge); Newmark, N. M. (1959). A method of computation
    for structural dynamics. *J. Eng. Mech. Div.*, ASCE, 85(EM3), 67-94.
    """
    n_steps, n = f.shape
    q = np.empty((n_steps, n))
    v = np.empty((n_steps, n))
    a = np.empty((n_steps, n))
    c1, c2, c3, c4, c5, c6 = newmark_constants(dt, beta, gamma)
    inv_k = np.empty(n)
    cdamp = np.empty(n)
    for r in range(n):
        cdamp[r] = 2.0 * xi[r] * omega[r]
        inv_k[r] = 1.0 / (omega[r] * omega[r] + c1 + c4 * cdamp[r])
        q[0, r] = q0[r]
        v[0, r] = v0[r]
        a[0, r] = f[0, r] - cdamp[r] * v0[r] - omega[r] * omega[r] * q0[r]
    for s in range(1, n_steps):
        for r in range(n):
            qp = q[s - 1, r]
            vp = v[s - 1, r]
            ap = a[s - 1, r]
            rhs = f[s, r] + (c1 * qp + c2 * vp + c3 * ap) + cdamp[r] * (c4 * qp + c5 * vp + c6 * ap)
            qn = rhs * inv_k[r]
            an = c1 * (qn - qp) - c2 * vp - c3 * ap
            q[s, r] = qn
            a[s, r] = an
            v[s, r] = vp + dt * ((1.0 - gamma) * ap + gamma * an)
    return q, v, a


@dataclass
class ModalSystem:
    """The deck's modal equations with the self-excited loads moved to the left (thesis 6.4.3,
    6.7): Me q'' + Ce q' + Ke q - sum_l E_l zeta_l = f, lag rates lam (none when switched off).

    Attributes
    ----------
    omega : ndarray (N,)
        Circular natural frequencies [rad/s].
    xi : ndarray (N,)
        Rayleigh damping ratios [-].
    Me, Ce, Ke : ndarray (N, N)
        Modal mass [-], damping [1/s] and stiffness [1/s^2] per unit modal mass, the
        aeroelastic M_g, C_g, K_g subtracted.
    E : ndarray (n_lags, N, N)
        Modal lag-state matrices E_g,l [1/s^2].
    lam : ndarray (n_lags,)
        Lag rates lam_l = d_l U / B [1/s].
    """

    omega: np.ndarray
    xi: np.ndarray
    Me: np.ndarray
    Ce: np.ndarray
    Ke: np.ndarray
    E: np.ndarray  # (n_lags, N, N)
    lam: np.ndarray  # (n_lags,)

    def lag_coefficients(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Coefficients of the trapezoidal lag-state update zeta = al zeta + be (q - q_prev).

        From zeta' = -lam zeta + q' by the trapezoidal rule: al = (1 - lam dt/2) / (1 + lam dt/2),
        be = 1 / (1 + lam dt/2).

        Parameters
        ----------
        dt : float
            Time step [s].

        Returns
        -------
        al, be : ndarray (n_lags,)
            The coefficients [-].
        """
        half = 0.5 * self.lam * dt
        return (1.0 - half) / (1.0 + half), 1.0 / (1.0 + half)

    def effective_stiffness_lu(self, dt: float, beta: float = 0.25, gamma: float = 0.5):
        """LU factors of the Newmark effective stiffness with the implicit lag states.

        K_eff = Ke + Me / (beta dt^2) + gamma Ce / (beta dt) - sum_l be_l E_l.

        Parameters
        ----------
        dt : float
            Time step [s].
        beta, gamma : float
            Newmark parameters [-].

        Returns
        -------
        lu : ndarray (N, N)
            LU factors (``scipy.linalg.lu_factor``).
        piv : ndarray (N,) of int64
            Pivot indices, for :func:`~crosswind_cli.bridge.newmark.newmark_kernel`.

        References
        ----------
        Thesis 6.7; Newmark (1959).
        """
        _, be = self.lag_coefficients(dt)
        c1 = 1.0 / (beta * dt * dt)
        c4 = gamma / (beta * dt)
        keff = self.Ke + c1 * self.Me + c4 * self.Ce - np.einsum("l,lij->ij", be, self.E)
        lu, piv = scipy.linalg.lu_factor(keff)
        return lu, piv.astype(np.int64)
