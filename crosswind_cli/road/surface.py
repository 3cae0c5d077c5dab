"""Road-height lookup for the vehicle's numba integration kernel (the contact height Z_g of
thesis 4.2.4, equation 4.20, on the roughness of 4.4).

`road_height` interpolates a `~crosswind_cli.road.roughness.RoadGrid` bilinearly at an
earth-frame position (X, Y) and returns the height and its two slopes. The road is periodic
along X with period nx dx (the generated profiles are periodic, thesis 4.4.1) and clamped
across it: beyond the first or last line the edge line's height is used.
"""

from __future__ import annotations

import math

from numba import njit

__all__ = ["road_height"]


@njit(cache=True, error_model="numpy")
def road_height(z, x0, dx, y0, dy, X, Y):
    """Bilinear road height and slopes at (X, Y).

    Parameters
    ----------
    z : numpy.ndarray
        Grid heights z[j, i] at X = x0 + i dx, Y = y0 + j dy [m], float64, shape (ny, nx).
    x0 : float
        X of the first column [m].
    dx : float
        Grid spacing along X [m].
    y0 : float
        Y of the first line [m].
    dy : float
        Spacing of the lines [m] (any positive value when ny == 1).
    X, Y : float
        Earth-frame position [m]; X wraps with period nx dx.

    Returns
    -------
    tuple of float
        (h [m], dh/dX [-], dh/dY [-]) of the bilinear interpolant; dh/dY is 0 outside the
        band of lines and when ny == 1; on a grid column dh/dX is the slope of the cell on
        its +X side.

    References
    ----------
    Thesis 4.2.4, equations 4.20 and 4.21 (the ground height Z_g under a tyre and its rate,
    from the slopes); 6.6.2, equation 6.32 (dZ_g/dX, dZ_g/dY); the road of 4.4.
    """
    ny = z.shape[0]
    nx = z.shape[1]
    u = (X - x0) / dx
    fu = math.floor(u)
    t = u - fu
    i0 = int(fu) % nx
    i1 = i0 + 1
    if i1 == nx:
        i1 = 0
    if ny == 1:
        a = z[0, i0]
        b = z[0, i1]
        return a + (b - a) * t, (b - a) / dx, 0.0
    v = (Y - y0) / dy
    inside = True
    if v <= 0.0:
        j0 = 0
        s = 0.0
        inside = False
    elif v >= ny - 1:
        j0 = ny - 2
        s = 1.0
        inside = False
    else:
        fv = math.floor(v)
        j0 = int(fv)
        s = v - fv
    a0 = z[j0, i0]
    b0 = z[j0, i1]
    a1 = z[j0 + 1, i0]
    b1 = z[j0 + 1, i1]
    h0 = a0 + (b0 - a0) * t
    h1 = a1 + (b1 - a1) * t
    h = h0 + (h1 - h0) * s
    dh_dx = ((b0 - a0) + ((b1 - a1) - (b0 - a0)) * s) / dx
    dh_dy = (h1 - h0) / dy if inside else 0.0
    return h, dh_dx, dh_dy
