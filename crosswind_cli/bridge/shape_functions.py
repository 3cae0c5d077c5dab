"""Shape functions of the deck's beam elements (thesis 6.6.2, equation 6.31): cubic Hermite
polynomials for the vertical displacement from the end nodes' displacements and slopes.

With xi = x / l_e in [0, 1] along an element of length l_e, the vertical displacement is
w = h1 w_a + h2 w'_a + h3 w_b + h4 w'_b, with the slopes w' = -r_y of the nodes' rotations
about the global Y axis (a rotation r_y lowers the +X side).
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def hermite_cubic(xi, le):
    """Cubic Hermite shape functions (h1, h2, h3, h4) of a beam element at xi.

    h1 = 1 - 3 xi^2 + 2 xi^3, h2 = l_e (xi - 2 xi^2 + xi^3), h3 = 3 xi^2 - 2 xi^3,
    h4 = l_e (xi^3 - xi^2): w = h1 w_a + h2 w'_a + h3 w_b + h4 w'_b.

    Parameters
    ----------
    xi : float
        Local coordinate x / l_e along the element [-], 0 at node a, 1 at node b.
    le : float
        Element length l_e [m].

    Returns
    -------
    h1, h2, h3, h4 : float
        Shape functions of the end displacements [-] (h1, h3) and of the end slopes [m]
        (h2, h4).

    References
    ----------
    Thesis 6.6.2, equation 6.31a (N_Z^e); the Hermite cubic of the Euler-Bernoulli beam
    element (Przemieniecki 1968, ch. 5).
    """
    xi2 = xi * xi
    xi3 = xi2 * xi
    return 1.0 - 3.0 * xi2 + 2.0 * xi3, le * (xi - 2.0 * xi2 + xi3), 3.0 * xi2 - 2.0 * xi3, le * (xi3 - xi2)


@njit(cache=True, inline="always", error_model="numpy")
def hermite_cubic_slope(xi, le):
    """Derivatives along the element (dh1/dx, dh2/dx, dh3/dx, dh4/dx) of the Hermite cubics.

    Parameters
    ----------
    xi : float
        Local coordinate x / l_e along the element [-].
    le : float
        Element length l_e [m].

    Returns
    -------
    g1, g2, g3, g4 : float
        dh1/dx, dh3/dx [1/m] and dh2/dx, dh4/dx [-] (see :func:`hermite_cubic`).

    References
    ----------
    Thesis 6.6.2, equation 6.33 (the slope dN_Z^e/dX of the deck under a moving tyre).
    """
    xi2 = xi * xi
    g1 = (6.0 * xi2 - 6.0 * xi) / le
    return g1, 1.0 - 4.0 * xi + 3.0 * xi2, -g1, 3.0 * xi2 - 2.0 * xi
