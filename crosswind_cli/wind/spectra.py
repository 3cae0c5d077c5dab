"""Atmospheric turbulence spectra (thesis 4.3.1, equations 4.34 and 4.35) and coherence (4.31).

All spectra are one-sided in frequency n [Hz]: the variance is the integral of S(n) over
n > 0. The reduced frequency is f = n z / U(z); u* = K U(z) / ln(z / z0) (4.34c).
"""

from __future__ import annotations

import math

import numpy as np


def friction_velocity(mean_speed: float, height: float, roughness_length: float, von_karman: float = 0.4) -> float:
    """Shear velocity u* = K U(z) / ln(z / z0) [m/s] (thesis 4.34c, the log law).

    Parameters
    ----------
    mean_speed : float
        Mean wind speed U(z) at ``height`` [m/s].
    height : float
        Height z above the ground [m].
    roughness_length : float
        Terrain roughness length z0 [m].
    von_karman : float
        Von Karman constant K [-].

    Returns
    -------
    float
        u* [m/s].

    Raises
    ------
    ValueError
        If ``height`` does not exceed ``roughness_length``.

    References
    ----------
    Thesis 4.3.1, equation 4.34c.
    """
    if height <= roughness_length:
        raise ValueError(f"height {height} m must exceed the roughness length {roughness_length} m")
    return von_karman * mean_speed / math.log(height / roughness_length)


def kaimal(n, height: float, mean_speed: float, u_star: float):
    """Kaimal spectrum of the longitudinal fluctuation, n S(n) / u*^2 = 200 f / (1 + 50 f)^(5/3)
    (Kaimal et al. 1972; thesis 4.34a) [m^2/s^2 per Hz]. Variance 6 u*^2.

    One-sided in n, with the reduced frequency f = n z / U(z) (4.34b).

    Parameters
    ----------
    n : float or array_like
        Frequency [Hz].
    height : float
        Height z [m].
    mean_speed : float
        Mean wind speed U(z) [m/s].
    u_star : float
        Shear velocity u* [m/s] (`friction_velocity`).

    Returns
    -------
    numpy.ndarray
        S(n) [m^2/s^2 per Hz], same shape as ``n``; 0 for n <= 0.

    References
    ----------
    Thesis 4.3.1, equations 4.34a and 4.34b; Kaimal spectrum (Kaimal et al. 1972).
    """
    n = np.asarray(n, dtype=float)
    f = n * height / mean_speed
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(n > 0, u_star**2 * 200.0 * f / (1.0 + 50.0 * f) ** (5.0 / 3.0) / n, 0.0)
    return s


def lumley_panofsky(n, height: float, mean_speed: float, u_star: float, form: str = "literature"):
    """Lumley-Panofsky spectrum of the vertical fluctuation [m^2/s^2 per Hz].

    ``literature``: n S / u*^2 = 3.36 f / (1 + 10 f^(5/3)) (Lumley and Panofsky 1964), variance
    about 1.67 u*^2; ``as_printed``: 3.36 f / (1 + 10 f)^(5/3), thesis equation 4.35 as printed,
    variance about 0.50 u*^2 (docs/assumptions.md, "Wind").

    One-sided in n, with the reduced frequency f = n z / U(z) (4.34b).

    Parameters
    ----------
    n : float or array_like
        Frequency [Hz].
    height : float
        Height z [m].
    mean_speed : float
        Mean wind speed U(z) [m/s].
    u_star : float
        Shear velocity u* [m/s] (`friction_velocity`).
    form : {"literature", "as_printed"}
        Which form of the spectrum.

    Returns
    -------
    numpy.ndarray
        S(n) [m^2/s^2 per Hz], same shape as ``n``; 0 for n <= 0.

    Raises
    ------
    ValueError
        For an unknown ``form``.

    References
    ----------
    Thesis 4.3.1, equation 4.35 (``as_printed``); Lumley-Panofsky spectrum (Lumley and
    Panofsky 1964, ``literature``).
    """
    n = np.asarray(n, dtype=float)
    f = n * height / mean_speed
    if form == "literature":
        reduced = 3.36 * f / (1.0 + 10.0 * f ** (5.0 / 3.0))
    elif form == "as_printed":
        reduced = 3.36 * f / (1.0 + 10.0 * f) ** (5.0 / 3.0)
    else:
        raise ValueError(f"unknown Lumley-Panofsky form {form!r}")
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(n > 0, u_star**2 * reduced / n, 0.0)


def coherence(n, separation: float, decay: float, mean_speed: float):
    """Coherence exp(-lambda omega Delta / (2 pi U)) = exp(-lambda n Delta / U) (thesis 4.31) [-].

    Parameters
    ----------
    n : float or array_like
        Frequency [Hz].
    separation : float
        Distance Delta between the two points [m].
    decay : float
        Decay constant lambda [-].
    mean_speed : float
        Mean wind speed U [m/s].

    Returns
    -------
    numpy.ndarray
        C [-], same shape as ``n``.

    References
    ----------
    Thesis 4.3.1, equation 4.31 (an exponential, Davenport-type coherence).
    """
    return np.exp(-decay * np.asarray(n, dtype=float) * separation / mean_speed)
