"""Fitting a user's tabulated CFD or wind-tunnel coefficients (``cw aero fit``): the cubic in
yaw of thesis 4.3.3, equation 4.43 (a coefficient set) or the Gaussian multi-peak shielding
ratios of thesis 8.4.2, equations 8.5 to 8.8 (a tower shielding set). The fitted file plugs
straight into a config (``aerodynamics.vehicle: FILE`` or ``towers.shielding: FILE``).

Table formats (CSV with a header; docs/presets.md):

* cubic: ``yaw`` [deg] and columns among ``S, L, P, Y, R`` (all five for a complete set);
* gaussian: ``z`` [m, the head past the tower's downstream boundary], ``yaw`` [deg] and
  columns among ``S, L, P, Y, R``: the coefficients C_it of the passage, normalised here by
  the mean of each yaw's two end values (8.6) unless ``ratios`` says they are SR already.
  Each yaw must have the same z values; with two or more yaws SR_i0 and SR_i1 follow by
  least squares in the yaw at every z (8.7), with one yaw SR_i1 = 0.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .tower_shielding import NAMES, fit_cubic, fit_gaussian_multipeak, gaussian_multipeak


class TableError(ValueError):
    """A table that cannot be fitted; the message names the file and the problem."""


@dataclass
class FitResult:
    """The fitted document, a residual report per component, and the data for a plot.

    Attributes
    ----------
    document : dict
        The fitted set, ready to be written as YAML: a coefficient set (``yaw_unit`` deg,
        ``yaw_range`` [deg], ``coefficients``) or a shielding set (``position_range`` [m],
        ``yaw_range`` [deg], ``ratios``).
    residuals : list of (str, float, float)
        Per component: its name, the r.m.s. and the largest absolute residual (data - fit),
        in the unit of the data [-].
    curves : list of dict
        Per component, for `plot_fit`: ``x``, ``data``, ``fit`` (and ``fit_x`` when the fit
        is drawn on a finer grid), ``label`` and ``xlabel``.
    """

    document: dict[str, Any]
    residuals: list[tuple[str, float, float]]  # (component, r.m.s., max |residual|)
    curves: list[dict[str, Any]] = field(default_factory=list)  # x, data, fit, label, xlabel


def read_table(path: Path) -> dict[str, np.ndarray]:
    """Columns of a CSV table as float arrays (comment lines '#' skipped).

    Parameters
    ----------
    path : pathlib.Path
        CSV file with a header line; every other non-comment line is a row of numbers.

    Returns
    -------
    dict of str to numpy.ndarray
        One float array per column, keyed by the stripped header name [unit of the column].

    Raises
    ------
    TableError
        If the file cannot be read, has no data row, a row has the wrong number of fields,
        or a field is not a number.
    """
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise TableError(f"{path}: cannot read: {exc}") from None
    rows = [r for r in csv.reader(io.StringIO(text)) if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 2:
        raise TableError(f"{path}: needs a header and at least one row")
    header = [h.strip() for h in rows[0]]
    cols: dict[str, list[float]] = {h: [] for h in header}
    for lineno, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise TableError(f"{path}: row {lineno} has {len(row)} fields, the header {len(header)}")
        for h, v in zip(header, row, strict=True):
            try:
                cols[h].append(float(v))
            except ValueError:
                raise TableError(f"{path}: row {lineno}, column {h!r}: not a number ({v.strip()!r})") from None
    return {h: np.asarray(v) for h, v in cols.items()}


def _names(path: Path, cols: dict[str, np.ndarray], required: str) -> list[str]:
    if required not in cols:
        raise TableError(f"{path}: needs a {required!r} column")
    unknown = [h for h in cols if h not in (*NAMES, "yaw", "z")]
    if unknown:
        raise TableError(f"{path}: unknown columns {unknown}; expected {required!r} and some of {', '.join(NAMES)}")
    names = [n for n in NAMES if n in cols]
    if not names:
        raise TableError(f"{path}: no coefficient column (one of {', '.join(NAMES)})")
    return names


def fit_cubic_table(path: Path) -> FitResult:
    """A coefficient set (4.43) from a table of coefficients against yaw.

    Each of C_S, C_L, C_P, C_Y, C_R is fitted by least squares with the cubic
    c0 + c1 alpha + c2 alpha^2 + c3 alpha^3 in the yaw angle alpha_w in degrees
    (`~crosswind_cli.aerodynamics.tower_shielding.fit_cubic`); the set's ``yaw_range`` is the
    table's yaw range.

    Parameters
    ----------
    path : pathlib.Path
        CSV table with a ``yaw`` column [deg] and all of the columns ``S, L, P, Y, R`` [-].

    Returns
    -------
    FitResult
        The coefficient set (``yaw_unit`` deg, constants [-/deg^k]), the residuals [-] and
        the curves against yaw.

    Raises
    ------
    TableError
        If the table cannot be read, lacks a column, has an unknown column, or has fewer
        than 4 different yaw angles.

    References
    ----------
    Thesis 4.3.3, equation 4.43.
    """
    cols = read_table(path)
    names = _names(path, cols, "yaw")
    missing = [n for n in NAMES if n not in names]
    if missing:
        raise TableError(f"{path}: a coefficient set needs all of S, L, P, Y, R; missing {missing}")
    yaw = cols["yaw"]
    if len(np.unique(yaw)) < 4:
        raise TableError(f"{path}: a cubic in yaw needs at least 4 different yaw angles, got {len(np.unique(yaw))}")
    coefficients, residuals, curves = {}, [], []
    order = np.argsort(yaw)
    for n in NAMES:
        c, res = fit_cubic(yaw, cols[n])
        coefficients[n] = [float(v) for v in c]
        residuals.append((n, float(np.sqrt(np.mean(res**2))), float(np.max(np.abs(res)))))
        fitted = np.polynomial.polynomial.polyval(yaw, c)
        curves.append({"x": yaw[order], "data": cols[n][order], "fit": fitted[order], "label": f"C_{n}",
                       "xlabel": "yaw angle alpha_w [deg]"})
    doc = {
        "name": path.stem,
        "source": f"fitted by cw aero fit --model cubic to {path.name}",
        "yaw_unit": "deg",
        "yaw_range": [float(yaw.min()), float(yaw.max())],
        "coefficients": coefficients,
    }
    return FitResult(doc, residuals, curves)


def fit_gaussian_table(path: Path, n_peaks: int = 3, ratios: bool = False) -> FitResult:
    """A tower shielding set (8.5-8.8) from a table of the passage's coefficients.

    At each yaw, the coefficients C_it(z) are divided by the mean of their two end values,
    the far-field C_i (8.5, 8.6), unless ``ratios``; with two or more yaws SR_i0(z) and
    SR_i1(z) follow by least squares in the yaw at every z (8.7), with one yaw SR_i1 = 0.
    Each is then fitted with a Gaussian multi-peak function of z (8.8,
    `~crosswind_cli.aerodynamics.tower_shielding.fit_gaussian_multipeak`), SR_i0 with its
    offset fixed at 1 and SR_i1 with its offset fixed at 0.

    Parameters
    ----------
    path : pathlib.Path
        CSV table with columns ``z`` [m, the head past the tower's downstream boundary],
        ``yaw`` [deg] and some of ``S, L, P, Y, R`` [-]; every yaw with the same z values.
    n_peaks : int
        Number of Gaussian peaks of each component [-], 0 to 6.
    ratios : bool
        The columns are shielding ratios SR_i already [-], not coefficients.

    Returns
    -------
    FitResult
        The shielding set (``position_range`` [m] and ``yaw_range`` [deg] of the table; peak
        areas A [m] (SR_i1: [m/deg]), centres zc [m] and widths w [m]), the residuals of SR_i0
        [-] and SR_i1 [1/deg], and the curves against z.

    Raises
    ------
    TableError
        If the table cannot be read, lacks the ``z`` or ``yaw`` column, its yaws have
        different z values, a column's end values average to zero, or a Gaussian fit fails.

    References
    ----------
    Thesis 8.4.2, equations 8.5 to 8.8.
    """
    cols = read_table(path)
    names = _names(path, cols, "z")
    if "yaw" not in cols:
        raise TableError(f"{path}: needs a 'yaw' column (the relative yaw of each row) [deg]")
    yaws = np.unique(cols["yaw"])
    z_sets = [np.sort(cols["z"][cols["yaw"] == a]) for a in yaws]
    if any(len(zs) != len(z_sets[0]) or not np.allclose(zs, z_sets[0]) for zs in z_sets):
        raise TableError(f"{path}: every yaw angle must have the same z values")
    z = z_sets[0]
    ratio_doc, residuals, curves = {}, [], []
    for n in names:
        sr = []
        for a in yaws:
            sel = cols["yaw"] == a
            order = np.argsort(cols["z"][sel])
            c = cols[n][sel][order]
            if ratios:
                sr.append(c)
                continue
            far = 0.5 * (c[0] + c[-1])
            if abs(far) < 1e-9:
                raise TableError(f"{path}: column {n} at yaw {a:g}: the two end values average to zero, so the "
                                 "shielding ratio (8.6) is undefined; give ratios (--ratios) or drop the column")
            sr.append(c / far)
        sr = np.asarray(sr)  # (n_yaw, n_z)
        if len(yaws) >= 2:
            A = np.stack([np.ones_like(yaws), yaws], axis=1)
            coef = np.linalg.lstsq(A, sr, rcond=None)[0]  # (2, n_z)
            sr0, sr1 = coef[0], coef[1]
        else:
            sr0, sr1 = sr[0], np.zeros_like(z)
        comps = {}
        for k, (label, values) in enumerate((("sr0", sr0), ("sr1", sr1))):
            if k == 1 and np.allclose(values, 0.0):
                comps[label] = {"offset": 0.0, "peaks": []}
                continue
            offset = 1.0 if k == 0 else 0.0
            try:
                off, peaks, res = fit_gaussian_multipeak(z, values, n_peaks, offset=offset)
            except (RuntimeError, ValueError) as exc:
                raise TableError(f"{path}: column {n}, SR_{n}{k}: the Gaussian fit failed ({exc}); try fewer --peaks"
                                 ) from None
            comps[label] = {"offset": off, "peaks": [list(p) for p in peaks]}
            residuals.append((f"SR_{n}{k}", float(np.sqrt(np.mean(res**2))), float(np.max(np.abs(res)))))
            zz = np.linspace(z.min(), z.max(), 400)
            curves.append({"x": z, "data": values, "fit_x": zz, "fit": gaussian_multipeak(zz, off, peaks),
                           "label": f"SR_{n}{k}", "xlabel": "z_vt [m]"})
        ratio_doc[n] = comps
    doc = {
        "name": path.stem,
        "source": f"fitted by cw aero fit --model gaussian (--peaks {n_peaks}) to {path.name}",
        "position_range": [float(z.min()), float(z.max())],
        "yaw_range": [float(yaws.min()), float(yaws.max())],
        "ratios": ratio_doc,
    }
    return FitResult(doc, residuals, curves)


def plot_fit(result: FitResult, path: Path, title: str) -> None:
    """Fit against data, one panel per component (needs matplotlib).

    Parameters
    ----------
    result : FitResult
        The fit (`fit_cubic_table` or `fit_gaussian_table`); its ``curves`` are drawn.
    path : pathlib.Path
        PNG file to write; written to a temporary file first and then moved into place.
    title : str
        Title of the figure.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(result.curves)
    ncols = min(n, 3)
    nrows = (n + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 3.2 * nrows), squeeze=False)
    for ax, c in zip(axes.ravel(), result.curves, strict=False):
        ax.plot(c["x"], c["data"], "o", ms=4, label="data")
        ax.plot(c.get("fit_x", c["x"]), c["fit"], "-", lw=1.2, label="fit")
        ax.set_title(c["label"], fontsize=10)
        ax.set_xlabel(c["xlabel"])
        ax.grid(alpha=0.3)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    tmp = path.with_name(path.name + ".part.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(path)
