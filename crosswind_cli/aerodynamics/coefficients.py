"""Quasi-steady aerodynamic coefficients of the vehicle (thesis 4.3.3, equations 4.42 and 4.43).

The same cubic form holds the coefficients of the vehicle on the ground (Table 4.1) and on
the bridge deck (thesis 6.5, equation 6.27, Table 6.4).

A coefficient set holds, for each of S (side force), L (lift), P (pitch), Y (yaw) and R
(roll), the constants of a cubic in the yaw angle alpha_w, and optionally of its derivative
with respect to the incidence beta_w. The kernel receives them packed in a flat array.
"""

from __future__ import annotations

import math

import numpy as np

from ..config.models import COEFFICIENT_NAMES, CoefficientSet

ODD_IN_SIDE = ("S", "Y", "R")
"""Coefficients that change sign with the side the relative wind comes from."""


def pack_coefficients(cs: CoefficientSet) -> tuple[np.ndarray, np.ndarray, float, float, float]:
    """Flatten a coefficient set into the arrays the vehicle kernel takes.

    Parameters
    ----------
    cs : CoefficientSet
        The set: cubic constants of C_i(alpha_w) and, optionally, of C_i'(alpha_w) per
        coefficient S, L, P, Y, R, in its ``yaw_unit``.

    Returns
    -------
    coef, dcoef : numpy.ndarray
        Constants c0..c3 of C_i [-/yaw unit^k] and of C_i' [1/rad/yaw unit^k] for i in
        S, L, P, Y, R, in that order, shape (20,); the C_i' of a coefficient without
        ``beta_derivatives`` are zero.
    yaw_min, yaw_max : float
        Validity range of the fit [yaw unit]; the kernel clips alpha_w to it.
    yaw_scale : float
        Factor converting radians to the yaw unit of the polynomials: 180/pi for "deg",
        1 for "rad" [yaw unit/rad].

    References
    ----------
    Thesis 4.3.3, equations 4.42 and 4.43 (Table 4.1); 6.5, equation 6.27 (Table 6.4).
    """
    coef = np.zeros(20)
    dcoef = np.zeros(20)
    for k, name in enumerate(COEFFICIENT_NAMES):
        coef[4 * k : 4 * k + 4] = cs.coefficients[name]
        if name in cs.beta_derivatives:
            dcoef[4 * k : 4 * k + 4] = cs.beta_derivatives[name]
    scale = 180.0 / math.pi if cs.yaw_unit == "deg" else 1.0
    return coef, dcoef, float(cs.yaw_range[0]), float(cs.yaw_range[1]), scale


def evaluate_coefficients(cs: CoefficientSet, yaw, incidence=0.0) -> dict[str, np.ndarray]:
    """Coefficients C_i(alpha, beta) = C_i(alpha) + C_i'(alpha) beta (4.42), as the kernel uses them.

    C_i(alpha) = c0 + c1 alpha + c2 alpha^2 + c3 alpha^3 (4.43), with alpha_w clipped to the
    set's ``yaw_range`` before the polynomials are evaluated.

    Parameters
    ----------
    cs : CoefficientSet
        The set.
    yaw : array_like
        Yaw angle alpha_w in the set's ``yaw_unit`` [deg or rad]; clipped to ``yaw_range``.
    incidence : array_like
        Incidence beta_w [rad]; broadcast against ``yaw``.

    Returns
    -------
    dict of str to numpy.ndarray
        For each name, C_i(alpha, beta) [-] with the raw polynomial (key ``S``...) and, for
        the side-dependent S, Y, R, the value the kernel uses, C_i(alpha, beta) - c0, i.e.
        C_i(alpha) - C_i(0) plus the incidence term (key ``S_odd``...) [-].

    References
    ----------
    Thesis 4.3.3, equations 4.42 and 4.43.
    """
    a = np.clip(np.asarray(yaw, dtype=float), cs.yaw_range[0], cs.yaw_range[1])
    b = np.asarray(incidence, dtype=float)
    out: dict[str, np.ndarray] = {}
    for name in COEFFICIENT_NAMES:
        c = np.polynomial.polynomial.polyval(a, cs.coefficients[name])
        if name in cs.beta_derivatives:
            c = c + np.polynomial.polynomial.polyval(a, cs.beta_derivatives[name]) * b
        out[name] = c
        if name in ODD_IN_SIDE:
            out[name + "_odd"] = c - cs.coefficients[name][0]
    return out
