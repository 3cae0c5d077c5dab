"""Rayleigh damping C = a0 M + a1 K from two modes (thesis 6.3, equations 6.12 and 6.13)."""

from __future__ import annotations


def rayleigh_coefficients(omega_i: float, omega_j: float, xi_i: float, xi_j: float) -> tuple[float, float]:
    """a0 [1/s] and a1 [s] of C = a0 M + a1 K giving damping ratios xi_i, xi_j at the circular
    frequencies omega_i, omega_j [rad/s] (thesis 6.13).

    Solves xi = a0 / (2 w) + a1 w / 2 at the two frequencies:
    a0 = 2 w_i w_j (w_i xi_j - w_j xi_i) / (w_i^2 - w_j^2), a1 = 2 (w_i xi_i - w_j xi_j) / (w_i^2 - w_j^2);
    with xi_i = xi_j = xi, a0 = 2 xi w_i w_j / (w_i + w_j) and a1 = 2 xi / (w_i + w_j).

    Parameters
    ----------
    omega_i, omega_j : float
        Circular frequencies of the two modes [rad/s], positive and distinct.
    xi_i, xi_j : float
        Damping ratios wanted at those modes [-] (the thesis: 0.01 on modes 1 and 2, 6.8).

    Returns
    -------
    a0 : float
        Mass-proportional coefficient [1/s].
    a1 : float
        Stiffness-proportional coefficient [s].

    Raises
    ------
    ValueError
        If a frequency is not positive or the two are equal.

    References
    ----------
    Thesis 6.3, equations 6.12-6.13. Rayleigh, J. W. S. (1877). *The Theory of Sound*
    (damping proportional to mass and stiffness); Chopra, A. K. *Dynamics of Structures*,
    ch. 11 (Rayleigh damping fixed on two modes).
    """
    if omega_i <= 0 or omega_j <= 0 or omega_i == omega_j:
        raise ValueError("need two distinct positive frequencies")
    den = omega_i**2 - omega_j**2
    a0 = 2.0 * omega_i * omega_j * (omega_i * xi_j - omega_j * xi_i) / den
    a1 = 2.0 * (omega_i * xi_i - omega_j * xi_j) / den
    return a0, a1
