"""Random road-surface roughness by the spectral representation method (thesis 4.4).

The road surface is a homogeneous, ergodic, zero-mean Gaussian random field (thesis 4.4).
Its displacement power spectral density is the one-parameter ISO 8608 form

    G(Omega) = G(Omega0) (Omega / Omega0)^-2,   Omega0 = 1 rad/m            (eq. 4.45)

one-sided in the angular spatial frequency Omega [rad/m], so that the variance of the
height is the integral of G over Omega > 0.

* Roughness in line (thesis 4.4.1): one profile Z(X) by eq. 4.44.
* Roughness in plane (thesis 4.4.2): parallel profiles Z_j(X), lines a distance c apart
  having the coherence r(Omega) = exp(-rho_r c Omega) (eq. 4.46, 4.47, after Bogsjo 2008),
  generated with the triangular (Cholesky) spectral representation of thesis 4.3.1 (eq.
  4.48 to 4.51).

Units convention. The thesis's class values G(Omega0) (1e-6, 4e-6, ... m^3 for classes
A, B, ...) are ISO 8608's geometric-mean class values Gd(n0) at n0 = 0.1 cycle/m (16e-6,
64e-6, ... m^3) expressed per rad/m at Omega0 = 1 rad/m: G(Omega) = Gd(n) / (2 pi) with
Omega = 2 pi n, hence G(1 rad/m) = Gd(n0) 2 pi n0^2 = 0.0628 Gd(n0) (e.g. class B:
64e-6 -> 4.02e-6 m^3, which the thesis rounds to 4e-6 m^3).

Frequencies. The frequency step is dOmega = 2 pi / length, so a line profile is exactly
periodic with period ``length`` and is evaluated with one FFT; in plane the double-indexed
frequencies of eq. 4.50 make each line periodic with period n_lines * length, of which the
first ``length`` is returned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..wind.spectral_representation import double_indexed_frequencies, simulate_field

__all__ = [
    "ISO_CLASSES",
    "ISO_REFERENCE_FREQUENCY",
    "REFERENCE_SPATIAL_FREQUENCY",
    "RoadGrid",
    "build_road",
    "displacement_psd",
    "gd_n0_to_reference_psd",
    "generate_line",
    "generate_plane",
    "iso8608_gd_n0",
    "reference_psd",
    "reference_psd_to_gd_n0",
]

#: ISO 8608 road classes, smoothest first.
ISO_CLASSES: tuple[str, ...] = ("A", "B", "C", "D", "E", "F", "G", "H")

#: Reference angular spatial frequency Omega0 of eq. 4.45 [rad/m].
REFERENCE_SPATIAL_FREQUENCY = 1.0

#: ISO 8608's reference spatial frequency n0 [cycle/m].
ISO_REFERENCE_FREQUENCY = 0.1

# Thesis 4.4.1: G(Omega0) at Omega0 = 1 rad/m for classes A..H, 1e-6 m^3 times 4^i.
_THESIS_G0 = {c: 1.0e-6 * 4.0**i for i, c in enumerate(ISO_CLASSES)}
# ISO 8608 (1995), Table 1: geometric mean Gd(n0) at n0 = 0.1 cycle/m, 16e-6 m^3 times 4^i.
_ISO_GD_N0 = {c: 16.0e-6 * 4.0**i for i, c in enumerate(ISO_CLASSES)}

# Length of the (flat, two-point) grid of a smooth road [m]; any value gives zero height.
_SMOOTH_ROAD_LENGTH = 1024.0


def _check_class(roughness_class: str) -> str:
    key = str(roughness_class).upper()
    if key not in _THESIS_G0:
        raise ValueError(f"unknown road class {roughness_class!r}; expected one of {', '.join(ISO_CLASSES)}")
    return key


def reference_psd(roughness_class: str) -> float:
    """Displacement PSD G(Omega0) of an ISO 8608 class as used by the thesis.

    Parameters
    ----------
    roughness_class : str
        Road class "A" (smoothest) to "H" [-].

    Returns
    -------
    float
        G(Omega0) at Omega0 = 1 rad/m, one-sided in angular spatial frequency [m^3]
        (thesis 4.4.1, the coefficient of eq. 4.45): 1e-6 for A, 4e-6 for B, ... 16384e-6
        for H.

    Raises
    ------
    ValueError
        For an unknown class.

    References
    ----------
    Thesis 4.4.1, equation 4.45 and the class values after it; ISO 8608 road classes A-H.
    """
    return _THESIS_G0[_check_class(roughness_class)]


def iso8608_gd_n0(roughness_class: str) -> float:
    """ISO 8608's geometric-mean displacement PSD Gd(n0) of a class.

    Parameters
    ----------
    roughness_class : str
        Road class "A" (smoothest) to "H" [-].

    Returns
    -------
    float
        Gd(n0) at n0 = 0.1 cycle/m, one-sided in spatial frequency n [m^3]: 16e-6 for A,
        64e-6 for B, ... (a factor 4 per class).

    Raises
    ------
    ValueError
        For an unknown class.

    References
    ----------
    ISO 8608:1995, Table 1 (geometric mean of each class).
    """
    return _ISO_GD_N0[_check_class(roughness_class)]


def gd_n0_to_reference_psd(gd: float) -> float:
    """Convert ISO 8608's Gd(n0) to the thesis's G(Omega0).

    G(Omega) = Gd(n) / (2 pi) with Omega = 2 pi n and Gd(n) = Gd(n0) (n/n0)^-2, so at
    Omega0 = 1 rad/m (n = 1/(2 pi) cycle/m)

        G(Omega0) = Gd(n0) 2 pi n0^2,   n0 = 0.1 cycle/m.

    Parameters
    ----------
    gd : float
        Gd(n0) at n0 = 0.1 cycle/m, one-sided in spatial frequency [m^3].

    Returns
    -------
    float
        G(Omega0) at Omega0 = 1 rad/m, one-sided in angular spatial frequency [m^3].

    References
    ----------
    ISO 8608:1995 (Gd(n) = Gd(n0) (n/n0)^-2, n0 = 0.1 cycle/m); thesis 4.4.1, equation 4.45.
    """
    return float(gd) * 2.0 * math.pi * ISO_REFERENCE_FREQUENCY**2


def reference_psd_to_gd_n0(g0: float) -> float:
    """Convert the thesis's G(Omega0) to ISO 8608's Gd(n0) (inverse of `gd_n0_to_reference_psd`).

    Parameters
    ----------
    g0 : float
        G(Omega0) at Omega0 = 1 rad/m, one-sided in angular spatial frequency [m^3].

    Returns
    -------
    float
        Gd(n0) at n0 = 0.1 cycle/m, one-sided in spatial frequency [m^3];
        Gd(n0) = G(Omega0) / (2 pi n0^2) = 15.9 G(Omega0).

    References
    ----------
    ISO 8608:1995 (Gd(n) = Gd(n0) (n/n0)^-2, n0 = 0.1 cycle/m); thesis 4.4.1, equation 4.45.
    """
    return float(g0) / (2.0 * math.pi * ISO_REFERENCE_FREQUENCY**2)


def displacement_psd(omega, g0: float, omega_min: float, omega_max: float):
    """Band-limited ISO 8608 displacement PSD, eq. 4.45.

    G(Omega) = g0 (Omega / Omega0)^-2 for omega_min <= Omega <= omega_max, zero outside,
    with Omega0 = 1 rad/m.

    Parameters
    ----------
    omega : float or array_like
        Angular spatial frequency Omega [rad/m].
    g0 : float
        G(Omega0) at Omega0 = 1 rad/m [m^3].
    omega_min, omega_max : float
        Band simulated [rad/m], 0 < omega_min < omega_max.

    Returns
    -------
    float or numpy.ndarray
        G(Omega), one-sided in angular spatial frequency [m^3]; a float for a scalar
        ``omega``, else an array of its shape.

    References
    ----------
    Thesis 4.4.1, equation 4.45; ISO 8608 one-parameter PSD with waviness w = 2.
    """
    w = np.asarray(omega, dtype=np.float64)
    out = np.zeros(w.shape, dtype=np.float64)
    inside = (w >= omega_min) & (w <= omega_max)
    out[inside] = g0 * (w[inside] / REFERENCE_SPATIAL_FREQUENCY) ** -2
    if out.ndim == 0:
        return float(out)
    return out


def _grid_size(length: float, dx: float) -> int:
    if not (length > 0.0 and dx > 0.0):
        raise ValueError(f"length {length} m and dx {dx} m must be positive")
    ratio = length / dx
    nx = int(round(ratio))
    if nx < 2 or abs(ratio - nx) > 1e-9 * ratio:
        raise ValueError(
            f"road length {length} m must be a whole number (>= 2) of grid spacings dx = {dx} m; "
            f"length/dx = {ratio!r}"
        )
    return nx


def _check_band(g0: float, omega_min: float, omega_max: float, dx: float) -> None:
    if not g0 >= 0.0:
        raise ValueError(f"reference PSD g0 = {g0} m^3 must be non-negative")
    if not 0.0 < omega_min < omega_max:
        raise ValueError(f"need 0 < omega_min < omega_max, got {omega_min}, {omega_max} rad/m")
    nyquist = math.pi / dx
    if not omega_max < nyquist:
        raise ValueError(
            f"omega_max {omega_max} rad/m is not below the grid's Nyquist frequency "
            f"pi/dx = {nyquist:.6g} rad/m"
        )


def generate_line(
    g0: float,
    omega_min: float,
    omega_max: float,
    length: float,
    dx: float,
    rng: np.random.Generator,
) -> np.ndarray:
    """Roughness in line, eq. 4.44.

    Z(X) = sqrt(2 dOmega) sum_k sqrt(G(Omega_k)) cos(Omega_k X + phi_k), with
    dOmega = 2 pi / length, Omega_k = k dOmega (k = 1, 2, ... up to omega_max), G of eq. 4.45
    and phases phi_k uniform in [0, 2 pi). Evaluated at X_p = p dx, p = 0 .. nx-1, by one
    inverse FFT; the profile is periodic with period ``length``. Its mean square over a
    period is exactly sum_k G(Omega_k) dOmega, which approximates the integral of G over
    [omega_min, omega_max], g0 (1/omega_min - 1/omega_max).

    Parameters
    ----------
    g0 : float
        G(Omega0) at Omega0 = 1 rad/m [m^3].
    omega_min, omega_max : float
        Band simulated [rad/m]; omega_max must be below the Nyquist frequency pi/dx.
    length : float
        Length and period of the profile [m]; a whole number of ``dx``.
    dx : float
        Grid spacing [m].
    rng : numpy.random.Generator
        Source of the phases phi_k (one uniform draw per frequency k = 1 .. K).

    Returns
    -------
    numpy.ndarray
        Heights Z(X_p) [m], shape (nx,), nx = length/dx.

    Raises
    ------
    ValueError
        If length/dx is not a whole number, omega_max >= pi/dx, g0 < 0 or the band is empty.

    References
    ----------
    Thesis 4.4.1, equations 4.44 and 4.45; Shinozuka spectral representation.
    """
    nx = _grid_size(length, dx)
    _check_band(g0, omega_min, omega_max, dx)
    d_omega = 2.0 * math.pi / length
    n_freq = int(math.floor(omega_max / d_omega))
    k = np.arange(1, n_freq + 1)
    phases = rng.uniform(0.0, 2.0 * math.pi, size=n_freq)
    amplitude = np.sqrt(2.0 * d_omega * displacement_psd(k * d_omega, g0, omega_min, omega_max))
    spectrum = np.zeros(nx, dtype=np.complex128)
    spectrum[1 : n_freq + 1] = amplitude * np.exp(1j * phases)
    # Omega_k X_p = 2 pi k p / nx: the sum over k is an inverse DFT (numpy's ifft carries 1/nx).
    return np.ascontiguousarray(np.fft.ifft(spectrum).real * nx)


def generate_plane(
    g0: float,
    omega_min: float,
    omega_max: float,
    length: float,
    dx: float,
    n_lines: int,
    line_spacing: float,
    coherence_decay: float,
    rng: np.random.Generator,
) -> np.ndarray:
    """Roughness in plane, eq. 4.47 to 4.51.

    Z_j(X) = sqrt(2 dOmega) sum_{m=1}^{j} sum_{k=1}^{N} sqrt(G(Omega_mk)) R_jm(Omega_mk)
    cos(Omega_mk X + phi_mk)   (eq. 4.48)

    with Omega_mk = (k-1) dOmega + (m/n_lines) dOmega (eq. 4.50), dOmega = 2 pi / length,
    phases phi_mk uniform in [0, 2 pi), and the lower-triangular factor (eq. 4.49)

    R_j1 = r^(j-1),   R_jm = r^(j-m) sqrt(1 - r^2) for 2 <= m <= j,   R_jm = 0 for m > j,

    r(Omega) = exp(-rho_r line_spacing Omega) being the coherence of eq. 4.47 for one line
    step. R is the Cholesky factor of the matrix r^|j-m|, the coherence of lines
    |j-m| line_spacing apart (eq. 4.51), and sum_m R_jm^2 = 1 gives every line the one-point
    PSD G. Each line is periodic with period n_lines * length; X in [0, length) is returned.
    For each line j the sum over k is, for every m <= j, one inverse FFT times the
    frequency shift exp(i m dOmega X / n_lines); the FFTs of one line are batched.

    Parameters
    ----------
    g0 : float
        G(Omega0) at Omega0 = 1 rad/m [m^3].
    omega_min, omega_max : float
        Band simulated [rad/m]; omega_max must be below the Nyquist frequency pi/dx.
    length : float
        Length of the returned profiles [m]; a whole number of ``dx``.
    dx : float
        Grid spacing along the road [m].
    n_lines : int
        Number of lines n_1 [-], >= 1.
    line_spacing : float
        Lateral distance between neighbouring lines [m].
    coherence_decay : float
        Coherence parameter rho_r of r = exp(-rho_r c Omega) [-].
    rng : numpy.random.Generator
        Source of the phases phi_mk (one draw of shape (n_lines, N)).

    Returns
    -------
    numpy.ndarray
        Heights Z_j(X_p) [m], shape (n_lines, nx), line j = 1 first.

    Raises
    ------
    ValueError
        If length/dx is not a whole number, omega_max >= pi/dx, or a parameter is out of range.

    References
    ----------
    Thesis 4.4.2, equations 4.47 to 4.51 (coherence after Bogsjo 2008) and 4.3.1 (the same
    triangular spectral representation as the wind, equations 4.29 to 4.33).
    """
    nx = _grid_size(length, dx)
    _check_band(g0, omega_min, omega_max, dx)
    n_lines = int(n_lines)
    if n_lines < 1:
        raise ValueError(f"n_lines must be at least 1, got {n_lines}")
    if not line_spacing > 0.0:
        raise ValueError(f"line_spacing {line_spacing} m must be positive")
    if not coherence_decay >= 0.0:
        raise ValueError(f"coherence_decay {coherence_decay} must be non-negative")

    d_omega = 2.0 * math.pi / length
    # (k-1) dOmega + (m/n) dOmega <= omega_max for some m  <=>  k - 1 <= omega_max / dOmega.
    n_freq = int(math.floor(omega_max / d_omega)) + 1
    omega = double_indexed_frequencies(n_lines, n_freq, d_omega)  # (n_lines, N), eq. 4.50
    phases = rng.uniform(0.0, 2.0 * math.pi, size=(n_lines, n_freq))
    amplitude = np.sqrt(2.0 * d_omega * displacement_psd(omega, g0, omega_min, omega_max))
    # eq. 4.48-4.51: the same triangular spectral representation as the wind (4.29-4.33)
    return simulate_field(amplitude, omega, coherence_decay, line_spacing, nx, phases)


@dataclass(frozen=True, eq=False)
class RoadGrid:
    """Road heights on a regular grid, periodic along X (the road) and clamped across it.

    Attributes
    ----------
    z : numpy.ndarray
        Heights z[j, i] of line j at X = x0 + i dx [m], float64, C-contiguous, shape (ny, nx).
    x0 : float
        X of the first column [m].
    dx : float
        Grid spacing along X [m].
    y0 : float
        Lateral position Y of the first line [m].
    dy : float
        Lateral spacing of the lines [m]; 1.0 when there is one line.

    Raises
    ------
    ValueError
        If z is not of shape (ny >= 1, nx >= 2) or a spacing is not positive.

    References
    ----------
    Thesis 4.4 (roughness in line, 4.4.1, and in plane, 4.4.2).
    """

    z: np.ndarray
    x0: float
    dx: float
    y0: float
    dy: float

    def __post_init__(self) -> None:
        z = np.ascontiguousarray(self.z, dtype=np.float64)
        if z.ndim != 2 or z.shape[0] < 1 or z.shape[1] < 2:
            raise ValueError(f"road grid z must have shape (ny >= 1, nx >= 2), got {z.shape}")
        if not (self.dx > 0.0 and self.dy > 0.0):
            raise ValueError(f"grid spacings must be positive, got dx = {self.dx}, dy = {self.dy}")
        object.__setattr__(self, "z", z)
        for name in ("x0", "dx", "y0", "dy"):
            object.__setattr__(self, name, float(getattr(self, name)))

    @property
    def nx(self) -> int:
        """Number of grid points along X [-]."""
        return int(self.z.shape[1])

    @property
    def ny(self) -> int:
        """Number of lines across the road [-]."""
        return int(self.z.shape[0])

    @property
    def length(self) -> float:
        """Period of the road along X, nx dx [m]."""
        return self.nx * self.dx

    @property
    def x(self) -> np.ndarray:
        """X of the grid columns, x0 + i dx [m], shape (nx,)."""
        return self.x0 + self.dx * np.arange(self.nx)

    @property
    def y(self) -> np.ndarray:
        """Lateral positions Y of the lines, y0 + j dy [m], shape (ny,)."""
        return self.y0 + self.dy * np.arange(self.ny)


def build_road(road_config, rng: np.random.Generator) -> RoadGrid:
    """Generate the road grid described by a road configuration.

    Parameters
    ----------
    road_config : SmoothRoad or LineRoughness or PlaneRoughness
        Road model of ``crosswind_cli.config.models`` (tag ``kind`` "smooth", "line" or
        "plane"). For rough roads G(Omega0) is ``reference_psd`` when given, else the
        class's value (thesis 4.4.1).
    rng : numpy.random.Generator
        Source of the random phases (unused for a smooth road).

    Returns
    -------
    RoadGrid
        Smooth: zeros, shape (1, 2), dx = length/2. Line: shape (1, nx) by eq. 4.44, the
        same height under every Y. Plane: n_lines = round(width/line_spacing) + 1 lines by
        eq. 4.48, centred on Y = 0 (y0 = -(n_lines - 1) line_spacing / 2, dy = line_spacing).

    Raises
    ------
    ValueError
        For an unknown road kind, or a length that is not a whole number of grid spacings.

    References
    ----------
    Thesis 4.4.1 (equations 4.44, 4.45) and 4.4.2 (equations 4.47 to 4.51).
    """
    kind = getattr(road_config, "kind", None)
    if kind == "smooth":
        length = float(getattr(road_config, "length", _SMOOTH_ROAD_LENGTH))
        return RoadGrid(z=np.zeros((1, 2)), x0=0.0, dx=length / 2.0, y0=0.0, dy=1.0)
    if kind not in ("line", "plane"):
        raise ValueError(f"unknown road kind {kind!r}; expected 'smooth', 'line' or 'plane'")

    g0 = road_config.reference_psd
    if g0 is None:
        g0 = reference_psd(road_config.roughness_class)
    common = dict(
        g0=float(g0),
        omega_min=float(road_config.min_spatial_frequency),
        omega_max=float(road_config.max_spatial_frequency),
        length=float(road_config.length),
        dx=float(road_config.grid_spacing),
        rng=rng,
    )
    if kind == "line":
        z = generate_line(**common)
        return RoadGrid(z=z[None, :], x0=0.0, dx=common["dx"], y0=0.0, dy=1.0)

    spacing = float(road_config.line_spacing)
    n_lines = int(round(float(road_config.width) / spacing)) + 1
    z = generate_plane(
        n_lines=n_lines,
        line_spacing=spacing,
        coherence_decay=float(road_config.coherence_decay),
        **common,
    )
    y0 = -(n_lines - 1) * spacing / 2.0
    return RoadGrid(z=z, x0=0.0, dx=common["dx"], y0=y0, dy=spacing)
