"""Self-excited (motion-induced) aerodynamic loads on a bridge deck (thesis 2.3.1.3 and 6.4.3).

The module provides

- :func:`theodorsen`: Theodorsen's circulation function C(k) = F(k) + i G(k) (Theodorsen 1935);
- :func:`thin_plate_derivatives`: the eight flutter derivatives H1*..H4*, A1*..A4* of a thin
  flat plate in Scanlan's form (Scanlan & Tomko 1971), derived from Theodorsen's lift and
  moment (thesis equations 2.3 and 2.6);
- :func:`aerodynamic_matrix` / :func:`derivatives_from_matrix`: the change between the
  derivatives and the 2 x 2 complex matrix of self-excited loads Q(K);
- :func:`jones_approximation`: R. T. Jones's two-lag approximation of C(k) (equivalently the
  Wagner indicial function; thesis equation 2.5, Fung 1955);
- :func:`fit_rational`: a Roger (1977) rational-function approximation of Q(K), with
  aerodynamic lag states, for time-domain (Newmark) integration of the self-excited loads
  (the rational-filter / impulse-response form of Bucher & Lin 1988, thesis 2.7-2.11).

Sign convention (one, used throughout)
--------------------------------------
Simiu & Scanlan (1996): the vertical displacement h and the self-excited lift L_se are both
positive **downward**; the rotation alpha and the self-excited moment M_se are both positive
**nose-up** (leading edge, i.e. windward edge, moving up). With B the deck width (full chord),
K = B omega / U and a harmonic motion ~ exp(i omega t),

    L_se = 1/2 rho U^2 B   [K H1* h'/U + K H2* B alpha'/U + K^2 H3* alpha + K^2 H4* h/B]
    M_se = 1/2 rho U^2 B^2 [K A1* h'/U + K A2* B alpha'/U + K^2 A3* alpha + K^2 A4* h/B]

(a prime is d/dt here). Because each load has the sense of its own displacement, H1* < 0 and
A2* < 0 mean positive aerodynamic damping, and H4* > 0, A3* > 0 mean negative aerodynamic
stiffness. For the flat plate about mid-chord (F, G at k = K / 2) this gives

    H1* = -(2 pi / K) F                    A1* = +(pi / (2 K)) F
    H2* = -(pi / (2 K)) (1 + F + 4 G / K)  A2* = -(pi / (8 K)) (1 - F - 4 G / K)
    H3* = -(2 pi / K^2) (F - K G / 4)      A3* = (pi / (2 K^2)) (F - K G / 4) + pi / 64
    H4* = +(pi / 2) (1 + 4 G / K)          A4* = -(pi / (2 K)) G

Two remarks on this list, both pinned by the verification tests (they rebuild Theodorsen's
complex lift and moment from the derivatives to round-off):

- A1* and A4* come from the same circulatory term pi rho U b^2 C(k) h' of the moment, so
  A1* / A4* = -F / G in any convention; A1* therefore has the sign opposite to A4*'s
  (A1* > 0 here; a list with A1* = -(pi / 2K) F next to A4* = -(pi / 2K) G is not consistent).
- pi / 64 in A3* is the non-circulatory (apparent-inertia) pitch term -pi rho b^4 / 8 alpha''.
  Lists that quote A3* = (pi / 2K^2)(F - K G / 4) drop it, while keeping the corresponding
  apparent-mass pi / 2 in H4*; it is kept here so the set reproduces Theodorsen exactly.

References
----------
Theodorsen, T. (1935). General theory of aerodynamic instability and the mechanism of flutter.
    NACA Report 496.
Jones, R. T. (1940). The unsteady lift of a wing of finite aspect ratio. NACA Report 681.
Fung, Y. C. (1955). An Introduction to the Theory of Aeroelasticity. Wiley.
Bisplinghoff, R. L., Ashley, H. and Halfman, R. L. (1955). Aeroelasticity. Addison-Wesley.
Scanlan, R. H. and Tomko, J. J. (1971). Airfoil and bridge deck flutter derivatives. Journal of
    the Engineering Mechanics Division, ASCE, 97(EM6), 1717-1737.
Roger, K. L. (1977). Airplane math modeling methods for active control design. AGARD-CP-228.
Bucher, C. G. and Lin, Y. K. (1988). Stochastic stability of bridges considering coupled
    modes. Journal of Engineering Mechanics, ASCE, 114(12), 2055-2071.
Simiu, E. and Scanlan, R. H. (1996). Wind Effects on Structures, 3rd ed., Wiley; the chapter
    on aeroelastic phenomena (flutter derivatives of the flat plate).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize
from scipy.special import hankel2

__all__ = [
    "FlutterDerivatives",
    "JonesApproximation",
    "RationalFit",
    "aerodynamic_matrix",
    "derivatives_from_matrix",
    "fit_rational",
    "jones_approximation",
    "theodorsen",
    "thin_plate_derivatives",
]


# --------------------------------------------------------------------------- Theodorsen
def theodorsen(k):
    """Theodorsen's circulation function C(k) = F(k) + i G(k) (Theodorsen 1935).

    C(k) = H1^(2)(k) / (H1^(2)(k) + i H0^(2)(k)), with H_n^(2) the Hankel functions of the
    second kind (``scipy.special.hankel2``), for a harmonic motion ~ exp(i omega t).

    Parameters
    ----------
    k : float or array_like
        Reduced frequency k = b omega / U [-] based on the half chord b [m] (circular
        frequency omega [rad/s], wind speed U [m/s]); k >= 0. For Scanlan's K = B omega / U
        (B the full chord) use k = K / 2.

    Returns
    -------
    complex or ndarray of complex
        C(k) [-], the shape of ``k``. F = Re C falls monotonically from 1 (k -> 0, the
        quasi-steady limit; C(0) = 1 is returned exactly) to 1/2 (k -> infinity); G = Im C
        is negative for k > 0 and tends to 0 at both ends (minimum about -0.189 near
        k = 0.2).

    Raises
    ------
    ValueError
        If any k is negative or not finite.

    References
    ----------
    Thesis 2.3.1.3, equation 2.4; Theodorsen, T. (1935). General theory of aerodynamic
    instability and the mechanism of flutter. NACA Report 496.
    """
    k = np.asarray(k, dtype=float)
    if np.any(~np.isfinite(k)) or np.any(k < 0):
        raise ValueError("the reduced frequency k must be finite and >= 0")
    out = np.ones(k.shape, dtype=complex)
    pos = k > 0
    kp = k[pos]
    h1 = hankel2(1, kp)
    h0 = hankel2(0, kp)
    out[pos] = h1 / (h1 + 1j * h0)
    return out[()] if out.ndim == 0 else out


# --------------------------------------------------------------------------- derivatives
@dataclass(frozen=True)
class FlutterDerivatives:
    """Scanlan's flutter derivatives H1*..H4*, A1*..A4* [-] over the reduced frequency K.

    Attributes
    ----------
    K : ndarray
        Reduced frequency K = B omega / U [-] (B the deck width [m]).
    H1, H2, H3, H4, A1, A2, A3, A4 : ndarray
        The derivatives [-] at ``K``, in the sign convention of the module docstring (h and
        L_se positive downward, alpha and M_se positive nose-up).

    References
    ----------
    Thesis 2.3.1.3, equation 2.6; Scanlan, R. H. and Tomko, J. J. (1971); Simiu and
    Scanlan (1996).
    """

    K: np.ndarray
    H1: np.ndarray
    H2: np.ndarray
    H3: np.ndarray
    H4: np.ndarray
    A1: np.ndarray
    A2: np.ndarray
    A3: np.ndarray
    A4: np.ndarray

    @property
    def H(self) -> np.ndarray:
        """H1*..H4* stacked.

        Returns
        -------
        ndarray (4, n_K)
            H1*, H2*, H3*, H4* [-], one row each.
        """
        return np.vstack([np.atleast_1d(x) for x in (self.H1, self.H2, self.H3, self.H4)])

    @property
    def A(self) -> np.ndarray:
        """A1*..A4* stacked.

        Returns
        -------
        ndarray (4, n_K)
            A1*, A2*, A3*, A4* [-], one row each.
        """
        return np.vstack([np.atleast_1d(x) for x in (self.A1, self.A2, self.A3, self.A4)])

    def as_dict(self) -> dict[str, np.ndarray]:
        """The eight derivatives by name.

        Returns
        -------
        dict of str to ndarray
            'H1' .. 'H4', 'A1' .. 'A4' [-].
        """
        names = ("H1", "H2", "H3", "H4", "A1", "A2", "A3", "A4")
        return {n: getattr(self, n) for n in names}

    def matrix(self) -> np.ndarray:
        """The self-excited load matrix of these derivatives.

        Returns
        -------
        ndarray of complex (n_K, 2, 2)
            Q(K) [-]; see :func:`aerodynamic_matrix`.
        """
        return aerodynamic_matrix(self.K, self.H, self.A)


def thin_plate_derivatives(K) -> FlutterDerivatives:
    """Flutter derivatives of a thin flat plate from Theodorsen's theory (thesis 2.3, 2.6).

    Obtained by writing Theodorsen's lift and moment about mid-chord (a = 0, half chord
    b = B / 2, harmonic motion ~ exp(i omega t))

        L_up = pi rho b^2 (h'' + U alpha') + 2 pi rho U b C(k) (U alpha + h' + b alpha' / 2)
        M    = -pi rho b^2 (U b alpha' / 2 + b^2 alpha'' / 8)
               + pi rho U b^2 C(k) (U alpha + h' + b alpha' / 2)

    (h positive down, L_up positive up, alpha and M nose-up; thesis equation 2.3 with a = 0)
    in Scanlan's form with L_se = -L_up (positive down) and M_se = M, and separating the parts
    in phase with the displacement and with the velocity. Result, with F, G = C(K / 2):

        H1* = -(2 pi / K) F                    A1* = +(pi / (2 K)) F
        H2* = -(pi / (2 K)) (1 + F + 4 G / K)  A2* = -(pi / (8 K)) (1 - F - 4 G / K)
        H3* = -(2 pi / K^2) (F - K G / 4)      A3* = (pi / (2 K^2)) (F - K G / 4) + pi / 64
        H4* = +(pi / 2) (1 + 4 G / K)          A4* = -(pi / (2 K)) G

    Scanlan's self-excited loads (Simiu & Scanlan 1996), with h and L_se positive downward and
    alpha and M_se positive nose-up (each load in the sense of its own displacement), are

        L_se = 1/2 rho U^2 B   [K H1* h'/U + K H2* B alpha'/U + K^2 H3* alpha + K^2 H4* h/B]
        M_se = 1/2 rho U^2 B^2 [K A1* h'/U + K A2* B alpha'/U + K^2 A3* alpha + K^2 A4* h/B]

    so H1* < 0 and A2* < 0 (both hold for every K here) are positive aerodynamic damping in
    heave and in torsion: a flat plate has no single-degree torsional flutter. See the module
    docstring on A1*'s sign and on the apparent-inertia term pi / 64 in A3*.

    Parameters
    ----------
    K : float or array_like
        Reduced frequency K = B omega / U > 0 [-], B the full chord (deck width) [m].

    Returns
    -------
    FlutterDerivatives
        H1*..H4*, A1*..A4* [-], each of the shape of ``K``.

    Raises
    ------
    ValueError
        If any K is not positive or not finite.

    References
    ----------
    Thesis 2.3.1.3, equations 2.3-2.6, and 6.8 (the deck's derivatives approximated by the
    thin plate's, Theodorsen 1935); Scanlan and Tomko (1971); Simiu and Scanlan (1996).
    """
    K = np.asarray(K, dtype=float)
    if np.any(~np.isfinite(K)) or np.any(K <= 0):
        raise ValueError("the reduced frequency K must be finite and > 0")
    C = theodorsen(K / 2.0)
    F, G = np.real(C), np.imag(C)
    pi = np.pi
    return FlutterDerivatives(
        K=K,
        H1=-2.0 * pi * F / K,
        H2=-(pi / (2.0 * K)) * (1.0 + F + 4.0 * G / K),
        H3=-(2.0 * pi / K**2) * (F - K * G / 4.0),
        H4=(pi / 2.0) * (1.0 + 4.0 * G / K),
        A1=(pi / (2.0 * K)) * F,
        A2=-(pi / (8.0 * K)) * (1.0 - F - 4.0 * G / K),
        A3=(pi / (2.0 * K**2)) * (F - K * G / 4.0) + pi / 64.0,
        A4=-(pi / (2.0 * K)) * G,
    )


def aerodynamic_matrix(K, H, A) -> np.ndarray:
    """The complex 2 x 2 self-excited load matrix Q(K) from the flutter derivatives.

    For harmonic motion q = (h / B, alpha) exp(i omega t) the loads of the module convention
    are (L_se / (1/2 rho U^2 B), M_se / (1/2 rho U^2 B^2)) = Q(K) q, with

        Q = K^2 [[H4* + i H1*, H3* + i H2*],
                 [A4* + i A1*, A3* + i A2*]].

    Q is a function of the reduced Laplace variable p = i K, the transform of d/ds with the
    reduced time s = U t / B; this is the transfer matrix :func:`fit_rational` approximates.

    Parameters
    ----------
    K : array_like, shape (n,)
        Reduced frequency B omega / U [-].
    H, A : array_like, shape (4, n)
        H1*..H4* and A1*..A4* [-] at ``K``.

    Returns
    -------
    ndarray of complex, shape (n, 2, 2)
        Q(K) [-].

    Raises
    ------
    ValueError
        If H or A do not have shape (4, len(K)).

    References
    ----------
    Thesis 2.3.1.3, equations 2.6 and 2.8 (the loads in the frequency domain).
    """
    K = np.atleast_1d(np.asarray(K, dtype=float))
    H = np.asarray(H, dtype=float).reshape(4, -1)
    A = np.asarray(A, dtype=float).reshape(4, -1)
    if H.shape[1] != K.size or A.shape[1] != K.size:
        raise ValueError("H and A must have shape (4, len(K))")
    K2 = K**2
    Q = np.empty((K.size, 2, 2), dtype=complex)
    Q[:, 0, 0] = K2 * (H[3] + 1j * H[0])
    Q[:, 0, 1] = K2 * (H[2] + 1j * H[1])
    Q[:, 1, 0] = K2 * (A[3] + 1j * A[0])
    Q[:, 1, 1] = K2 * (A[2] + 1j * A[1])
    return Q


def derivatives_from_matrix(K, Q) -> FlutterDerivatives:
    """Flutter derivatives from the self-excited load matrix (inverse of :func:`aerodynamic_matrix`).

    Parameters
    ----------
    K : array_like, shape (n,)
        Reduced frequency B omega / U > 0 [-].
    Q : array_like of complex, shape (n, 2, 2)
        Q(K) [-] in the module convention.

    Returns
    -------
    FlutterDerivatives
        H1*..H4*, A1*..A4* [-] at ``K``.

    References
    ----------
    Thesis 2.3.1.3, equation 2.6.
    """
    K = np.atleast_1d(np.asarray(K, dtype=float))
    Q = np.asarray(Q, dtype=complex).reshape(K.size, 2, 2)
    K2 = K**2
    return FlutterDerivatives(
        K=K,
        H1=Q[:, 0, 0].imag / K2,
        H2=Q[:, 0, 1].imag / K2,
        H3=Q[:, 0, 1].real / K2,
        H4=Q[:, 0, 0].real / K2,
        A1=Q[:, 1, 0].imag / K2,
        A2=Q[:, 1, 1].imag / K2,
        A3=Q[:, 1, 1].real / K2,
        A4=Q[:, 1, 0].real / K2,
    )


# --------------------------------------------------------------------------- Jones
@dataclass(frozen=True)
class JonesApproximation:
    """R. T. Jones's two-lag approximation of Theodorsen's function (Jones 1940; Fung 1955).

        C(k) ~ c0 - sum_j a_j (i k) / (i k + b_j),    c0 = 1, a = (0.165, 0.335),
                                                      b = (0.0455, 0.300),

    which is the Fourier image of the Wagner indicial lift function (response of the
    circulatory lift to a step in angle of attack)

        Phi(s) = 1 - 0.165 exp(-0.0455 s) - 0.335 exp(-0.3 s),    s = U t / b,

    with b the half chord: C(k) = Phi(0) + int_0^inf Phi'(s) exp(-i k s) ds. Thesis
    equation 2.5 (Fung 1955) is the same fit written as F(k) and G(k). C -> 1 as k -> 0 and
    Phi(0) = c0 - sum(a) = 0.5 as k -> infinity, Theodorsen's two limits.

    Attributes
    ----------
    c0 : float
        Quasi-steady value C(0) [-].
    amplitudes : tuple of float
        a_j [-].
    lags : tuple of float
        b_j [-], reduced to the half chord (per unit s = U t / b).
    """

    c0: float = 1.0
    amplitudes: tuple[float, ...] = (0.165, 0.335)
    lags: tuple[float, ...] = (0.0455, 0.3)

    def __call__(self, k):
        """The approximate C(k) [-] at the half-chord reduced frequency k = b omega / U."""
        p = 1j * np.asarray(k, dtype=float)
        out = self.c0 + 0j * p
        for a, d in zip(self.amplitudes, self.lags, strict=True):
            out = out - a * p / (p + d)
        return out

    def wagner(self, s):
        """Wagner's indicial function of the approximation.

        Parameters
        ----------
        s : float or array_like
            Reduced time s = U t / b [-] (b the half chord).

        Returns
        -------
        float or ndarray
            Phi(s) = c0 - sum_j a_j exp(-b_j s) [-].
        """
        s = np.asarray(s, dtype=float)
        out = self.c0 + 0.0 * s
        for a, d in zip(self.amplitudes, self.lags, strict=True):
            out = out - a * np.exp(-d * s)
        return out

    @property
    def lags_full_chord(self) -> tuple[float, ...]:
        """The lags for Scanlan's K = B omega / U = 2 k.

        Returns
        -------
        tuple of float
            2 b_j [-], per unit reduced time s = U t / B (B the full chord).
        """
        return tuple(2.0 * d for d in self.lags)


def jones_approximation() -> JonesApproximation:
    """Coefficients of R. T. Jones's approximation of C(k); see :class:`JonesApproximation`.

    Returns
    -------
    JonesApproximation
        c0 = 1, a = (0.165, 0.335), b = (0.0455, 0.3) (half-chord reduced frequency). Its
        error against the exact C(k) over 0.01 <= k <= 2 is at most 2.1 % in magnitude
        (near k = 1), 1.3 degrees in phase and 0.015 in |C_Jones - C| (verification tests).

    References
    ----------
    Thesis 2.3.1.3, equation 2.5 (Fung 1955); Jones, R. T. (1940). The unsteady lift of a
    wing of finite aspect ratio. NACA Report 681.
    """
    return JonesApproximation()


# --------------------------------------------------------------------------- Roger fit
@dataclass(frozen=True)
class RationalFit:
    """A Roger (1977) rational-function approximation of the self-excited load matrix.

        Q(p) ~ A_0 + A_1 p + A_2 p^2 + sum_l A_(l+2) p / (p + d_l),    p = i K,

    K = B omega / U, with real 2 x 2 matrices A_j and lag roots d_l > 0 (per unit reduced
    time s = U t / B). Q acts on q = (h / B, alpha) and gives
    (L_se / (1/2 rho U^2 B), M_se / (1/2 rho U^2 B^2)); see :func:`aerodynamic_matrix`.

    Aerodynamic states and time-domain model
    ----------------------------------------
    Each lag carries a state vector x_l (two components, dimensionless like q) defined by
    x_l = p / (p + d_l) q, i.e. the first-order filter

        d x_l / ds = -d_l x_l + d q / ds,        equivalently  x_l' = -d_l (U / B) x_l + q'

    in physical time (prime = d/dt). With them the self-excited loads are, in pure time
    domain (no convolution; the impulse responses are the exponentials of thesis eq. 2.11),

        f_se = S [A_0 q + A_1 (B/U) q' + A_2 (B/U)^2 q'' + sum_l A_(l+2) x_l],
        S = 1/2 rho U^2 diag(B, B^2).

    A_0, A_1, A_2 are aerodynamic stiffness, damping and mass, which can be moved to the left
    side of the equations of motion of a Newmark integration; the states are integrated
    alongside, e.g. exactly over a step for a linearly varying q', or as extra first-order
    equations. See :meth:`physical_matrices`.

    Attributes
    ----------
    lags : ndarray, shape (n_lags,)
        d_l [-], ascending.
    coefficients : ndarray, shape (3 + n_lags, 2, 2)
        A_0, A_1, A_2, A_3, ... [-].
    K : ndarray
        The reduced frequencies fitted [-].
    relative_error : float
        sqrt(sum |Q_fit - Q|^2 / sum |Q|^2) over the fitted K and the four entries.
    max_relative_error : float
        max over K and entries of |Q_fit - Q| / |Q| (entries with Q = 0 skipped).

    References
    ----------
    Thesis 2.3.1.3, equations 2.9-2.11 (rational filters, Bucher and Lin 1988); Roger, K. L.
    (1977). Airplane math modeling methods for active control design. AGARD-CP-228.
    """

    lags: np.ndarray
    coefficients: np.ndarray
    K: np.ndarray
    relative_error: float
    max_relative_error: float

    def matrix(self, K) -> np.ndarray:
        """The fitted self-excited load matrix.

        Parameters
        ----------
        K : float or array_like, shape (n,)
            Reduced frequencies B omega / U [-].

        Returns
        -------
        ndarray of complex (n, 2, 2)
            Q(i K) of the fit [-].
        """
        K = np.atleast_1d(np.asarray(K, dtype=float))
        basis = _roger_basis(K, self.lags)  # (n, 3 + n_lags), complex
        return np.einsum("nj,jab->nab", basis, self.coefficients)

    def derivatives(self, K) -> FlutterDerivatives:
        """The flutter derivatives that the fit implies.

        Parameters
        ----------
        K : float or array_like, shape (n,)
            Reduced frequencies B omega / U > 0 [-].

        Returns
        -------
        FlutterDerivatives
            H1*..H4*, A1*..A4* [-] at ``K``.
        """
        K = np.atleast_1d(np.asarray(K, dtype=float))
        return derivatives_from_matrix(K, self.matrix(K))

    def physical_matrices(self, U: float, B: float, rho: float = 1.225):
        """Matrices of the time-domain self-excited load for the dofs u = (h, alpha).

        f_se = (L_se [N/m], M_se [N m/m]) = K_a u + C_a u' + M_a u'' + sum_l E_l x_l, with
        x_l' = -lam_l x_l + T u' (T = diag(1/B, 1)) and lam_l = d_l U / B [1/s].

        Parameters
        ----------
        U : float
            Mean wind speed [m/s].
        B : float
            Deck width [m].
        rho : float, optional
            Air density [kg/m^3].

        Returns
        -------
        dict
            'K_a' [N/m^2, N/m / N m/m^2, N m/m] (2 x 2), 'C_a' (times s), 'M_a' (times s^2),
            'E' (n_lags, 2, 2) [N/m, N m/m per unit state], 'lam' (n_lags,) [1/s] and 'T'.

        References
        ----------
        Thesis 2.3.1.3, equation 2.11 (the impulse responses in physical time); Roger (1977).
        """
        S = 0.5 * rho * U**2 * np.diag([B, B**2])
        T = np.diag([1.0 / B, 1.0])
        A = self.coefficients
        tau = B / U
        return {
            "K_a": S @ A[0] @ T,
            "C_a": tau * S @ A[1] @ T,
            "M_a": tau**2 * S @ A[2] @ T,
            "E": np.einsum("ab,lbc->lac", S, A[3:]),
            "lam": self.lags * U / B,
            "T": T,
        }


_DERIVATIVE_FLOOR = 0.05


def _roger_basis(K: np.ndarray, lags: np.ndarray) -> np.ndarray:
    p = 1j * K[:, None]
    cols = [np.ones_like(p), p, p**2] + [p / (p + d) for d in lags]
    return np.hstack(cols)


def _fit_coefficients(K, Q, lags, weights):
    """Weighted linear least squares of the real Roger coefficients, entry by entry;
    ``weights`` = (w_real, w_imag), each (n, 2, 2), weigh the real and imaginary rows."""
    basis = _roger_basis(K, lags)  # (n, m)
    m = basis.shape[1]
    coef = np.empty((m, 2, 2))
    resid2 = 0.0
    w_re, w_im = weights
    for a in range(2):
        for b in range(2):
            wr, wi = w_re[:, a, b], w_im[:, a, b]
            M = np.vstack([wr[:, None] * basis.real, wi[:, None] * basis.imag])
            r = np.concatenate([wr * Q[:, a, b].real, wi * Q[:, a, b].imag])
            c, *_ = np.linalg.lstsq(M, r, rcond=None)
            coef[:, a, b] = c
            resid2 += float(np.sum((M @ c - r) ** 2))
    return coef, resid2


def fit_rational(K, H, A, n_lags: int = 2, lags=None, *, fit_lags: bool = True,
                 weighting: str = "relative") -> RationalFit:
    """Roger-type least-squares rational approximation of flutter derivatives (Roger 1977).

    Fits Q(p) ~ A_0 + A_1 p + A_2 p^2 + sum_l A_(l+2) p / (p + d_l), p = i K, to the
    matrix Q(K) built from the derivatives (:func:`aerodynamic_matrix`). For fixed lags d_l
    the real coefficients follow from linear least squares on the real and imaginary parts,
    each of the four entries separately; with ``fit_lags`` the lags are then optimised
    (variable projection: Nelder-Mead on log d_l around the linear solve). This is the
    rational-filter form of thesis equations 2.9-2.11 (Bucher & Lin 1988), with in addition
    the apparent-mass term A_2 p^2. The aerodynamic states and the time-domain load are
    described in :class:`RationalFit`.

    Parameters
    ----------
    K : array_like, shape (n,)
        Reduced frequencies B omega / U > 0 [-] of the data.
    H, A : array_like, shape (4, n)
        H1*..H4* and A1*..A4* [-] at ``K`` (measured or theoretical), module convention.
    n_lags : int, optional
        Number of lag roots (used when ``lags`` is None).
    lags : array_like, optional
        Lag roots d_l > 0 [-]: fixed if ``fit_lags`` is False, else the starting values.
        Default start: log-spaced over [min K, max K].
    fit_lags : bool, optional
        Optimise the lags (True) or keep them (False).
    weighting : {'relative', 'derivative', 'none'}, optional
        'relative' weights each complex entry at each K by 1 / |Q_ij(K)| (the fit then
        minimises the relative error of the loads; Q grows like K^2). 'derivative' weights
        each of the eight real derivatives by 1 / |X*(K)| (floored at 5 % of its largest
        value over K, against zero crossings), so a small derivative inside a large entry
        (H2* next to H3*, A2* next to A3* at low K) is fitted to its own scale. 'none' is
        the plain least squares on Q.

    Returns
    -------
    RationalFit
        Lags, coefficient matrices A_0 .. A_(n_lags+2), and the relative errors of the fit.

    Raises
    ------
    ValueError
        If a K or a lag is not positive, ``n_lags`` is negative, there are fewer real data
        (2 n) than coefficients (3 + n_lags) per entry, or ``weighting`` is unknown.

    Notes
    -----
    C(k) has a k log k branch at k = 0 that no finite sum of lags represents, so the low-K
    end of the damping derivatives H2*, A2* converges slowest with the number of lags. On
    the exact flat plate over 0.05 <= K <= 4 (verification tests) the largest error of an
    entry of Q relative to |Q_ij(K)| is 1.1 %, 0.28 % and 0.06 % with 2, 3 and 4 fitted
    lags ('relative'); the largest error of a derivative relative to its largest value is
    6 %, 0.9 % and 0.12 % ('derivative', H2* the worst).

    References
    ----------
    Thesis 2.3.1.3, equations 2.9-2.11, and 6.4.3; Roger, K. L. (1977). AGARD-CP-228;
    Bucher, C. G. and Lin, Y. K. (1988). *J. Eng. Mech.*, ASCE, 114(12), 2055-2071.
    """
    K = np.atleast_1d(np.asarray(K, dtype=float))
    if np.any(K <= 0):
        raise ValueError("K must be > 0")
    Q = aerodynamic_matrix(K, H, A)
    if lags is None:
        if n_lags < 0:
            raise ValueError("n_lags must be >= 0")
        lags = np.geomspace(K.min(), K.max(), n_lags) if n_lags > 0 else np.zeros(0)
    lags = np.sort(np.atleast_1d(np.asarray(lags, dtype=float)))
    if np.any(lags <= 0):
        raise ValueError("lag roots must be > 0")
    if 2 * K.size < 3 + lags.size:
        raise ValueError("too few data points for the number of coefficients")

    if weighting == "relative":
        mag = np.abs(Q)
        floor = 1e-12 * np.maximum(mag.max(axis=0, keepdims=True), 1e-300)
        w = 1.0 / np.maximum(mag, floor)
        weights = (w, w)
    elif weighting == "derivative":
        K2 = K[:, None, None] ** 2
        weights = []
        for part in (np.abs(Q.real) / K2, np.abs(Q.imag) / K2):  # |derivative|
            floor = _DERIVATIVE_FLOOR * np.maximum(part.max(axis=0, keepdims=True), 1e-300)
            weights.append(1.0 / (K2 * np.maximum(part, floor)))
        weights = tuple(weights)
    elif weighting == "none":
        w = np.ones(Q.shape)
        weights = (w, w)
    else:
        raise ValueError("weighting must be 'relative', 'derivative' or 'none'")

    if fit_lags and lags.size > 0:
        lo, hi = np.log(K.min() * 1e-2), np.log(K.max() * 1e2)

        def objective(z):
            if np.any(z < lo) or np.any(z > hi):
                return np.inf
            return _fit_coefficients(K, Q, np.exp(z), weights)[1]

        res = scipy.optimize.minimize(
            objective, np.log(lags), method="Nelder-Mead",
            options={"xatol": 1e-6, "fatol": 1e-14, "maxiter": 4000 * lags.size},
        )
        if res.fun <= objective(np.log(lags)):
            lags = np.sort(np.exp(res.x))

    coef, _ = _fit_coefficients(K, Q, lags, weights)
    Qfit = np.einsum("nj,jab->nab", _roger_basis(K, lags), coef)
    err = np.abs(Qfit - Q)
    rel = float(np.sqrt(np.sum(err**2) / np.sum(np.abs(Q) ** 2)))
    nz = np.abs(Q) > 0
    max_rel = float(np.max(err[nz] / np.abs(Q)[nz])) if np.any(nz) else 0.0
    return RationalFit(lags=lags, coefficients=coef, K=K, relative_error=rel,
                       max_relative_error=max_rel)
