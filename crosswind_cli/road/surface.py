"""Road-height lookup for the vehicle's numba integration kernel (the contact height Z_g of
thesis 4.2.4, equation 4.20, on the roughness of 4.4).

`road_height` interpolates a `~crosswind_cli.road.roughness.RoadGrid` bilinearly at an
earth-frame position (X, Y) and returns the height and its two slopes. The road is periodic
along X with period nx dx (the generated profiles are periodic, thesis 4.4.1) and clamped
across it: beyond the first or last line the edge line's height is used.
"""

from __future__ import annotations

from numba import njit

__all__ = ["road_height"]


@njit(cache=True, inline="always", error_model="numpy")
def _floor(x):
    """floor(x) as an integer, exactly as ``math.floor`` for |x| < 2**63 (which numba compiles
    to a call into the C library; this is two instructions)."""
    k = int(x)
    if k > x:
        k -= 1
    return k


@njit(cache=True, inline="always", error_model="numpy")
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

    Notes
    -----
    Inlined into the vehicle kernel: the four heights are read on every path (a single line
    reads its two twice), so that the grid's last use lies on every path and numba's
    reference counting of it is pruned (see ``vehicle.kernel``).

    References
    ----------
    Thesis 4.2.4, equations 4.20 and 4.21 (the ground height Z_g under a tyre and its rate,
    from the slopes); 6.6.2, equation 6.32 (dZ_g/dX, dZ_g/dY); the road of 4.4.
    """
    ny = z.shape[0]
    nx = z.shape[1]
    u = (X - x0) / dx
    fu = _floor(u)
    t = u - fu
    # the column, periodic: the remainder (an integer division) only off the first period
    i0 = fu if 0 <= fu < nx else fu % nx
    i1 = i0 + 1
    if i1 == nx:
        i1 = 0
    j0 = 0
    j1 = 0
    s = 0.0
    inside = True
    if ny > 1:
        v = (Y - y0) / dy
        if v <= 0.0:
            j0 = 0
            s = 0.0
            inside = False
        elif v >= ny - 1:
            j0 = ny - 2
            s = 1.0
            inside = False
        else:
            fv = _floor(v)
            j0 = int(fv)
            s = v - fv
        j1 = j0 + 1
    a0 = z[j0, i0]
    b0 = z[j0, i1]
    a1 = z[j1, i0]
    b1 = z[j1, i1]
    if ny == 1:
        h = a0 + (b0 - a0) * t
        dh_dx = (b0 - a0) / dx
        dh_dy = 0.0
    else:
        h0 = a0 + (b0 - a0) * t
        h1 = a1 + (b1 - a1) * t
        h = h0 + (h1 - h0) * s
        dh_dx = ((b0 - a0) + ((b1 - a1) - (b0 - a0)) * s) / dx
        dh_dy = (h1 - h0) / dy if inside else 0.0
    return h, dh_dx, dh_dy
