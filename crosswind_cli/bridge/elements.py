"""Element matrices of the bridge finite-element model (thesis 6.3).

The deck, towers and piers are spatial Euler-Bernoulli beams with six DOFs per node; the stay
cables are bars (trusses) with the three translations per node (thesis 6.3, after Xu and Xia
2012). All quantities are SI: N, m, kg, s, Pa.

Conventions
-----------
Node DOF order (local and global): ``ux, uy, uz, rx, ry, rz`` (translations [m], rotations
[rad], right-handed). A beam element runs from node i to node j; its local ``x`` axis points
from i to j, ``y`` and ``z`` are the principal axes of the cross-section. ``Iz`` resists
bending in the local x-y plane (displacement ``uy``, rotation ``rz``), ``Iy`` bending in the
x-z plane (``uz``, ``ry``). The 12 element DOFs are node i's six followed by node j's six.

Sources
-------
- Przemieniecki, J. S. (1968). *Theory of Matrix Structural Analysis*. McGraw-Hill:
  stiffness of the pin-jointed bar and of the 3-D beam element (ch. 5, with the shear
  deformation parameter set to zero), their consistent mass matrices (ch. 11; the rotary
  inertia of bending is left out, Euler-Bernoulli), geometric stiffness (ch. 15).
- McGuire, W., Gallagher, R. H. and Ziemian, R. D. (2000). *Matrix Structural Analysis*,
  2nd ed. Wiley: 3-D frame element stiffness (ch. 4), transformation to global axes with
  a reference vector fixing the principal axes (ch. 5), geometric stiffness of a truss
  element (ch. 9).
(Chapters are cited rather than equation numbers; the matrices are written out in the
docstrings below.)
- Hinton, E., Rock, T. and Zienkiewicz, O. C. (1976). A note on mass lumping and related
  processes in the finite element method. *Earthq. Eng. Struct. Dyn.* 4, 245-249 (HRZ
  lumping, used for the lumped beam mass).
- Ernst, H. J. (1965). Der E-Modul von Seilen unter Berücksichtigung des Durchhanges.
  *Der Bauingenieur* 40(2), 52-55 (equivalent modulus of a sagging cable).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "DOF_NAMES",
    "bar_mass_global",
    "bar_stiffness_global",
    "beam_local_axes",
    "beam_mass_local",
    "beam_stiffness_local",
    "beam_transformation",
    "default_reference",
    "ernst_modulus",
    "geometric_stiffness_bar",
]

DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")

# local DOF indices of the two bending planes: (v_i, rz_i, v_j, rz_j) and (w_i, ry_i, w_j, ry_j)
_XY = np.array([1, 5, 7, 11])
_XZ = np.array([2, 4, 8, 10])
# sign flip mapping the x-y bending matrices onto the x-z plane (ry = -dw/dx, rz = +dv/dx)
_S_XZ = np.array([1.0, -1.0, 1.0, -1.0])

# fraction of the element mass used as the lumped bending rotary inertia, times L^2 (HRZ)
HRZ_ROTARY_FACTOR = 1.0 / 78.0

# |e x Z| below which an element counts as vertical and the default reference becomes X
_VERTICAL_TOL = 1e-6


def _as_batch(*args):
    arrs = np.broadcast_arrays(*[np.asarray(a, dtype=float) for a in args])
    return [np.atleast_1d(a) for a in arrs]


def _hermite_stiffness(EI, L):
    """(n, 4, 4) x-y bending stiffness for (v_i, rz_i, v_j, rz_j); EI [N m^2], L [m]."""
    c = EI / L**3
    k = np.empty(EI.shape + (4, 4))
    k[:, 0] = np.stack([12 * c, 6 * L * c, -12 * c, 6 * L * c], axis=-1)
    k[:, 1] = np.stack([6 * L * c, 4 * L**2 * c, -6 * L * c, 2 * L**2 * c], axis=-1)
    k[:, 2] = np.stack([-12 * c, -6 * L * c, 12 * c, -6 * L * c], axis=-1)
    k[:, 3] = np.stack([6 * L * c, 2 * L**2 * c, -6 * L * c, 4 * L**2 * c], axis=-1)
    return k


def _hermite_mass(m, L):
    """(n, 4, 4) consistent x-y bending mass for (v_i, rz_i, v_j, rz_j); m [kg/m], L [m]."""
    c = m * L / 420.0
    k = np.empty(m.shape + (4, 4))
    k[:, 0] = np.stack([156 * c, 22 * L * c, 54 * c, -13 * L * c], axis=-1)
    k[:, 1] = np.stack([22 * L * c, 4 * L**2 * c, 13 * L * c, -3 * L**2 * c], axis=-1)
    k[:, 2] = np.stack([54 * c, 13 * L * c, 156 * c, -22 * L * c], axis=-1)
    k[:, 3] = np.stack([-13 * L * c, -3 * L**2 * c, -22 * L * c, 4 * L**2 * c], axis=-1)
    return k


def _rod(c):
    """(n, 2, 2) two-node rod matrix c [[1, -1], [-1, 1]]."""
    k = np.empty(c.shape + (2, 2))
    k[:, 0, 0] = k[:, 1, 1] = c
    k[:, 0, 1] = k[:, 1, 0] = -c
    return k


def _place(out, block, idx):
    out[:, idx[:, None], idx[None, :]] += block


def beam_stiffness_local_batch(E, G, A, Iy, Iz, J, L):
    """Vectorised :func:`beam_stiffness_local` for n elements at once.

    Parameters
    ----------
    E, G, A, Iy, Iz, J, L : float or array_like
        As in :func:`beam_stiffness_local` ([Pa], [Pa], [m^2], [m^4], [m^4], [m^4], [m]),
        broadcast against each other to n elements.

    Returns
    -------
    ndarray (n, 12, 12)
        Local stiffness matrices [N/m, N, N m/rad].

    Raises
    ------
    ValueError
        If a length is not positive.

    References
    ----------
    Thesis 6.3; Przemieniecki (1968, ch. 5).
    """
    E, G, A, Iy, Iz, J, L = _as_batch(E, G, A, Iy, Iz, J, L)
    if np.any(L <= 0):
        raise ValueError("beam length must be positive")
    k = np.zeros(L.shape + (12, 12))
    _place(k, _rod(E * A / L), np.array([0, 6]))
    _place(k, _rod(G * J / L), np.array([3, 9]))
    _place(k, _hermite_stiffness(E * Iz, L), _XY)
    _place(k, _S_XZ[:, None] * _hermite_stiffness(E * Iy, L) * _S_XZ[None, :], _XZ)
    return k


def beam_stiffness_local(E, G, A, Iy, Iz, J, L):
    """Stiffness matrix of a 3-D Euler-Bernoulli beam in its local axes.

    Przemieniecki (1968, ch. 5) with shear deformation neglected; McGuire, Gallagher and
    Ziemian (2000, ch. 4). Axial ``EA/L``, St Venant torsion ``GJ/L``, and in each
    bending plane the Hermite-cubic matrix ``EI/L^3 [12, 6L, -12, 6L; 6L, 4L^2, -6L, 2L^2;
    ...]`` (x-y plane with ``Iz`` on ``uy, rz``; x-z plane with ``Iy`` on ``uz, ry``, where
    the signs of the coupling terms flip because ``ry = -duz/dx``).

    Parameters
    ----------
    E : float
        Young's modulus [Pa].
    G : float
        Shear modulus [Pa].
    A : float
        Cross-section area [m^2].
    Iy, Iz : float
        Second moments of area about the local y and z axes [m^4]; ``Iz`` governs bending
        in the local x-y plane, ``Iy`` in the x-z plane.
    J : float
        St Venant torsion constant [m^4].
    L : float
        Element length [m].

    Returns
    -------
    ndarray (12, 12)
        Symmetric stiffness [N/m, N, N m/rad] on ``(ux, uy, uz, rx, ry, rz)_i, (...)_j``.

    Raises
    ------
    ValueError
        If ``L`` is not positive.

    References
    ----------
    Thesis 6.3 (spatial beam elements, six DOFs per node); Przemieniecki, J. S. (1968).
    *Theory of Matrix Structural Analysis*, ch. 5; McGuire, Gallagher and Ziemian (2000),
    *Matrix Structural Analysis*, ch. 4.
    """
    return beam_stiffness_local_batch(E, G, A, Iy, Iz, J, L)[0]


def beam_mass_local_batch(rho_A, rho_J, L, lumped=False):
    """Vectorised :func:`beam_mass_local` for n elements at once.

    Parameters
    ----------
    rho_A, rho_J, L : float or array_like
        Mass per length [kg/m], polar mass moment per length [kg m^2/m] and length [m],
        broadcast against each other to n elements.
    lumped : bool
        Diagonal (HRZ) lumped mass instead of the consistent one.

    Returns
    -------
    ndarray (n, 12, 12)
        Local mass matrices [kg, kg m, kg m^2].

    Raises
    ------
    ValueError
        If a length is not positive.

    References
    ----------
    Thesis 6.3; Przemieniecki (1968, ch. 11); Hinton, Rock and Zienkiewicz (1976).
    """
    rho_A, rho_J, L = _as_batch(rho_A, rho_J, L)
    if np.any(L <= 0):
        raise ValueError("beam length must be positive")
    m = np.zeros(L.shape + (12, 12))
    if lumped:
        half = 0.5 * rho_A * L
        rot = HRZ_ROTARY_FACTOR * rho_A * L**3
        for d in (0, 1, 2, 6, 7, 8):
            m[:, d, d] = half
        m[:, 3, 3] = m[:, 9, 9] = 0.5 * rho_J * L
        for d in (4, 5, 10, 11):
            m[:, d, d] = rot
        return m
    rod = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6.0
    m[:, np.array([0, 6])[:, None], np.array([0, 6])[None, :]] = (rho_A * L)[:, None, None] * rod
    m[:, np.array([3, 9])[:, None], np.array([3, 9])[None, :]] = (rho_J * L)[:, None, None] * rod
    _place(m, _hermite_mass(rho_A, L), _XY)
    _place(m, _S_XZ[:, None] * _hermite_mass(rho_A, L) * _S_XZ[None, :], _XZ)
    return m


def beam_mass_local(rho_A, rho_J, L, lumped=False):
    """Mass matrix of a 3-D beam in its local axes, consistent or lumped.

    Consistent (Przemieniecki 1968, ch. 11, without the rotary inertia of bending): axial
    and torsional ``c L/6 [2, 1; 1, 2]`` with ``c = rho_A`` and ``c = rho_J``, and per bending
    plane ``rho_A L/420 [156, 22L, 54, -13L; 22L, 4L^2, 13L, -3L^2; 54, 13L, 156, -22L;
    -13L, -3L^2, -22L, 4L^2]`` (signs of the rotation couplings flipped in the x-z plane).

    Lumped (HRZ diagonal scaling, Hinton, Rock and Zienkiewicz 1976): half the mass
    ``rho_A L/2`` on each node's three translations, half the polar inertia ``rho_J L/2`` on
    each ``rx``, and on the bending rotations ``ry, rz`` the HRZ value ``rho_A L^3/78`` (the
    consistent diagonal ``4 L^2 rho_A L/420`` scaled by ``420/312`` so that the translational
    diagonal sums to the element mass). This bending term is small (it vanishes as ``L^3``
    under refinement) but non-zero, so the lumped mass matrix stays positive definite.

    Parameters
    ----------
    rho_A : float
        Mass per unit length [kg/m] (density times area plus any non-structural mass).
    rho_J : float
        Polar mass moment of inertia per unit length about the element axis [kg m^2/m].
        For a bridge deck this is the whole cross-section's mass moment (including
        non-structural mass), much larger than density times the torsion constant J.
    L : float
        Element length [m].
    lumped : bool
        Diagonal (HRZ) lumped mass instead of the consistent one.

    Returns
    -------
    ndarray (12, 12)
        Symmetric mass matrix [kg, kg m, kg m^2].

    Raises
    ------
    ValueError
        If ``L`` is not positive.

    References
    ----------
    Thesis 6.3 (lumped or consistent mass); Przemieniecki, J. S. (1968). *Theory of Matrix
    Structural Analysis*, ch. 11; Hinton, E., Rock, T. and Zienkiewicz, O. C. (1976).
    *Earthq. Eng. Struct. Dyn.* 4, 245-249 (HRZ lumping).
    """
    return beam_mass_local_batch(rho_A, rho_J, L, lumped)[0]


def default_reference(xi, xj):
    """Default reference vector of a beam: global Z, or global X for a vertical element.

    With the global Z reference a horizontal element gets its local y axis vertical (up),
    so ``Iz`` is the vertical-bending inertia of a deck; a vertical element (tower, pier)
    gets local y along global X.

    Parameters
    ----------
    xi, xj : array_like (3,) or (n, 3)
        Global coordinates of the end nodes [m].

    Returns
    -------
    ndarray (3,) or (n, 3)
        Unit reference vector(s) [-] in global components.
    """
    e = np.asarray(xj, dtype=float) - np.asarray(xi, dtype=float)
    e = e / np.linalg.norm(e, axis=-1, keepdims=True)
    vertical = np.linalg.norm(np.cross(e, [0.0, 0.0, 1.0]), axis=-1) < _VERTICAL_TOL
    return np.where(vertical[..., None], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0])


def beam_local_axes_batch(xi, xj, ref=None):
    """Vectorised :func:`beam_local_axes` for n elements at once.

    Parameters
    ----------
    xi, xj : array_like (n, 3)
        Global coordinates of the end nodes [m].
    ref : array_like (n, 3) or (3,), optional
        Reference vectors; a zero row, or None for all, selects :func:`default_reference`.

    Returns
    -------
    R : ndarray (n, 3, 3)
        Rows are the local x, y, z unit vectors in global components.
    L : ndarray (n,)
        Element lengths [m].

    Raises
    ------
    ValueError
        On an element of zero length or a reference vector parallel to the element axis.
    """
    xi = np.atleast_2d(np.asarray(xi, dtype=float))
    xj = np.atleast_2d(np.asarray(xj, dtype=float))
    d = xj - xi
    L = np.linalg.norm(d, axis=1)
    if np.any(L <= 0):
        raise ValueError("element of zero length")
    ex = d / L[:, None]
    if ref is None:
        ref = default_reference(xi, xj)
    ref = np.broadcast_to(np.asarray(ref, dtype=float), ex.shape).copy()
    unset = np.linalg.norm(ref, axis=1) == 0
    if np.any(unset):
        ref[unset] = default_reference(xi[unset], xj[unset])
    ref = ref / np.linalg.norm(ref, axis=1, keepdims=True)
    y = ref - np.sum(ref * ex, axis=1, keepdims=True) * ex
    ny = np.linalg.norm(y, axis=1)
    if np.any(ny < 1e-8):
        bad = np.flatnonzero(ny < 1e-8)
        raise ValueError(f"reference vector parallel to the element axis (elements {bad.tolist()})")
    ey = y / ny[:, None]
    ez = np.cross(ex, ey)
    return np.stack([ex, ey, ez], axis=1), L


def beam_local_axes(xi, xj, ref=None):
    """Local unit axes of a beam (McGuire, Gallagher and Ziemian 2000, ch. 5).

    ``x = (xj - xi)/|xj - xi|``; ``y`` is the component of ``ref`` perpendicular to ``x``,
    normalised (so y lies in the plane of x and ref); ``z = x cross y``.

    Parameters
    ----------
    xi, xj : array_like (3,)
        Global coordinates of the end nodes [m].
    ref : array_like (3,), optional
        Global reference vector, not parallel to the element; default
        :func:`default_reference`.

    Returns
    -------
    R : ndarray (3, 3)
        Rows are the local x, y, z unit vectors in global components (``u_local = R u_global``).
    L : float
        Element length [m].

    Raises
    ------
    ValueError
        On an element of zero length or a reference vector parallel to the element axis.

    References
    ----------
    McGuire, W., Gallagher, R. H. and Ziemian, R. D. (2000). *Matrix Structural Analysis*,
    2nd ed., ch. 5.
    """
    R, L = beam_local_axes_batch(xi, xj, None if ref is None else np.atleast_2d(ref))
    return R[0], float(L[0])


def beam_transformation(xi, xj, ref=None):
    """12 x 12 rotation from the element's local axes to the global axes.

    ``u_global = T @ u_local`` for the 12 element DOFs, ``T = blockdiag(R^T, R^T, R^T, R^T)``
    with ``R`` from :func:`beam_local_axes` (McGuire, Gallagher and Ziemian 2000, ch. 5,
    whose transformation matrix, global to local, is ``T^T``). Element matrices transform as
    ``K_global = T @ K_local @ T.T`` (likewise the mass).

    Parameters
    ----------
    xi, xj : array_like (3,)
        Global coordinates of node i and node j [m].
    ref : array_like (3,), optional
        Global vector, not parallel to the element, defining the local x-y plane (local y
        lies in the plane of x and ``ref``, perpendicular to x). Default: global Z, or
        global X for a vertical element (:func:`default_reference`).

    Returns
    -------
    ndarray (12, 12)
        Orthogonal matrix, local to global [-].

    Raises
    ------
    ValueError
        On an element of zero length or a reference vector parallel to the element axis.

    References
    ----------
    Thesis 6.3 (element matrices assembled in the global system); McGuire, Gallagher and
    Ziemian (2000, ch. 5).
    """
    R, _ = beam_local_axes(xi, xj, ref)
    return np.kron(np.eye(4), R.T)


def _bar_geometry(xi, xj):
    d = np.asarray(xj, dtype=float) - np.asarray(xi, dtype=float)
    L = float(np.linalg.norm(d))
    if L <= 0:
        raise ValueError("bar of zero length")
    return d / L, L


def bar_stiffness_global(E, A, xi, xj):
    """Elastic stiffness of a bar (truss, cable) with three translations per node, global axes.

    Przemieniecki (1968, ch. 5) rotated to global axes:
    ``EA/L [e e^T, -e e^T; -e e^T, e e^T]``, ``e`` the unit vector from node i to j.

    Parameters
    ----------
    E : float
        Young's modulus [Pa]; for a stay cable the equivalent :func:`ernst_modulus`.
    A : float
        Cross-section area [m^2].
    xi, xj : array_like (3,)
        End-node coordinates [m].

    Returns
    -------
    ndarray (6, 6)
        Stiffness [N/m] on ``(ux, uy, uz)_i, (ux, uy, uz)_j``.

    Raises
    ------
    ValueError
        If the bar has zero length.

    References
    ----------
    Thesis 6.3 (bar elements of the cables); Przemieniecki, J. S. (1968). *Theory of Matrix
    Structural Analysis*, ch. 5.
    """
    e, L = _bar_geometry(xi, xj)
    k = E * A / L * np.outer(e, e)
    return np.block([[k, -k], [-k, k]])


def geometric_stiffness_bar(N, xi, xj):
    """Geometric (stress) stiffness of a bar carrying the axial force N, global axes.

    McGuire, Gallagher and Ziemian (2000, ch. 9; Przemieniecki 1968, ch. 15):
    ``N/L [P, -P; -P, P]`` with ``P = I - e e^T`` the projector onto the plane normal to the
    bar. It gives a tensioned cable or string its lateral stiffness (a taut string of bars
    vibrates at ``n/(2 L) sqrt(N/rho_A)``), the alternative to the Ernst modulus for the
    dead-load tension of the stays.

    Parameters
    ----------
    N : float
        Axial force [N], positive in tension.
    xi, xj : array_like (3,)
        End-node coordinates [m].

    Returns
    -------
    ndarray (6, 6)
        Geometric stiffness [N/m] on ``(ux, uy, uz)_i, (ux, uy, uz)_j``.

    Raises
    ------
    ValueError
        If the bar has zero length.

    References
    ----------
    McGuire, W., Gallagher, R. H. and Ziemian, R. D. (2000). *Matrix Structural Analysis*,
    2nd ed., ch. 9; Przemieniecki, J. S. (1968), ch. 15.
    """
    e, L = _bar_geometry(xi, xj)
    p = N / L * (np.eye(3) - np.outer(e, e))
    return np.block([[p, -p], [-p, p]])


def bar_mass_global(rho_A, L, lumped=True):
    """Mass of a bar with three translations per node (invariant under rotation).

    Lumped: ``rho_A L/2`` on each translation. Consistent (linear shape functions in all
    three directions, Przemieniecki 1968, ch. 11): ``rho_A L/6 [2 I, I; I, 2 I]``.

    Parameters
    ----------
    rho_A : float
        Mass per unit length [kg/m].
    L : float
        Bar length [m].
    lumped : bool
        Lumped (default) or consistent mass.

    Returns
    -------
    ndarray (6, 6)
        Mass [kg] on ``(ux, uy, uz)_i, (ux, uy, uz)_j``.

    Raises
    ------
    ValueError
        If ``L`` is not positive.

    References
    ----------
    Thesis 6.3 (lumped or consistent mass); Przemieniecki, J. S. (1968). *Theory of Matrix
    Structural Analysis*, ch. 11.
    """
    if L <= 0:
        raise ValueError("bar length must be positive")
    if lumped:
        return 0.5 * rho_A * L * np.eye(6)
    eye = np.eye(3)
    return rho_A * L / 6.0 * np.block([[2 * eye, eye], [eye, 2 * eye]])


def ernst_modulus(E, sigma, gamma_w, l_h):
    """Equivalent (tangent) modulus of a sagging stay cable (Ernst 1965).

    ``E_eq = E / (1 + (gamma_w l_h)^2 E / (12 sigma^3))``: the chord stiffness of a
    parabolic cable, combining the elastic stretch with the straightening of its sag. It
    tends to ``E`` for a highly stressed or weightless cable and falls quickly for long,
    slack stays.

    Parameters
    ----------
    E : float or array_like
        Young's modulus of the cable steel [Pa].
    sigma : float or array_like
        Tensile stress in the cable [Pa], > 0.
    gamma_w : float or array_like
        Weight of the cable per unit volume [N/m^3] (about 77e3 for steel strands; more
        when the sheathing is counted in the weight but not in the area).
    l_h : float or array_like
        Horizontal projection of the cable chord [m].

    Returns
    -------
    float or ndarray
        Equivalent modulus [Pa].

    Raises
    ------
    ValueError
        If a stress is not positive.

    References
    ----------
    Ernst, H. J. (1965). Der E-Modul von Seilen unter Berücksichtigung des Durchhanges.
    *Der Bauingenieur* 40(2), 52-55.
    """
    sigma = np.asarray(sigma, dtype=float)
    if np.any(sigma <= 0):
        raise ValueError("the cable stress must be positive (tension)")
    E = np.asarray(E, dtype=float)
    out = E / (1.0 + (np.asarray(gamma_w, dtype=float) * np.asarray(l_h, dtype=float)) ** 2 * E
               / (12.0 * sigma**3))
    return out[()] if out.ndim == 0 else out
