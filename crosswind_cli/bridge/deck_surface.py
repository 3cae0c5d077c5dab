"""The displaced road surface of the bridge deck under a point (thesis 6.6.2, 6.29 to 6.31).

Bridge kinematics shared by the lorry's tyres (:mod:`crosswind_cli.vehicle.kernel`) and the
sprung-mass verification model (:mod:`crosswind_cli.coupling.sprung_mass`): the deck's
displacement and velocity at a point of the road surface, interpolated with the deck beam's
shape functions (:mod:`crosswind_cli.bridge.shape_functions`) from the nodal values of the
deck window around the vehicle (built by :func:`crosswind_cli.coupling.kernel.deck_window`
from the modal shapes and modal coordinates, columns ``W_*`` below).

It sits in ``bridge`` because ``vehicle`` imports it and must not import ``coupling``; the
window's column layout is defined here, with the kinematics that reads it, and
:mod:`crosswind_cli.vehicle.layout` passes it on.
"""

from __future__ import annotations

from numba import njit

from .shape_functions import hermite_cubic, hermite_cubic_slope

__all__ = ["N_WINDOW_COLS", "W_RX", "W_RY", "W_UY", "W_UZ", "W_VRX", "W_VRY", "W_VUY", "W_VUZ", "deck_surface"]

# columns of the deck window: a node's uy, uz [m], rx, ry [rad] in the deck's axes at the
# stage time, and their rates [m/s, rad/s]
W_UY, W_UZ, W_RX, W_RY, W_VUY, W_VUZ, W_VRX, W_VRY = 0, 1, 2, 3, 4, 5, 6, 7
N_WINDOW_COLS = 8


@njit(cache=True, error_model="numpy")
def deck_surface(wx, win, xd, yd, dz):
    """Deck motion at a point of the road surface from the nodal values around it.

    Parameters
    ----------
    wx : ndarray (n,)
        Positions along the deck of the window's nodes [m], increasing.
    win : ndarray (n, 8)
        Their uy, uz [m], rx, ry [rad] and the rates of these [m/s, rad/s] (columns
        ``W_*``).
    xd, yd : float
        Point along the deck [m] and laterally from its axis [m] (Y of the deck's axes).
    dz : float
        Height of the road surface above the deck's axis [m].

    Returns
    -------
    found : bool
        False when the point lies outside the window (no deck contribution); then all the
        other values are zero.
    zb, dzb_dx, dzb_dy, dzb_dt : float
        Vertical displacement of the surface Z_bc + Y theta_X (6.29, 6.30) [m], its slopes
        along and across the deck [-] and its rate at the fixed point [m/s].
    vdy : float
        Lateral velocity of the surface point u_y' - d_z theta_X' (6.34b) [m/s].

    Notes
    -----
    On the element [x_k, x_k+1] of length l_e holding the point, xi = (x_d - x_k) / l_e.
    The vertical displacement of the axis is the beam's cubic Hermite interpolation of the
    two end nodes' uz and slope -ry (6.31a); the rotation rx and the lateral displacement
    are interpolated linearly (6.31b). A rotation rx about the axis moves a point at
    (yd, dz) by (-dz rx, yd rx). The rates interpolate the nodal rates the same way.
    """
    n = wx.shape[0]
    if n < 2 or xd < wx[0] or xd > wx[n - 1]:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0
    k = 0
    while k < n - 2 and xd > wx[k + 1]:
        k += 1
    le = wx[k + 1] - wx[k]
    xi = (xd - wx[k]) / le
    h1, h2, h3, h4 = hermite_cubic(xi, le)
    g1, g2, g3, g4 = hermite_cubic_slope(xi, le)
    a = win[k]
    b = win[k + 1]
    uz = h1 * a[W_UZ] - h2 * a[W_RY] + h3 * b[W_UZ] - h4 * b[W_RY]
    duz = g1 * a[W_UZ] - g2 * a[W_RY] + g3 * b[W_UZ] - g4 * b[W_RY]
    vuz = h1 * a[W_VUZ] - h2 * a[W_VRY] + h3 * b[W_VUZ] - h4 * b[W_VRY]
    rx = (1.0 - xi) * a[W_RX] + xi * b[W_RX]
    drx = (b[W_RX] - a[W_RX]) / le
    vrx = (1.0 - xi) * a[W_VRX] + xi * b[W_VRX]
    vuy = (1.0 - xi) * a[W_VUY] + xi * b[W_VUY]
    return True, uz + yd * rx, duz + yd * drx, rx, vuz + yd * vrx, vuy - dz * vrx
