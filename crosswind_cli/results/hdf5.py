"""HDF5 results files (layout in docs/output.md; no thesis section of its own: the file
format of the results of thesis chapters 4, 6 and 8).

Every file carries its provenance as root attributes: ``cw_version``, ``created`` (UTC,
ISO 8601), ``kind`` (run, grid, critical...: docs/output.md), ``config_yaml`` (the resolved config) and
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
    with h5py.File(buf, "w", userblock_size=USER_BLOCK) as f:
        yield f
        label_dimensions(f)
        f.flush()
    write_bytes_atomic(path, sealed(buf.getvalue()))


USER_BLOCK = 512
"""Bytes before the HDF5 superblock (its user block, which HDF5 and netCDF readers skip):
cw writes there ``FILE_MARK`` and the SHA-256 of everything after it, so that a damaged file
is refused from its bytes before the HDF5 library parses (and may loop on) a broken
structure (:func:`verify_sealed`)."""

FILE_MARK = b"cw results file sha256 "


def sealed(data: bytes) -> bytes:
    """The file's bytes with the checksum of its HDF5 part in its user block."""
    import hashlib

    head = FILE_MARK + hashlib.sha256(memoryview(data)[USER_BLOCK:]).hexdigest().encode("ascii") + b"\n"
    out = bytearray(data)
    out[:USER_BLOCK] = head.ljust(USER_BLOCK, b"\0")
    return bytes(out)


def verify_sealed(path: Path | str) -> bool | None:
    """Check a file's checksum against its user block: True where it matches, False where it
    does not (damaged), None where the file carries none (an older cw's, or not cw's)."""
    import hashlib

    with open(path, "rb") as fh:
        head = fh.read(USER_BLOCK)
        if not head.startswith(FILE_MARK):
            return None
        expected = head[len(FILE_MARK) : len(FILE_MARK) + 64]
        h = hashlib.sha256()
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest().encode("ascii") == expected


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
        File kind (run, grid, critical, fragility, wind, road, modes, bridge_run, traffic_run).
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
        Values; text (str or object arrays) is stored as variable-length UTF-8 strings, a null
        (None) among them as '' (a fragility group that sets a key null, e.g. a rigid class's
        ``aerodynamics.trailer`` beside an articulated lorry's set).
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
    if arr.dtype == object:
        arr = np.array(["" if v is None else v for v in arr.ravel()], dtype=object).reshape(arr.shape)
    if arr.dtype.kind in "US" or arr.dtype == object:
        arr = np.asarray(arr, dtype=h5py.string_dtype())
    stored = dataset_name(name)
    if stored in group:
        raise ValueError(f"{group.name}: dataset {name!r} would be stored as {stored!r}, which exists")
    ds = store_checked(group, stored, arr)
    if stored != name:
        ds.attrs["config_key"] = name
    ds.attrs["units"] = units
    ds.attrs["long_name"] = description or name.replace("_", " ")
    if description:
        ds.attrs["description"] = description
    return ds


CHECKSUM = "cw_sha256"
"""Attribute of a dataset HDF5's Fletcher32 filter cannot guard (text, a single value, an
empty array): the SHA-256 of its contents (:func:`content_sha256`), checked by the reader."""


def content_sha256(values: np.ndarray) -> str:
    """SHA-256 of a dataset's contents as the reader gets them back: text joined by a unit
    separator (UTF-8), numbers as their little-endian bytes in C order."""
    import hashlib

    arr = np.asarray(values)
    if arr.dtype.kind in "USO":
        text = "\x1f".join(v.decode("utf-8") if isinstance(v, bytes) else str(v) for v in np.ravel(arr))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()
    return hashlib.sha256(np.ascontiguousarray(arr, dtype=arr.dtype.newbyteorder("<")).tobytes()).hexdigest()


def store_checked(group: h5py.Group, name: str, arr: np.ndarray) -> h5py.Dataset:
    """Create a dataset whose damage a reader detects: numbers of one axis or more under HDF5's
    Fletcher32 checksum filter (a damaged chunk fails to read), anything else (text, a single
    value, nothing) with the SHA-256 of its contents (``CHECKSUM``)."""
    if arr.dtype.kind in "biuf" and arr.ndim >= 1 and arr.size > 0:
        return group.create_dataset(name, data=arr, fletcher32=True)
    ds = group.create_dataset(name, data=arr)
    ds.attrs[CHECKSUM] = content_sha256(arr)
    return ds


def dataset_name(name: str) -> str:
    """The name a dataset is stored under: a dotted config key (a swept parameter, e.g.
    ``wind.gust.speed``) with its dots as underscores (``wind_gust_speed``), the key kept in
    the dataset's ``config_key`` attribute (the reader gives it back under the key)."""
    return name.replace(".", "_")


# ---------------------------------------------------------------- dimension scales

COORDINATES = ("t", "x", "y", "point_id", "vehicle_speed_kmh", "wind", "criterion", "band_centres", "spectrum_f", "mode",
               "wheel", "shielding_component", "realisation", "vehicle", "window", "group", "vehicle_class", "sector",
               "action", "speed_level", "anemometer_speed")
"""Datasets that are dimension scales where a group has them, in the order an axis takes the
first of equal length: time [s], positions along and across the road [m], a sweep's point,
a fragility table's vehicle speed and wind, a critical table's criterion, frequencies [Hz],
mode number, wheel, shielding component, realisation, a traffic run's vehicle and assessment window,
a fragility sweep's group, and a warnings file's vehicle class, direction sector, action and
anemometer speed [m/s]."""

HELPER_DIMENSION = "cw_dimension"
"""Attribute of the datasets :func:`label_dimensions` adds only to name an axis (``wheel``,
``mode``, ``realisation``...): the reader leaves them out of a group's arrays."""


def axis_dataset(group: h5py.Group, name: str, values, units: str, long_name: str) -> None:
    """Add a dataset that only names an axis (``HELPER_DIMENSION``; left out by the reader),
    unless the group has one of that name."""
    if name in group:
        return
    arr = np.asarray(values)
    if arr.dtype.kind in "US" or arr.dtype == object:
        arr = np.asarray(arr, dtype=h5py.string_dtype())
    ds = store_checked(group, name, arr)
    ds.attrs["units"] = units
    ds.attrs["long_name"] = long_name
    ds.attrs[HELPER_DIMENSION] = 1


def label_dimensions(f: h5py.File) -> None:
    """Attach HDF5 dimension scales to every axis of every dataset that has one, so that
    netCDF readers (xarray with h5netcdf) see named dimensions with coordinates: ``t``,
    ``x``, ``y``, ``point_id`` (a sweep's points), a critical table's outer value,
    ``criterion`` and ``realisation``, a fragility table's ``vehicle_speed_kmh`` and ``wind``, ``wheel``
    (W1-W4), ``shielding_component`` (S, L, P, Y, R), ``mode``, ``band_centres`` and
    ``spectrum_f`` [Hz].

    A dataset whose ``axes`` attribute names its dimensions gets those; otherwise an axis
    takes the first scale of its length in :data:`COORDINATES` order in its group, then in
    its parent groups (a fragility criterion's tables share the parent's axes); a
    scale is used once per dataset. Axes with no scale of their length stay unnamed. A
    sweep's points group has the one dimension ``point_id`` (its ``realisation`` and
    ``vehicle_speed_kmh`` columns are coordinates along it, not scales: :func:`_is_points`).

    Parameters
    ----------
    f : h5py.File
        A results file being written (called by :func:`atomic_h5`).
    """
    groups: list[h5py.Group] = []
    f.visititems(lambda _n, o: groups.append(o) if isinstance(o, h5py.Group) else None)
    for g in groups:
        _add_helpers(g)
    scales: dict[str, list[h5py.Dataset]] = {}
    for g in [f, *groups]:
        own = []
        if _is_points(g):  # a sweep's points: one row per point, every column along point_id
            scales[g.name] = [g["point_id"]]
            if not g["point_id"].is_scale:
                g["point_id"].make_scale("point_id")
            continue
        if "outer_path" in g.attrs and "columns" in g.attrs:  # a critical table: its first column is the outer value
            first = str(np.ravel(g.attrs["columns"])[0])
            outer = dataset_name(first.decode() if isinstance(first, bytes) else first)
            if outer in g:
                own.append(g[outer])
        # a dataset that names its own axes is not an axis (an outer vehicle speed's km/h column
        # is a coordinate along the outer axis, results.files.write_criterion_tables)
        own += [g[n] for n in COORDINATES
                if n in g and isinstance(g[n], h5py.Dataset) and g[n].ndim == 1 and "axes" not in g[n].attrs]
        for ds in own:
            if not ds.is_scale:
                ds.make_scale(ds.name.rsplit("/", 1)[-1])
        scales[g.name] = own
    for g in [f, *groups]:
        chain = []
        name = g.name
        while True:
            chain += scales.get(name, [])
            if name == "/":
                break
            name = name.rsplit("/", 1)[0] or "/"
        for ds in g.values():
            if not isinstance(ds, h5py.Dataset) or ds.is_scale or ds.ndim == 0:
                continue
            named = {sc.name.rsplit("/", 1)[-1]: sc for sc in reversed(chain)}  # the nearest of a name wins
            axes = str(ds.attrs["axes"]).split() if "axes" in ds.attrs else None
            if axes is not None and len(axes) == ds.ndim and all(a in named for a in axes):
                for axis, a in enumerate(axes):  # a table that names its axes (write_criterion_tables)
                    ds.dims[axis].attach_scale(named[a])
                continue
            used: set[str] = set()
            for axis, n in enumerate(ds.shape):
                for sc in chain:
                    if sc.shape[0] == n and sc.name not in used:
                        ds.dims[axis].attach_scale(sc)
                        used.add(sc.name)
                        break


def _is_points(g: h5py.Group) -> bool:
    """Whether a group is a sweep's points (``/points``, ``/points_<name>``): a table of one row
    per point, its one dimension ``point_id``; the point's other labels (its swept values,
    ``vehicle_speed_kmh``, ``realisation``, seed, stage, place in the plan) are coordinates
    along it (``coordinates`` attribute, :func:`crosswind_cli.results.files.label_points`), never
    dimensions of their own (as dimensions, xarray's ``to_dataframe`` crossed them: N^3 rows
    for N points)."""
    ds = g.get("point_id")
    return isinstance(ds, h5py.Dataset) and ds.ndim == 1


def _add_helpers(g: h5py.Group) -> None:
    """The axis-naming datasets a group's tables need (module attribute HELPER_DIMENSION)."""
    shapes = {n: d.shape for n, d in g.items() if isinstance(d, h5py.Dataset)}
    if any(n.startswith("wheel_") and len(s) == 2 and s[1] == 4 for n, s in shapes.items()):
        axis_dataset(g, "wheel", ["W1", "W2", "W3", "W4"], "1",
                "wheel: W1 front-right, W2 rear-right, W3 front-left, W4 rear-left")
    if len(shapes.get("shielding_ratio", ())) == 2:
        axis_dataset(g, "shielding_component", ["S", "L", "P", "Y", "R"][: shapes["shielding_ratio"][1]], "1",
                "shielding ratio of the side force, lift, pitching, yawing and rolling moment")
    if "outer_path" in g.attrs and "realisations" in g.attrs and any(len(s) == 3 for s in shapes.values()):
        # (a table over the realisations; with one realisation there is none, and no such axis)
        axis_dataset(g, "realisation", np.arange(int(g.attrs["realisations"]), dtype=np.int64), "1", "realisation")
    if "frequency_hz" in shapes and "index" in shapes:  # the modes
        axis_dataset(g, "mode", np.asarray(g["index"][()], dtype=np.int64), "1", "mode number")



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
