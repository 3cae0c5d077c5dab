"""Helpers the analyses of several chapters share."""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import numpy as np

from ...config.loading import set_dotted, validate_case
from ...config.models import CaseConfig


def variant(raw: dict[str, Any], overrides: dict[str, Any], base_dir: Path, where: str) -> CaseConfig:
    """The base config with dotted-path overrides applied."""
    data = copy.deepcopy(raw)
    data.pop("sweep", None)
    for path, value in overrides.items():
        set_dotted(data, path, value)
    return validate_case(data, where, base_dir)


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
