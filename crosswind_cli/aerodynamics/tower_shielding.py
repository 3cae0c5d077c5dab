"""The tower's shielding of the vehicle's aerodynamic coefficients (thesis 8.4, equations 8.5
to 8.8), the default data set reconstructed from Table 7.5, the kernel's packing, and the fits
behind ``cw aero fit``.

C_it(alpha_w, z_vt) = C_i(alpha_w) SR_i(alpha_w, z_vt) (8.5), SR_i = SR_i0(z) + SR_i1(z) alpha_w
(8.7, alpha_w in degrees, clamped to the data's 30-60 deg), each SR_ik a Gaussian multi-peak
function of z_vt, the position of the vehicle's head past the tower's downstream boundary
(8.8). Outside the data's position range SR = 1.

The default set ('thesis_tower') is a reconstruction, since the thesis prints its fitted
peaks only as figures (8.2 to 8.16): see :func:`reconstruct_thesis_shielding`.
"""

from __future__ import annotations

import functools
import math
from importlib import resources
from typing import Any

import numpy as np
import yaml
from numba import njit

NAMES = ("S", "L", "P", "Y", "R")
"""Coefficient order, as the vehicle kernel's (layout.C_S .. C_R)."""
MAX_TOWERS = 8
MAX_PEAKS = 6
_COMPONENT = 2 + 3 * MAX_PEAKS  # offset, n_peaks, (A, zc, w) x MAX_PEAKS
# the tower block of the kernel's parameter array, relative to layout.P_TOWERS
T_COUNT, T_WIDTH, T_HEAD, T_ZLO, T_ZHI, T_YLO, T_YHI, T_ON = 0, 1, 2, 3, 4, 5, 6, 7
T_X = 8
T_TABLE = T_X + MAX_TOWERS
TOWER_BLOCK = T_TABLE + 5 * 2 * _COMPONENT
_AREA = math.sqrt(math.pi / (4.0 * math.log(2.0)))
_FOUR_LN2 = 4.0 * math.log(2.0)


def gaussian_multipeak(z, offset: float, peaks) -> np.ndarray:
    """SR_ik(z) of equation 8.8 for peaks (A, zc, w) [-].

    SR_ik(z) = SR_ik^0 + sum_i A_i / (w_i sqrt(pi / (4 ln 2))) exp(-4 ln 2 (z - zc_i)^2 / w_i^2),
    each peak a Gaussian of area A_i, centre zc_i and full width at half maximum w_i.

    Parameters
    ----------
    z : array_like
        Position z_vt of the vehicle's head past the tower's downstream boundary [m].
    offset : float
        Offset SR_ik^0 [-] (SR_i1: [1/deg]).
    peaks : iterable of (float, float, float)
        Peaks (A [m], zc [m], w [m]) (SR_i1: A [m/deg]).

    Returns
    -------
    numpy.ndarray
        SR_ik(z) [-] (SR_i1: [1/deg]), same shape as ``z``.

    References
    ----------
    Thesis 8.4.2, equation 8.8.
    """
    z = np.asarray(z, dtype=float)
    out = np.full_like(z, float(offset))
    for A, zc, w in peaks:
        out += A / (w * _AREA) * np.exp(-_FOUR_LN2 * (z - zc) ** 2 / (w * w))
    return out


def shielding_ratios(shielding, alpha_deg, z) -> dict[str, np.ndarray]:
    """SR_i(alpha, z) of a :class:`~crosswind_cli.config.towers.ShieldingSet` for every
    coefficient (1 where the set has none, or outside its position range).

    SR_i = SR_i0(z) + SR_i1(z) alpha_w (8.7), with alpha_w clamped to the set's yaw range.

    Parameters
    ----------
    shielding : ShieldingSet
        The set.
    alpha_deg : float
        Relative yaw angle alpha_w [deg].
    z : array_like
        Position z_vt of the vehicle's head past the tower's downstream boundary [m].

    Returns
    -------
    dict of str to numpy.ndarray
        SR_i [-] for each of ``NAMES`` (S, L, P, Y, R), same shape as ``z``.

    References
    ----------
    Thesis 8.4.2, equations 8.5, 8.7 and 8.8.
    """
    z = np.asarray(z, dtype=float)
    a = float(np.clip(alpha_deg, *shielding.yaw_range))
    inside = (z >= shielding.position_range[0]) & (z <= shielding.position_range[1])
    out = {}
    for name in NAMES:
        r = shielding.ratios.get(name)
        if r is None:
            out[name] = np.ones_like(z)
            continue
        sr = gaussian_multipeak(z, r.sr0.offset, r.sr0.peaks) + a * gaussian_multipeak(z, r.sr1.offset, r.sr1.peaks)
        out[name] = np.where(inside, sr, 1.0)
    return out


# --------------------------------------------------------------------------------------
# the default set: a reconstruction from Table 7.5
# --------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=1)
def tower_cfd_table() -> dict:
    """The packaged Table 7.5 and the tower's geometry (``data/aero/tower_cfd.yaml``), read once.

    Returns
    -------
    dict
        ``vehicle_length`` L_V [m], ``tower_width`` B_T [m], ``cfd_range`` (the CFD's z_vt
        range) [m], ``positions`` (Z_V = 0, L_V, 2 L_V) [m], and under ``yaw30`` and
        ``yaw60`` the moving vehicle's coefficients at those positions [-].

    References
    ----------
    Thesis 7.4.4, Table 7.5; 7.2 (the geometry).
    """
    text = (resources.files("crosswind_cli") / "data" / "aero" / "tower_cfd.yaml").read_text(encoding="utf-8")
    return yaml.safe_load(text)


LEFT_PEAK_RATIO = 0.5
"""The upstream peak's amplitude as a share of the downstream one's (the thesis: the
downstream peak is higher; its size is not printed)."""


def _unit_gaussian(z, centre, width):
    return np.exp(-_FOUR_LN2 * (np.asarray(z, dtype=float) - centre) ** 2 / (width * width))


@functools.lru_cache(maxsize=1)
def reconstruct_thesis_shielding() -> dict[str, Any]:
    """The 'thesis_tower' shielding set, reconstructed; returns the set as a dict with the fit's
    residuals under ``reconstruction``.

    How: the far-field coefficients C_i(alpha) are the moving vehicle's on the deck without
    the tower (Table 6.4 at 30 and 60 deg), and SR_i = C_Table7.5 / C_Table6.4 at the three
    printed positions Z_V = 0, L_V, 2 L_V. Each yaw's SR_i(z) is modelled, after the shape
    the thesis describes for Figure 7.16, as 1 plus three Gaussians: a dip centred at Z_V = 0
    (the vehicle behind the tower) of width L_V, a downstream peak centred at 1.5 L_V (the
    vehicle leaving, where both post-tower positions show raised values) of a width fitted
    per coefficient between 2 L_V and 4 L_V (narrower, the fit would invent a peak between
    the two post-tower points that the data do not show), and an upstream peak centred at
    -(B_T + L_V / 2) of width L_V and :data:`LEFT_PEAK_RATIO` times the downstream amplitude.
    The amplitudes (two per yaw) and the downstream width (shared by the yaws) are fitted by
    least squares to the six printed values; SR_i0 and SR_i1 then follow exactly (two yaws)
    and are Gaussian multi-peak with the same centres and widths. The pitching moment is left
    unshielded (SR_P = 1): its far-field coefficient changes sign near 55 deg, so a ratio is
    meaningless there. The drag is not used by the vehicle model (constant forward speed).

    Returns
    -------
    dict
        The shielding set as a document: ``name``, ``source``, ``position_range`` [m],
        ``yaw_range`` [deg], ``ratios`` (per coefficient, ``sr0`` and ``sr1`` with their
        ``offset`` and ``peaks`` (A, zc, w) [m]; SR_i1 per degree) and, under
        ``reconstruction``, the ratios of the data and of the fit at the printed positions
        per yaw [-].

    References
    ----------
    Thesis 8.4.2, equations 8.5 to 8.8; Table 7.5 and Figure 7.16 (7.4.4); Table 6.4 (6.5).
    """
    from scipy.optimize import minimize_scalar

    from ..config.presets import load_coefficient_source

    tab = tower_cfd_table()
    L_V = float(tab["vehicle_length"])
    B_T = float(tab["tower_width"])
    z_data = np.asarray(tab["positions"], dtype=float)
    deck = load_coefficient_source("deck")["coefficients"]
    yaws = (30.0, 60.0)
    centres = (0.0, 1.5 * L_V, -(B_T + 0.5 * L_V))
    ratios: dict[str, Any] = {}
    residuals: dict[str, Any] = {}
    for name in ("S", "L", "Y", "R"):
        c = deck[name]
        sr = []
        for a in yaws:
            far = c[0] + c[1] * a + c[2] * a * a + c[3] * a**3
            sr.append(np.asarray(tab[f"yaw{int(a)}"][name], dtype=float) / far)

        def basis(w_r):
            dip = _unit_gaussian(z_data, centres[0], L_V)
            right = _unit_gaussian(z_data, centres[1], w_r) + LEFT_PEAK_RATIO * _unit_gaussian(z_data, centres[2], L_V)
            return np.stack([dip, right], axis=1)

        def solve(w_r, sr=sr):
            B = basis(w_r)
            amps = [np.linalg.lstsq(B, s - 1.0, rcond=None)[0] for s in sr]
            cost = sum(float(np.sum((B @ am - (s - 1.0)) ** 2)) for am, s in zip(amps, sr, strict=True))
            return amps, cost

        best = minimize_scalar(lambda w: solve(w)[1], bounds=(2.0 * L_V, 4.0 * L_V), method="bounded",
                               options={"xatol": 1e-6})
        w_r = float(best.x)
        amps, _ = solve(w_r)
        widths = (L_V, w_r, L_V)
        heights = [(am[0], am[1], LEFT_PEAK_RATIO * am[1]) for am in amps]  # per yaw: dip, right, left
        fitted = [1.0 + basis(w_r) @ am for am in amps]
        h1 = [(h60 - h30) / (yaws[1] - yaws[0]) for h30, h60 in zip(heights[0], heights[1], strict=True)]
        h0 = [h30 - yaws[0] * d for h30, d in zip(heights[0], h1, strict=True)]
        ratios[name] = {
            "sr0": {"offset": 1.0, "peaks": [[float(h * w * _AREA), float(zc), float(w)]
                                              for h, zc, w in zip(h0, centres, widths, strict=True)]},
            "sr1": {"offset": 0.0, "peaks": [[float(h * w * _AREA), float(zc), float(w)]
                                              for h, zc, w in zip(h1, centres, widths, strict=True)]},
        }
        residuals[name] = {f"yaw{int(a)}": {"data": s.round(4).tolist(), "fit": f.round(4).tolist()}
                           for a, s, f in zip(yaws, sr, fitted, strict=True)}
    lo, hi = tab["cfd_range"]
    return {
        "name": "thesis_tower",
        "source": "reconstructed from thesis Table 7.5 (moving-vehicle CFD at Z_V = 0, L_V, 2 L_V; 30 and 60 deg) "
                  "over Table 6.4 and the shape described for Figure 7.16 (crosswind_cli.aerodynamics."
                  "tower_shielding.reconstruct_thesis_shielding; docs/assumptions.md)",
        "position_range": [float(lo), float(hi)],
        "yaw_range": [30.0, 60.0],
        "ratios": ratios,
        "reconstruction": residuals,
    }


def thesis_preset_yaml() -> str:
    """The text of the shipped preset ``data/shielding/thesis_tower.yaml`` (its header
    comment, then the set of :func:`reconstruct_thesis_shielding` without the residuals):
    what regenerates the file if the reconstruction changes.

    Returns
    -------
    str
        The YAML text.
    """
    data = dict(reconstruct_thesis_shielding())
    data.pop("reconstruction")
    shipped = (resources.files("crosswind_cli") / "data" / "shielding" / "thesis_tower.yaml").read_text(encoding="utf-8")
    header = "".join(line for line in shipped.splitlines(keepends=True) if line.startswith("#"))
    return header + yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


# --------------------------------------------------------------------------------------
# the kernel's packing and evaluation
# --------------------------------------------------------------------------------------


def pack_towers(positions, width: float, head_offset: float, shielding, varying: bool) -> np.ndarray:
    """The tower block of the kernel's parameter array (layout.P_TOWERS, TOWER_BLOCK long).

    Parameters
    ----------
    positions : sequence of float or None
        Tower centres along the road X [m]; at most ``MAX_TOWERS``.
    width : float
        Tower width along the road B_T [m].
    head_offset : float
        Distance from the vehicle's cg to its head [m].
    shielding : ShieldingSet
        The shielding ratios; a coefficient without one packs SR = 1.
    varying : bool
        Apply the ratios (false: SR = 1, the towers stay as positions only).

    Returns
    -------
    numpy.ndarray
        The block, shape (TOWER_BLOCK,): count, width, head offset, position and yaw ranges,
        on/off flag, tower positions, then per coefficient and k = 0, 1 the offset, the peak
        count and the (A, zc, w) of SR_ik.

    Raises
    ------
    ValueError
        For more than ``MAX_TOWERS`` towers.

    References
    ----------
    Thesis 8.4.2, equations 8.7 and 8.8.
    """
    block = np.zeros(TOWER_BLOCK)
    positions = list(positions or [])
    if len(positions) > MAX_TOWERS:
        raise ValueError(f"at most {MAX_TOWERS} towers")
    block[T_COUNT] = len(positions)
    block[T_WIDTH] = width
    block[T_HEAD] = head_offset
    block[T_ZLO], block[T_ZHI] = shielding.position_range
    block[T_YLO], block[T_YHI] = shielding.yaw_range
    block[T_ON] = 1.0 if varying else 0.0
    block[T_X : T_X + len(positions)] = positions
    for i, name in enumerate(NAMES):
        r = shielding.ratios.get(name)
        for k in range(2):
            base = T_TABLE + (2 * i + k) * _COMPONENT
            if r is None:
                block[base] = 1.0 if k == 0 else 0.0
                continue
            comp = r.sr0 if k == 0 else r.sr1
            block[base] = comp.offset
            block[base + 1] = len(comp.peaks)
            for j, (A, zc, w) in enumerate(comp.peaks):
                block[base + 2 + 3 * j : base + 5 + 3 * j] = (A, zc, w)
    return block


@njit(cache=True, inline="always", error_model="numpy")
def _component(p, base, z):
    value = p[base]
    for j in range(int(p[base + 1])):
        A = p[base + 2 + 3 * j]
        zc = p[base + 3 + 3 * j]
        w = p[base + 4 + 3 * j]
        value += A / (w * 1.0644670194312262) * math.exp(-2.772588722239781 * (z - zc) * (z - zc) / (w * w))
    return value


@njit(cache=True, inline="always", error_model="numpy")
def _ratio(p, t0, i, z, a):
    base = t0 + T_TABLE + 2 * i * (2 + 3 * MAX_PEAKS)
    return _component(p, base, z) + a * _component(p, base + 2 + 3 * MAX_PEAKS, z)


@njit(cache=True, inline="always", error_model="numpy")
def tower_position(p, t0, X, alpha_deg):
    """Where the vehicle is relative to the nearest tower, from the tower block at p[t0:].

    Parameters
    ----------
    p : numpy.ndarray
        The kernel's parameter array.
    t0 : int
        Index of the tower block in ``p`` (layout.P_TOWERS).
    X : float
        Road position of the vehicle's cg [m].
    alpha_deg : float
        Relative yaw angle alpha_w [deg].

    Returns
    -------
    z_vt : float
        The head's distance past the downstream boundary of the tower whose centre is nearest
        the cg, X + head offset - (tower centre + B_T / 2) [m] (8.4); NaN without towers.
    shielded : bool
        Whether the ratios apply: towers, switched on, z_vt within the data's range.
    alpha : float
        alpha_w clamped to the block's yaw range [deg].

    Notes
    -----
    The block is read on every path (numba's reference counting of an inlined array is
    pruned only then, see ``vehicle.kernel``); :func:`tower_ratios` gives the ratios.
    """
    n = int(p[t0 + T_COUNT])
    best = 0
    for k in range(1, n):
        if abs(X - p[t0 + T_X + k]) < abs(X - p[t0 + T_X + best]):
            best = k
    z = X + p[t0 + T_HEAD] - (p[t0 + T_X + best] + 0.5 * p[t0 + T_WIDTH])
    off = p[t0 + T_ON] <= 0.0 or z < p[t0 + T_ZLO] or z > p[t0 + T_ZHI]
    a = min(max(alpha_deg, p[t0 + T_YLO]), p[t0 + T_YHI])
    if n == 0:
        z = math.nan
    return z, n > 0 and not off, a


@njit(cache=True, inline="always", error_model="numpy")
def tower_ratios(p, t0, z, a):
    """SR_S, SR_L, SR_P, SR_Y, SR_R at z_vt = ``z`` [m] and the clamped yaw ``a`` [deg]:
    SR_i = SR_i0(z) + SR_i1(z) a (8.7, 8.8) from the tower block at p[t0:]."""
    sr_s = sr_l = sr_p = sr_y = sr_r = 1.0
    for i in range(5):  # one copy of the ratio's code (compile time), in the kernel's order of NAMES
        r = _ratio(p, t0, i, z, a)
        if i == 0:
            sr_s = r
        elif i == 1:
            sr_l = r
        elif i == 2:
            sr_p = r
        elif i == 3:
            sr_y = r
        else:
            sr_r = r
    return sr_s, sr_l, sr_p, sr_y, sr_r


@njit(cache=True, error_model="numpy")
def tower_shielding(p, t0, X, alpha_deg):
    """(z_vt, SR_S, SR_L, SR_P, SR_Y, SR_R) for the cg at road position X and the relative
    yaw alpha_deg, from the tower block at p[t0:]; z_vt [m] of the nearest tower (NaN
    without towers). SR = 1 outside the data's range or when switched off.

    z_vt = X + head offset - (tower centre + B_T / 2), the head's distance past the
    downstream boundary of the tower whose centre is nearest the cg; SR_i = SR_i0(z_vt) +
    SR_i1(z_vt) alpha_w (8.7, 8.8) with alpha_w clamped to the block's yaw range. The
    vehicle kernel calls its two parts, :func:`tower_position` and :func:`tower_ratios`.

    Parameters
    ----------
    p : numpy.ndarray
        The kernel's parameter array.
    t0 : int
        Index of the tower block in ``p`` (layout.P_TOWERS).
    X : float
        Road position of the vehicle's cg [m].
    alpha_deg : float
        Relative yaw angle alpha_w [deg].

    Returns
    -------
    tuple of float
        z_vt [m] and SR_S, SR_L, SR_P, SR_Y, SR_R [-].

    References
    ----------
    Thesis 8.4.1 (z_vt, equation 8.4) and 8.4.2, equations 8.5, 8.7 and 8.8.
    """
    z, shielded, a = tower_position(p, t0, X, alpha_deg)
    sr = (1.0, 1.0, 1.0, 1.0, 1.0)
    if shielded:
        sr = tower_ratios(p, t0, z, a)
    return z, sr[0], sr[1], sr[2], sr[3], sr[4]


# --------------------------------------------------------------------------------------
# fits for `cw aero fit`
# --------------------------------------------------------------------------------------


def fit_cubic(yaw, values) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares cubic c0 + c1 a + c2 a^2 + c3 a^3 (4.43) through (yaw, value); returns the
    constants and the residuals (value - fit).

    Parameters
    ----------
    yaw : array_like
        Yaw angles alpha_w [deg, or any unit: the constants follow it].
    values : array_like
        Coefficient at each yaw [-].

    Returns
    -------
    c : numpy.ndarray
        Constants c0..c3, lowest power first [-/yaw unit^k].
    residuals : numpy.ndarray
        value - fit at each yaw [-].

    Raises
    ------
    ValueError
        For fewer than 4 points.

    References
    ----------
    Thesis 4.3.3, equation 4.43.
    """
    yaw = np.asarray(yaw, dtype=float)
    values = np.asarray(values, dtype=float)
    if len(yaw) < 4:
        raise ValueError("a cubic needs at least 4 yaw angles")
    c = np.polynomial.polynomial.polyfit(yaw, values, 3)
    return c, values - np.polynomial.polynomial.polyval(yaw, c)


def fit_gaussian_multipeak(z, values, n_peaks: int, offset: float | None = None):
    """Least-squares Gaussian multi-peak function (8.8) with ``n_peaks`` peaks through (z,
    value), scipy's curve_fit from peaks picked on the data; ``offset`` fixes the offset.

    Parameters
    ----------
    z : array_like
        Positions z_vt [m].
    values : array_like
        Shielding ratio at each position [-] (SR_i1: [1/deg]).
    n_peaks : int
        Number of peaks [-], 0 to ``MAX_PEAKS``.
    offset : float, optional
        Fixed offset SR_ik^0 [unit of ``values``]; fitted when None.

    Returns
    -------
    offset : float
        SR_ik^0 [unit of ``values``].
    peaks : list of (float, float, float)
        (A, zc, w) of each peak: area [m x unit of ``values``], centre [m], full width at
        half maximum [m].
    residuals : numpy.ndarray
        value - fit at each position [unit of ``values``].

    Raises
    ------
    ValueError
        If ``n_peaks`` is out of range or there are fewer points than parameters.
    RuntimeError
        If curve_fit does not converge.

    References
    ----------
    Thesis 8.4.2, equation 8.8.
    """
    from scipy.optimize import curve_fit
    from scipy.signal import find_peaks

    z = np.asarray(z, dtype=float)
    y = np.asarray(values, dtype=float)
    if not 0 <= n_peaks <= MAX_PEAKS:
        raise ValueError(f"n_peaks must be in 0..{MAX_PEAKS}")
    n_par = 3 * n_peaks + (0 if offset is not None else 1)
    if len(z) < n_par:
        raise ValueError(f"{len(z)} points cannot fit {n_par} parameters")
    base = float(np.median(y)) if offset is None else float(offset)
    dev = np.abs(y - base)
    found, _ = find_peaks(np.concatenate([[0.0], dev, [0.0]]))
    order = sorted((found - 1).tolist(), key=lambda i: -dev[i])[:n_peaks]
    span = float(z.max() - z.min()) or 1.0
    while len(order) < n_peaks:
        order.append(int(np.argmax(dev)))
    p0 = [] if offset is not None else [base]
    for i in order:
        w0 = span / (4.0 * max(n_peaks, 1))
        p0 += [(y[i] - base) * w0 * _AREA, z[i], w0]

    def model(zz, *par):
        off = offset if offset is not None else par[0]
        rest = par if offset is not None else par[1:]
        return gaussian_multipeak(zz, off, [rest[3 * j : 3 * j + 3] for j in range(n_peaks)])

    lower = ([] if offset is not None else [-np.inf]) + [-np.inf, z.min() - span, 1e-3 * span] * n_peaks
    upper = ([] if offset is not None else [np.inf]) + [np.inf, z.max() + span, 2.0 * span] * n_peaks
    par, _ = curve_fit(model, z, y, p0=p0, bounds=(lower, upper), maxfev=20000)
    off = offset if offset is not None else float(par[0])
    rest = par if offset is not None else par[1:]
    peaks = [tuple(float(v) for v in rest[3 * j : 3 * j + 3]) for j in range(n_peaks)]
    return float(off), peaks, y - model(z, *par)
