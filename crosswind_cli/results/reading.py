"""Reading cw results files (HDF5; layout in docs/output.md): the one reader that ``cw show``,
``cw merge`` and ``cw plot`` use.

:func:`read_file` loads a file into a :class:`ResultsFile` (root attributes and every group,
nested ones as ``"parent/child"``, with their datasets as arrays, units and attributes);
:func:`read_results` gives the same as plain nested dicts (the public, documented shape);
:func:`stored_case` validates the resolved config a file carries. Text comes back as ``str``
(:func:`as_text`, the one bytes-to-str conversion); :func:`jsonable` turns any of it into
what :mod:`json` writes.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import h5py
import numpy as np

from ..errors import ConfigError
from ..values import as_text, jsonable, plain
from .hdf5 import CHECKSUM, HELPER_DIMENSION, content_sha256, verify_sealed

if TYPE_CHECKING:
    from ..config.case import CaseSpec


@dataclass
class ResultsGroup:
    """One group of a results file.

    Attributes
    ----------
    attrs : dict
        The group's attributes (text as ``str``, numbers as NumPy values).
    arrays : dict of str to numpy.ndarray
        Its datasets, in the order of the group's ``columns`` attribute, then the others;
        text datasets as object arrays of ``str``, 0-d datasets as NumPy scalars.
    units : dict of str to str
        The ``units`` attribute of each dataset ("" where missing).
    dataset_attrs : dict of str to dict
        All attributes of each dataset (``units``, ``description``...).
    """

    attrs: dict[str, Any] = field(default_factory=dict)
    arrays: dict[str, Any] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)
    dataset_attrs: dict[str, dict[str, Any]] = field(default_factory=dict)

    def __contains__(self, name: str) -> bool:
        return name in self.arrays

    def __getitem__(self, name: str) -> Any:
        return self.arrays[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self.arrays)

    def get(self, name: str, default: Any = None) -> Any:
        """The dataset ``name``, or ``default`` when the group has none of that name."""
        return self.arrays.get(name, default)


@dataclass
class ResultsFile:
    """A results file in memory.

    Attributes
    ----------
    path : Path
        Where it was read from.
    attrs : dict
        The root attributes: the provenance (``cw_version``, ``created``, ``kind``,
        ``config_yaml``, ``config_sha256``) and any others (``seed``, ``shard_index``...).
    groups : dict of str to ResultsGroup
        Every group, nested ones named ``"parent/child"`` (e.g. ``"fragility/overturning"``),
        in file order, a parent before its children.
    """

    path: Path
    attrs: dict[str, Any]
    groups: dict[str, ResultsGroup]

    @property
    def kind(self) -> str | None:
        """The ``kind`` root attribute (run, grid, critical, fragility, wind, road, modes,
        bridge_run, traffic_run), or None for a file without one."""
        kind = self.attrs.get("kind")
        return None if kind is None else str(kind)


def read_file(path: Path | str) -> ResultsFile:
    """Read every attribute and dataset of an HDF5 file.

    Parameters
    ----------
    path : Path or str
        The file. Whether it is a cw results file (its provenance, its kind) is for the
        caller to check.

    Returns
    -------
    ResultsFile
        Root attributes and all groups with their datasets, units and attributes.

    Raises
    ------
    ConfigError
        When the file is missing, is a folder, is not HDF5 or cannot be read; the message
        names the file.
    """
    path = Path(path)
    if not path.exists():
        raise ConfigError(f"{path}: file not found")
    if path.is_dir():
        raise ConfigError(f"{path}: is a folder, not an HDF5 file")
    try:
        if verify_sealed(path) is False:
            raise ConfigError(f"{path}: the file is damaged: its bytes do not match the checksum cw wrote with "
                              "them; nothing of it is used")
        if not h5py.is_hdf5(path):
            raise ConfigError(f"{path}: not an HDF5 file")
        f = h5py.File(path, "r")
    except (OSError, ValueError) as exc:
        raise ConfigError(f"{path}: cannot read it as HDF5: {exc}") from None
    groups: dict[str, ResultsGroup] = {}

    def walk(name: str, group: h5py.Group) -> None:
        g = ResultsGroup(attrs={k: as_text(v) for k, v in group.attrs.items()})
        listed = [str(c) for c in np.ravel(as_text(group.attrs["columns"]))] if "columns" in group.attrs else []
        # a dataset's name in the results: its config key where it stores one (dots are not
        # dataset names, hdf5.dataset_name); the datasets that only name an axis are left out
        logical = {}
        for h5_name, ds in group.items():
            if isinstance(ds, h5py.Dataset) and HELPER_DIMENSION not in ds.attrs:
                logical[str(as_text(ds.attrs["config_key"])) if "config_key" in ds.attrs else h5_name] = h5_name
        # a labelled table over (outer value, criterion, ...) gives one column per criterion
        # under the name its per_criterion attribute makes (results.files.write_criterion_tables)
        # (a fragility table over (vehicle, wind, criterion) one group per criterion, as
        # "parent/criterion": results.files.write_fragility_group)
        columns: dict[str, tuple[Any, dict[str, Any]]] = {}
        per_group: dict[str, ResultsGroup] = {}
        criteria = [str(c) for c in checked_values(group["criterion"])] if "criterion" in group else []
        for ds_name, h5_name in logical.items():
            ds = group[h5_name]
            attrs = {k: as_text(v) for k, v in ds.attrs.items()}
            attrs.pop(CHECKSUM, None)
            template = attrs.pop("per_criterion", None)
            in_groups = attrs.pop("per_criterion_group", None)
            attrs.pop("axes", None)
            if template is not None and criteria:
                values = checked_values(ds)
                for j, crit in enumerate(criteria):
                    columns[str(template).format(criterion=crit)] = (np.take(values, j, axis=1), attrs)
            elif in_groups is not None and criteria:
                values = checked_values(ds)
                for j, crit in enumerate(criteria):
                    sub = per_group.setdefault(str(in_groups).format(criterion=crit), ResultsGroup())
                    sub.arrays[ds_name] = np.take(values, j, axis=-1)
                    sub.dataset_attrs[ds_name] = attrs
                    sub.units[ds_name] = str(attrs.get("units", ""))
            else:
                columns[ds_name] = (None, attrs)
        members = [n for n in listed if n in columns] + [n for n in columns if n not in listed]
        for ds_name in members:
            values, attrs = columns[ds_name]
            g.arrays[ds_name] = checked_values(group[logical[ds_name]]) if values is None else values
            g.dataset_attrs[ds_name] = attrs
            g.units[ds_name] = str(attrs.get("units", ""))
        groups[name] = g
        for sub_name, sub_group in per_group.items():
            groups[f"{name}/{sub_name}"] = sub_group
        for sub_name, sub in group.items():
            if isinstance(sub, h5py.Group):
                walk(f"{name}/{sub_name}", sub)

    def checked_values(ds: h5py.Dataset) -> Any:
        """A dataset's values, its checksum verified (Fletcher32 by HDF5 on reading, or the
        ``CHECKSUM`` attribute here): a damaged one is refused, naming it."""
        try:
            raw = ds[()]
        except (OSError, ValueError) as exc:
            raise ConfigError(f"{path}: the file is damaged: {ds.name} cannot be read ({exc}); nothing of it "
                              "is used") from None
        expected = ds.attrs.get(CHECKSUM)
        if expected is not None and content_sha256(raw) != as_text(expected):
            raise ConfigError(f"{path}: the file is damaged: {ds.name} does not match its checksum; nothing of it "
                              "is used")
        return as_text(raw)

    try:
        with f:
            attrs = {k: as_text(v) for k, v in f.attrs.items()}
            for name, group in f.items():
                if isinstance(group, h5py.Group):
                    walk(name, group)
    except (OSError, KeyError, RuntimeError) as exc:  # (the library's own errors on a damaged structure)
        raise ConfigError(f"{path}: the file is damaged or not a cw results file: {exc}") from None
    return ResultsFile(path=path, attrs=attrs, groups=groups)


def read_results(path: Path | str) -> dict[str, Any]:
    """Everything a cw file holds as plain Python (``cw show`` and the library's users).

    Parameters
    ----------
    path : Path or str
        A results file.

    Returns
    -------
    dict
        ``{"attrs": {name: value}, "groups": {group: {"attrs": {name: value}, "datasets":
        {name: {"data": numpy.ndarray, "units": str}}}}}``: attribute values as plain Python
        (str, int, float, lists), datasets as arrays (text as ``str``), groups as in
        :func:`read_file` (nested ones as ``"parent/child"``).

    Raises
    ------
    ConfigError
        As :func:`read_file`.
    """
    data = read_file(path)
    return {
        "attrs": {k: plain(v) for k, v in data.attrs.items()},
        "groups": {
            name: {
                "attrs": {k: plain(v) for k, v in g.attrs.items()},
                "datasets": {k: {"data": g.arrays[k], "units": g.units[k]} for k in g.arrays},
            }
            for name, g in data.groups.items()
        },
    }


def stored_case(data: ResultsFile, where: str | None = None) -> CaseSpec:
    """The resolved config a results file carries (root attribute ``config_yaml``), validated.

    Relative paths are read from the current folder. The stored config lists every vehicle
    parameter, so a vehicle ``source`` file that cannot be found from here (the config's
    folder is not recorded) is not needed: the config is then validated with a built-in
    source, which those parameters override completely, and the file's name kept in
    ``config.vehicle.source``.

    Parameters
    ----------
    data : ResultsFile
        A file from :func:`read_file`.
    where : str, optional
        Its name in messages (default: the file's path and the attribute).

    Returns
    -------
    CaseSpec
        The validated config (``.config``, a CaseConfig) and the mapping it was validated
        from (``.raw``), for deriving the sweep's points again.

    Raises
    ------
    ConfigError
        When the file carries no config, or the config does not validate (e.g. a file of an
        older cw whose keys have changed).
    """
    import copy

    import yaml

    from ..config.case import CaseSpec
    from ..config.presets import VEHICLE_PRESETS

    where = where or f"{data.path}: config_yaml"
    text = data.attrs.get("config_yaml")
    if not isinstance(text, str):
        raise ConfigError(f"{data.path}: no stored config (root attribute config_yaml)")
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{where}: malformed YAML: {exc}") from None
    if not isinstance(raw, dict):
        raise ConfigError(f"{where}: not a mapping of config keys")
    base = Path.cwd()
    try:
        return CaseSpec.from_dict(raw, base, where)
    except ConfigError as first:
        vehicle = raw.get("vehicle")
        source = vehicle.get("source") if isinstance(vehicle, dict) else None
        if not isinstance(source, str) or source in VEHICLE_PRESETS:
            raise
        alt = copy.deepcopy(raw)
        alt["vehicle"]["source"] = VEHICLE_PRESETS[0]
        try:
            case = CaseSpec.from_dict(alt, base, where).config
        except ConfigError:
            raise first from None
    assert case.vehicle is not None
    case = case.model_copy(update={"vehicle": case.vehicle.model_copy(update={"source": source})})
    return CaseSpec(case, alt, where, base)


__all__ = ["ResultsFile", "ResultsGroup", "as_text", "jsonable", "plain", "read_file", "read_results", "stored_case"]
