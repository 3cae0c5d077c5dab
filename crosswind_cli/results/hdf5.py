"""HDF5 results files (layout in docs/output.md; no thesis section of its own: the file
format of the results of thesis chapters 4, 6 and 8).

Every file carries its provenance as root attributes: ``cw_version``, ``created`` (UTC,
ISO 8601), ``kind`` (run, grid, critical), ``config_yaml`` (the resolved config) and
``config_sha256``. Every dataset has a ``units`` attribute. Files are written to a
temporary file in the destination's folder and renamed into place, so a crash or a kill
leaves either the old file or the complete new one, never a half-written file. Reading
them: :mod:`crosswind_cli.results.reading`.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import io
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from ..atomic import write_bytes_atomic
from ..version import __version__


@contextlib.contextmanager
def atomic_h5(path: Path | str) -> Iterator[h5py.File]:
    """Open a new HDF5 file that appears at ``path`` only when the block completes.

    The file is built in memory and its bytes are then written by plain Python I/O to a
    temporary file renamed into place: the HDF5 library never writes to the disk itself, so
    a full disk or a read-only folder is a clean :class:`OutputError` (the library's own
    failure there crashed the process).

    Parameters
    ----------
    path : str or Path
        Destination file.

    Yields
    ------
    h5py.File
        The in-memory file to fill.

    Raises
    ------
    OutputError
        If the file cannot be written; nothing appears at ``path`` then, nor if the block
        raises.
    """
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        yield f
        f.flush()
    write_bytes_atomic(path, buf.getvalue())


def utc_now() -> str:
    """The current UTC time to the second, ISO 8601 with a 'Z' suffix (the ``created`` attribute).

    Returns
    -------
    str
        E.g. '2024-05-01T12:00:00Z'.
    """
    return _dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat().replace("+00:00", "Z")


def write_provenance(f: h5py.File, kind: str, config_yaml: str, config_sha256: str) -> None:
    """Write the root attributes every cw results file carries.

    Parameters
    ----------
    f : h5py.File
        The file.
    kind : str
        File kind (run, grid, critical, fragility, wind, road, modes, bridge_run).
    config_yaml : str
        The resolved config.
    config_sha256 : str
        Its SHA-256.
    """
    f.attrs["cw_version"] = __version__
    f.attrs["created"] = utc_now()
    f.attrs["kind"] = kind
    f.attrs["config_yaml"] = config_yaml
    f.attrs["config_sha256"] = config_sha256


def write_dataset(group: h5py.Group, name: str, data: Any, units: str, description: str = "") -> h5py.Dataset:
    """Write a dataset with its ``units`` (and ``description``) attribute.

    Parameters
    ----------
    group : h5py.Group
        Where it goes.
    name : str
        Dataset name.
    data : array_like
        Values; text (str or object arrays) is stored as variable-length UTF-8 strings.
    units : str
        Unit, e.g. 'm/s' ('1' for dimensionless).
    description : str
        Optional description.

    Returns
    -------
    h5py.Dataset
        The dataset.
    """
    arr = np.asarray(data)
    if arr.dtype.kind in "US" or arr.dtype == object:
        arr = np.asarray(arr, dtype=h5py.string_dtype())
    ds = group.create_dataset(name, data=arr)
    ds.attrs["units"] = units
    if description:
        ds.attrs["description"] = description
    return ds


def write_table(group: h5py.Group, columns: Mapping[str, tuple[Any, str]], order_attr: bool = True) -> None:
    """Write columns of equal length as datasets of a group.

    Parameters
    ----------
    group : h5py.Group
        Where they go.
    columns : mapping of str to (array_like, str)
        ``name: (values, units)``.
    order_attr : bool
        Keep the column order in the group's ``columns`` attribute.
    """
    for name, (values, units) in columns.items():
        write_dataset(group, name, values, units)
    if order_attr:
        group.attrs["columns"] = list(columns)
