"""Helpers the analyses of several chapters share."""

from __future__ import annotations

import math

import numpy as np


def spearman(x, y) -> float:
    """Spearman's rank correlation over the pairs where both are finite (a run whose comfort
    is not evaluated has NaN)."""
    from scipy.stats import spearmanr

    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    return float(spearmanr(x[ok], y[ok]).statistic)


def peak(f, a, lo, hi):
    """The largest ``a`` and its ``f`` within lo <= f <= hi (NaN, NaN when none)."""
    sel = (f >= lo) & (f <= hi)
    if not sel.any():
        return math.nan, math.nan
    k = int(np.argmax(a[sel]))
    return float(f[sel][k]), float(a[sel][k])
