"""Plain Python values of NumPy and HDF5 ones (a low module every layer may use): the one
bytes-to-str conversion (:func:`as_text`), nested lists and Python numbers (:func:`plain`) and
what :mod:`json` writes (:func:`jsonable`; the results reader, ``cw show --json`` and the
sweep journal use it)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def as_text(value: Any) -> Any:
    """Text read from HDF5 as ``str``: the one bytes-to-str conversion of cw.

    Parameters
    ----------
    value : Any
        An attribute or dataset value as h5py returns it.

    Returns
    -------
    Any
        ``bytes`` decoded as UTF-8 (undecodable bytes replaced); an array of bytes or
        objects (HDF5 strings) as an object array of ``str`` of the same shape; anything
        else unchanged (numbers stay NumPy scalars and arrays).
    """
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.dtype.kind in "OS":
        return np.array([as_text(v) for v in value.ravel()], dtype=object).reshape(value.shape)
    return value


def plain(value: Any) -> Any:
    """A value as plain Python: text as ``str``, arrays as (nested) lists, NumPy scalars as
    Python numbers; anything else unchanged."""
    value = as_text(value)
    if isinstance(value, np.ndarray):
        return [plain(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return value.item()
    return value


def jsonable(value: Any, keep_nan: bool = False) -> Any:
    """A value as :func:`json.dumps` takes it: dicts, lists and arrays element by element,
    NumPy scalars as Python numbers, bytes as ``str``.

    Parameters
    ----------
    value : Any
        A value read from a results file, or a mapping of them.
    keep_nan : bool, optional
        Keep NaN as a float (``json.dumps`` writes ``NaN``, read back exactly); by default
        NaN becomes ``None`` (``null`` in strict JSON).

    Returns
    -------
    Any
        The converted value; a mapping comes back as a new ``dict``.
    """
    if isinstance(value, dict):
        return {k: jsonable(v, keep_nan) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return [jsonable(v, keep_nan) for v in value.tolist()]
    if isinstance(value, list | tuple):
        return [jsonable(v, keep_nan) for v in value]
    if isinstance(value, np.generic):
        return jsonable(value.item(), keep_nan)
    if isinstance(value, bytes):
        return as_text(value)
    if isinstance(value, float) and math.isnan(value) and not keep_nan:
        return None
    return value


__all__ = ["as_text", "jsonable", "plain"]
