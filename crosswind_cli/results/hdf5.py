"""HDF5 results files (layout in docs/output.md).

Every file carries its provenance as root attributes: ``cw_version``, ``created`` (UTC,
ISO 8601), ``kind`` (run, grid, critical), ``config_yaml`` (the resolved config) and
``config_sha256``. Every dataset has a ``units`` attribute. Files are written to a
temporary file in the destination's folder and renamed into place, so a crash or a kill
leaves either the old file or the complete new one, never a half-written file.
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

from .. import __version__
from .textfiles import write_bytes_atomic


@contextlib.contextmanager
def atomic_h5(path: Path | str) -> Iterator[h5py.File]:
    """Open a new HDF5 file that appears at ``path`` only when the block completes.

    The file is built in memory and its bytes are then written by plain Python I/O to a
    temporary file renamed into place: the HDF5 library never writes to the disk itself, so
    a full disk or a read-only folder is a clean :class:`OutputError` (the library's own
    failure there crashed the process)."""
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        yield f
        f.flush()
    write_bytes_atomic(path, buf.getvalue())


def utc_now() -> str:
    return _dt.datetime.now(_dt.UTC).replace(microsecond=0).isoformat().replace("+00:00", "Z")


def write_provenance(f: h5py.File, kind: str, config_yaml: str, config_sha256: str) -> None:
    """Root attributes every cw results file carries."""
    f.attrs["cw_version"] = __version__
    f.attrs["created"] = utc_now()
    f.attrs["kind"] = kind
    f.attrs["config_yaml"] = config_yaml
    f.attrs["config_sha256"] = config_sha256


def write_dataset(group: h5py.Group, name: str, data: Any, units: str, description: str = "") -> h5py.Dataset:
    """A dataset with its ``units`` (and ``description``) attribute."""
    arr = np.asarray(data)
    if arr.dtype.kind in "US" or arr.dtype == object:
        arr = np.asarray(arr, dtype=h5py.string_dtype())
    ds = group.create_dataset(name, data=arr)
    ds.attrs["units"] = units
    if description:
        ds.attrs["description"] = description
    return ds


def write_table(group: h5py.Group, columns: Mapping[str, tuple[Any, str]], order_attr: bool = True) -> None:
    """Columns of equal length, each ``name: (values, units)``; column order kept in an attribute."""
    for name, (values, units) in columns.items():
        write_dataset(group, name, values, units)
    if order_attr:
        group.attrs["columns"] = list(columns)


def read_results(path: Path | str) -> dict[str, Any]:
    """Everything a cw file holds as plain Python: attributes and groups of arrays."""
    out: dict[str, Any] = {"attrs": {}, "groups": {}}

    def read_group(gname: str, group: h5py.Group) -> None:
        cols = list(group.attrs.get("columns", list(group.keys())))
        data = {}
        for name in cols:
            if name not in group or not isinstance(group[name], h5py.Dataset):
                continue
            ds = group[name]
            arr = ds[()]
            if ds.dtype.kind == "O" or h5py.check_string_dtype(ds.dtype) is not None:
                arr = np.asarray([x.decode() if isinstance(x, bytes) else x for x in np.atleast_1d(arr)])
            data[name] = {"data": arr, "units": _plain(ds.attrs.get("units", ""))}
        out["groups"][gname] = {"attrs": {k: _plain(v) for k, v in group.attrs.items()}, "datasets": data}
        for name, sub in group.items():  # nested groups (e.g. /fragility/<criterion>) as "parent/name"
            if isinstance(sub, h5py.Group):
                read_group(f"{gname}/{name}", sub)

    with h5py.File(path, "r") as f:
        out["attrs"] = {k: _plain(v) for k, v in f.attrs.items()}
        for gname, group in f.items():
            if isinstance(group, h5py.Group):
                read_group(gname, group)
    return out


def _plain(value: Any) -> Any:
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return value.item()
    return value
