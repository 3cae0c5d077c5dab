"""Shape functions of the deck's beam elements (thesis 6.31): cubic Hermite polynomials for
the vertical displacement from the end nodes' displacements and slopes.

With xi = x / l_e in [0, 1] along an element of length l_e, the vertical displacement is
w = h1 w_a + h2 w'_a + h3 w_b + h4 w'_b, with the slopes w' = -r_y of the nodes' rotations
about the global Y axis (a rotation r_y lowers the +X side).
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, inline="always", error_model="numpy")
def hermite_cubic(xi, le):
    """(h1, h2, h3, h4) at xi for an element of length ``le`` [m]; h2, h4 in metres."""
    xi2 = xi * xi
    xi3 = xi2 * xi
    return 1.0 - 3.0 * xi2 + 2.0 * xi3, le * (xi - 2.0 * xi2 + xi3), 3.0 * xi2 - 2.0 * xi3, le * (xi3 - xi2)


@njit(cache=True, inline="always", error_model="numpy")
def hermite_cubic_slope(xi, le):
    """(dh1/dx, dh2/dx, dh3/dx, dh4/dx) at xi [1/m, -, 1/m, -]."""
    xi2 = xi * xi
    g1 = (6.0 * xi2 - 6.0 * xi) / le
    return g1, 1.0 - 4.0 * xi + 3.0 * xi2, -g1, 3.0 * xi2 - 2.0 * xi
