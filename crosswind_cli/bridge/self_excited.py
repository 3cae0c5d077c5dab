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
    """Roger fit of the thin plate's flutter derivatives over K = 0.02..6 (80 log-spaced K).

    Parameters
    ----------
    n_lags : int
        Aerodynamic lag states of the fit (``bridge.self_excited_lags``).

    Returns
    -------
    RationalFit
        The fit, its lags optimised (relative weighting).

    References
    ----------
    Thesis 6.8 (the deck's derivatives taken as the thin plate's, Theodorsen 1935) and
    2.3.1.3 (equations 2.9-2.11); Roger (1977).
    """
    K = np.geomspace(0.02, 6.0, 80)
    d = thin_plate_derivatives(K)
    return fit_rational(K, d.H, d.A, n_lags=n_lags)


def derivatives_fit(rows, n_lags: int = 3):
    """Roger fit of a table of measured flutter derivatives.

    Parameters
    ----------
    rows : array_like (n, 9)
        Rows (K = B omega / U [-], H1*..H4*, A1*..A4* [-]) in Scanlan's convention
        (``bridge.flutter_derivatives``).
    n_lags : int
        Aerodynamic lag states of the fit.

    Returns
    -------
    RationalFit
        The fit, its lags optimised (relative weighting).

    Raises
    ------
    ValueError
        On a non-positive K or too few rows for the lags (:func:`~crosswind_cli.bridge.flutter.fit_rational`).

    References
    ----------
    Thesis 2.3.1.3, equations 2.6 and 2.9-2.11; Roger (1977).
    """
    table = np.asarray(rows, dtype=float)
    return fit_rational(table[:, 0], table[:, 1:5].T, table[:, 5:9].T, n_lags=n_lags)


def modal_aero_matrices(deck_shapes: np.ndarray, trib: np.ndarray, fit, U: float, B: float, rho: float,
                        side: float):
    """Generalised aeroelastic matrices of the first N modes.

    The physical matrices of :meth:`~crosswind_cli.bridge.flutter.RationalFit.physical_matrices`
    per metre of deck, on u = (h, alpha) = (-u_z, -side r_x) at each node, lumped over the
    tributary lengths and projected on the modes: X_g = sum_n trib_n psi_n^T X psi_n.

    Parameters
    ----------
    deck_shapes : ndarray (N, n_deck, 6)
        Deck-spine mode shapes (mass-normalised): ux, uy, uz [m], rx, ry, rz [rad] per unit
        modal coordinate.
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
        Generalised aeroelastic stiffness [1/s^2], damping [1/s] and mass [-] per unit modal
        mass (to be subtracted from Omega^2, 2 xi Omega and I).
    E_g : ndarray (n_lags, N, N)
        Generalised lag-state matrices [1/s^2].
    lam : ndarray (n_lags,)
        Lag rates d_l U / B [1/s].

    References
    ----------
    Thesis 6.4.3, equation 6.24 (self-excited loads as convolution integrals), and 2.3.1.3,
    equations 2.6 and 2.9-2.11; Scanlan and Tomko (1971); Roger (1977).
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
    part) is LU-factorised once. The lag states start at zero.

    Parameters
    ----------
    omega, xi : ndarray (N,)
        Circular natural frequencies [rad/s] and damping ratios [-].
    K_g, C_g, M_g, E_g, lam : ndarray
        Generalised aeroelastic matrices and lag rates [1/s] (:func:`modal_aero_matrices`).
    f : ndarray (n_steps, N)
        Modal forces per unit modal mass at t_s = s dt [unit of q / s^2].
    dt : float
        Time step [s].
    q0, v0 : ndarray (N,)
        Initial modal displacements [unit of q] and velocities [unit of q / s].
    beta, gamma : float
        Newmark parameters [-].

    Returns
    -------
    q, v, a : ndarray (n_steps, N)
        Modal displacements, velocities and accelerations.

    References
    ----------
    Thesis 6.4.3 and 6.7; Newmark (1959).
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
