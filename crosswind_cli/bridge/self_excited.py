"""Self-excited deck loads in the time domain (thesis 6.4.3, 2.3.1.3) on the modal model.

The deck's self-excited lift and moment per metre follow Scanlan's flutter derivatives,
approximated by a rational function (Roger) with aerodynamic lag states
(:func:`crosswind_cli.bridge.flutter.fit_rational`; the thin plate's derivatives by default,
as the thesis assumes):

    f_se = K_a u + C_a u' + M_a u'' + sum_l E_l x_l,   x_l' = -lam_l x_l + T u',

for u = (h, alpha) with h downward and alpha nose-up (Simiu and Scanlan's convention). In
cw's axes (Z up, rotation about X) h = -u_z and alpha = -side r_x (nose-up lifts the windward
edge), and the loads map back the same way. Projected on the mass-normalised modes Phi,
with the deck's tributary lengths, the lag states become N-vectors zeta_l with
zeta_l' = -lam_l zeta_l + eta' (exact, the filter being the same for every component), and

    (I - M_g) eta'' + (C - C_g) eta' + (Omega^2 - K_g) eta - sum_l E_g,l zeta_l = f(t).

The Newmark-beta kernel integrates eta with the lag states by the trapezoidal rule, folded
into the effective stiffness, so the coupling is implicit and unconditionally stable.
"""

from __future__ import annotations

import numpy as np

from .flutter import fit_rational, thin_plate_derivatives
from .modal import ModalSystem
from .newmark import newmark_kernel


def thin_plate_fit(n_lags: int = 3):
    """Roger fit of the thin plate's derivatives over K = 0.02..6 (Theodorsen)."""
    K = np.geomspace(0.02, 6.0, 80)
    d = thin_plate_derivatives(K)
    return fit_rational(K, d.H, d.A, n_lags=n_lags)


def derivatives_fit(rows, n_lags: int = 3):
    """Roger fit of a table of measured derivatives, rows (K, H1*..H4*, A1*..A4*)."""
    table = np.asarray(rows, dtype=float)
    return fit_rational(table[:, 0], table[:, 1:5].T, table[:, 5:9].T, n_lags=n_lags)


def modal_aero_matrices(deck_shapes: np.ndarray, trib: np.ndarray, fit, U: float, B: float, rho: float,
                        side: float):
    """Generalised aeroelastic matrices of the first N modes.

    Parameters
    ----------
    deck_shapes : ndarray (N, n_deck, 6)
        Deck-spine mode shapes (mass-normalised).
    trib : ndarray (n_deck,)
        Tributary lengths [m].
    fit : RationalFit
        Rational approximation of the derivatives.
    U, B, rho : float
        Mean wind [m/s], deck width [m], air density [kg/m^3].
    side : float
        +1 wind from the right (towards +Y), -1 from the left.

    Returns
    -------
    K_g, C_g, M_g : ndarray (N, N)
    E_g : ndarray (n_lags, N, N)
    lam : ndarray (n_lags,) [1/s]
    """
    pm = fit.physical_matrices(U, B, rho)
    # u_i = (h, alpha) = S (u_z, r_x) at node i
    S = np.diag([-1.0, -side])
    psi = np.einsum("ab,rnb->nar", S, deck_shapes[:, :, [2, 3]])  # (n_deck, 2, N)

    def project(mat):
        return np.einsum("n,nar,ab,nbs->rs", trib, psi, mat, psi)

    K_g = project(pm["K_a"])
    C_g = project(pm["C_a"])
    M_g = project(pm["M_a"])
    E_g = np.stack([project(E @ pm["T"]) for E in pm["E"]])
    return K_g, C_g, M_g, E_g, np.asarray(pm["lam"], dtype=float)


def aeroelastic_newmark(omega, xi, K_g, C_g, M_g, E_g, lam, f, dt, q0, v0, beta, gamma):
    """Newmark-beta of the coupled modal aeroelastic system with lag states (module text),
    in the shared Newmark kernel; the effective stiffness (with the lag states' implicit
    part) is LU-factorised once.

    Returns q, v, a : ndarray (n_steps, N).
    """
    system = ModalSystem(np.asarray(omega, dtype=float), np.asarray(xi, dtype=float),
                         np.eye(len(omega)) - M_g, np.diag(2.0 * xi * omega) - C_g, np.diag(omega**2) - K_g,
                         np.ascontiguousarray(E_g, dtype=float), np.asarray(lam, dtype=float))
    lu, piv = system.effective_stiffness_lu(dt, beta, gamma)
    al, be = system.lag_coefficients(dt)
    q0 = np.asarray(q0, dtype=float)
    v0 = np.asarray(v0, dtype=float)
    a0 = np.linalg.solve(system.Me, f[0] - system.Ce @ v0 - system.Ke @ q0)  # lag states start at zero
    return newmark_kernel(np.ascontiguousarray(system.Me), np.ascontiguousarray(system.Ce), lu, piv,
                          np.ascontiguousarray(f, dtype=float), float(dt), q0, v0, a0, float(beta), float(gamma),
                          system.E, al, be)
