"""The displaced road surface of the bridge deck under a point (thesis 6.6.2, 6.29 to 6.31).

Bridge kinematics shared by the lorry's tyres (:mod:`crosswind_cli.vehicle.kernel`) and the
sprung-mass verification model (:mod:`crosswind_cli.coupling.sprung_mass`): the deck's
displacement and velocity at a point of the road surface, interpolated with the deck beam's
shape functions (:mod:`crosswind_cli.bridge.shape_functions`) from the nodal values of the
deck window around the vehicle (built by :func:`crosswind_cli.coupling.kernel.deck_window`
from the modal shapes and modal coordinates, columns ``W_*`` below; the vehicle's kernel adds
the nodes' positions, ``W_X``, for the surface window it reads).

It sits in ``bridge`` because ``vehicle`` imports it and must not import ``coupling``; the
window's column layout is defined here, with the kinematics that reads it, and
:mod:`crosswind_cli.vehicle.layout` passes it on.
"""

from __future__ import annotations

from numba import njit

from .shape_functions import hermite_cubic, hermite_cubic_slope

__all__ = ["N_SURFACE_COLS", "N_WINDOW_COLS", "W_RX", "W_RY", "W_UY", "W_UZ", "W_VRX", "W_VRY", "W_VUY", "W_VUZ",
           "W_X", "deck_surface"]

# columns of the deck window: a node's uy, uz [m], rx, ry [rad] in the deck's axes at the
# stage time, and their rates [m/s, rad/s]
W_UY, W_UZ, W_RX, W_RY, W_VUY, W_VUZ, W_VRX, W_VRY = 0, 1, 2, 3, 4, 5, 6, 7
N_WINDOW_COLS = 8
# the surface window (what deck_surface reads): those columns and the node's position along
# the deck [m]
W_X = 8
N_SURFACE_COLS = 9


@njit(cache=True, inline="always", error_model="numpy")
def deck_surface(win, n, xd, yd, dz):
    """Deck motion at a point of the road surface from the nodal values around it.

    Parameters
    ----------
    win : ndarray (m, 9), m >= 2
        The surface window: rows 0 .. n - 1 hold the nodes' uy, uz [m], rx, ry [rad], the
        rates of these [m/s, rad/s] and their positions along the deck [m], increasing
        (columns ``W_*``); it has at least two rows whatever ``n`` (the rows beyond ``n``
        are read and ignored).
    n : int
        Number of nodes in the window (0 on the ground).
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

    The two nodes' values are read whether or not the point is on the window (the first two
    rows when it is not): inlined in a kernel, the window's last use then lies on every
    path, and numba's reference counting of it is pruned (see ``vehicle.kernel``).
    """
    last = n - 1 if n >= 2 else 1
    found = n >= 2 and not (xd < win[0, W_X] or xd > win[last, W_X])
    k = 0
    if found:
        while k < n - 2 and xd > win[k + 1, W_X]:
            k += 1
    xa = win[k, W_X]
    xb = win[k + 1, W_X]
    uz_a = win[k, W_UZ]
    ry_a = win[k, W_RY]
    rx_a = win[k, W_RX]
    vuy_a = win[k, W_VUY]
    vuz_a = win[k, W_VUZ]
    vrx_a = win[k, W_VRX]
    vry_a = win[k, W_VRY]
    uz_b = win[k + 1, W_UZ]
    ry_b = win[k + 1, W_RY]
    rx_b = win[k + 1, W_RX]
    vuy_b = win[k + 1, W_VUY]
    vuz_b = win[k + 1, W_VUZ]
    vrx_b = win[k + 1, W_VRX]
    vry_b = win[k + 1, W_VRY]
    zb = 0.0
    dzb_dx = 0.0
    dzb_dy = 0.0
    dzb_dt = 0.0
    vdy = 0.0
    if found:
        le = xb - xa
        xi = (xd - xa) / le
        h1, h2, h3, h4 = hermite_cubic(xi, le)
        g1, g2, g3, g4 = hermite_cubic_slope(xi, le)
        uz = h1 * uz_a - h2 * ry_a + h3 * uz_b - h4 * ry_b
        duz = g1 * uz_a - g2 * ry_a + g3 * uz_b - g4 * ry_b
        vuz = h1 * vuz_a - h2 * vry_a + h3 * vuz_b - h4 * vry_b
        rx = (1.0 - xi) * rx_a + xi * rx_b
        drx = (rx_b - rx_a) / le
        vrx = (1.0 - xi) * vrx_a + xi * vrx_b
        vuy = (1.0 - xi) * vuy_a + xi * vuy_b
        zb = uz + yd * rx
        dzb_dx = duz + yd * drx
        dzb_dy = rx
        dzb_dt = vuz + yd * vrx
        vdy = vuy - dz * vrx
    return found, zb, dzb_dx, dzb_dy, dzb_dt, vdy
