"""Packaged presets and user data files: vehicles (thesis Table 4.2 and the vehicle types of
thesis 9.2, point 1), aerodynamic coefficient sets (Tables 4.1 and 6.4, and the sets derived
from them for those types) and tower shielding sets (8.4.2).

A data reference in a config is either a preset name (a file shipped in
``crosswind_cli/data``) or a path, relative to the config file's folder. File formats are
documented in docs/presets.md. Errors are raised as ``ValueError`` with the file named, so
that pydantic reports them under the config key that referenced the file.
"""

from __future__ import annotations

import csv
import functools
import io
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

_DATA = resources.files("crosswind_cli") / "data"

VEHICLE_PRESETS = tuple(sorted(p.name[: -len(".yaml")] for p in (_DATA / "vehicles").iterdir()
                               if p.name.endswith(".yaml")))
"""The packaged rigid vehicles: every ``crosswind_cli/data/vehicles/<name>.yaml``."""
ARTICULATED_PRESETS = tuple(sorted((p.name[: -len(".yaml")] for p in (_DATA / "articulated").iterdir()
                                    if p.name.endswith(".yaml")), key=lambda n: (not n.endswith("laden"), n)))
"""The packaged articulated lorries (part 18): every ``crosswind_cli/data/articulated/<name>.yaml``,
the laden one first."""

THESIS_COEFFICIENT_PRESETS = ("ground", "deck")
"""The thesis's own sets: Table 4.1 (the lorry moving on the ground) and Table 6.4 (on the deck)."""


def _coefficient_presets() -> tuple[str, ...]:
    """The coefficient sets among the files of ``data/aero``: those holding a ``coefficients``
    mapping (the folder also holds other data: the deck influence factors of Tables 6.1-6.3 and
    the tower CFD of Table 7.5). The thesis's two first, then the others by name."""
    found = []
    for res in (_DATA / "aero").iterdir():
        if not res.name.endswith(".yaml"):
            continue
        data = yaml.load(res.read_text(encoding="utf-8"), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506
        if isinstance(data, dict) and isinstance(data.get("coefficients"), dict):
            found.append(res.name[: -len(".yaml")])
    first = [n for n in THESIS_COEFFICIENT_PRESETS if n in found]
    return tuple(first + sorted(n for n in found if n not in first))


COEFFICIENT_PRESETS = _coefficient_presets()
"""The packaged coefficient sets (``aerodynamics.vehicle``, ``aerodynamics.vehicle_on_deck``):
``ground``, ``deck`` and every other ``data/aero/<name>.yaml`` with a ``coefficients`` mapping."""
SHIELDING_PRESETS = ("thesis_tower",)
AERODYNAMICS_KEYS = ("vehicle", "vehicle_on_deck")
"""The keys of a vehicle file's ``aerodynamics`` mapping: the vehicle's own coefficient sets."""
TRAILER_AERODYNAMICS_KEYS = ("trailer", "trailer_on_deck")
"""The further keys of an articulated lorry's file (``vehicle``, ``vehicle_on_deck``: the tractor's
sets; these the semi-trailer's)."""


@functools.lru_cache(maxsize=32)
def _preset_text(folder: str, name: str) -> str | None:
    res = _DATA / folder / f"{name}.yaml"
    if res.is_file():
        return res.read_text(encoding="utf-8")
    return None


def _read_user_file(ref: str, base_dir: Path | str | None) -> tuple[str, Path]:
    path = Path(ref).expanduser()
    if not path.is_absolute() and base_dir is not None:
        path = Path(base_dir) / path
    if not path.exists():
        raise ValueError(f"file not found: {path}")
    if not path.is_file():
        raise ValueError(f"not a file: {path}")
    try:
        return path.read_text(encoding="utf-8"), path
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"cannot read {path}: {exc}") from None


_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@functools.lru_cache(maxsize=64)
def _parse_cached(text: str) -> Any:
    return yaml.load(text, Loader=_Loader)  # noqa: S506 - a safe loader


def _plain_copy(value: Any) -> Any:
    """A copy of parsed YAML (mappings, lists and scalars), several times faster than
    ``copy.deepcopy``, which keeps a memo for objects YAML never shares here."""
    if isinstance(value, dict):
        return {k: _plain_copy(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain_copy(v) for v in value]
    return value


def _parse_yaml(text: str, where: str) -> Any:
    """Parse YAML (memoised on the text: sweeps re-validate the same presets per point; each
    caller gets its own copy)."""
    try:
        return _plain_copy(_parse_cached(text))
    except yaml.YAMLError as exc:
        raise ValueError(f"malformed YAML in {where}: {_yaml_problem(exc)}") from None


def _yaml_problem(exc: yaml.YAMLError) -> str:
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc)
    if mark is not None:
        return f"{problem} at line {mark.line + 1}, column {mark.column + 1}"
    return problem


def load_vehicle_source(ref: str, base_dir: Path | str | None = None) -> dict[str, Any]:
    """Parameters of a vehicle preset or file, as a dict of SI values.

    Parameters
    ----------
    ref : str
        Preset name (``two_axle_lorry``) or path of a YAML file with a ``parameters`` mapping.
    base_dir : path, optional
        Folder relative paths are taken from (the config file's folder).

    Returns
    -------
    dict
        The ``parameters`` mapping (keys of ``VehicleParameters``, SI units).

    Raises
    ------
    ValueError
        On an unknown preset, a missing or unreadable file, malformed YAML or no
        ``parameters`` mapping (the message names the file).

    References
    ----------
    Thesis Table 4.2 (the preset ``two_axle_lorry``).
    """
    data = _vehicle_file(ref, base_dir)[0]
    return dict(data["parameters"])


def _vehicle_file(ref: str, base_dir: Path | str | None) -> tuple[dict[str, Any], Path | None]:
    """A vehicle preset's or file's mapping and the file's path (None for a preset)."""
    text = _preset_text("vehicles", ref)
    if text is None:
        text = _preset_text("articulated", ref)
    where, path = f"preset '{ref}'", None
    if text is None:
        if not (ref.endswith((".yaml", ".yml")) or "/" in ref):
            raise ValueError(
                f"unknown vehicle preset {ref!r}; presets: {', '.join(VEHICLE_PRESETS + ARTICULATED_PRESETS)}, or "
                "give a YAML file path"
            )
        text, path = _read_user_file(ref, base_dir)
        where = str(path)
    data = _parse_yaml(text, where)
    if not isinstance(data, dict) or not isinstance(data.get("parameters"), dict):
        raise ValueError(f"{where}: a vehicle file needs a 'parameters' mapping")
    return data, path


def _is_articulated(data: dict[str, Any]) -> bool:
    """Whether a vehicle file's mapping is an articulated lorry's (its parameters per unit)."""
    params = data.get("parameters")
    return isinstance(params, dict) and any(k in params for k in ("tractor", "trailer", "coupling"))


def load_vehicle_aerodynamics(ref: str, base_dir: Path | str | None = None) -> dict[str, Any]:
    """The coefficient sets a vehicle preset or file names for itself (its ``aerodynamics``).

    A vehicle file may hold ``aerodynamics: {vehicle: <set>, vehicle_on_deck: <set>}``, each a
    coefficient preset's name, a YAML or CSV file's path (relative to the vehicle file's
    folder) or a set inline. A config that does not give ``aerodynamics.vehicle`` or
    ``aerodynamics.vehicle_on_deck`` takes them from here; keys the config gives win.

    Parameters
    ----------
    ref : str
        Vehicle preset name or path of a vehicle YAML file (as ``vehicle.source``).
    base_dir : path, optional
        Folder a relative ``ref`` is taken from (the config file's folder).

    Returns
    -------
    dict
        Those of ``vehicle`` and ``vehicle_on_deck`` the file gives (empty without an
        ``aerodynamics`` mapping); a relative path of a user file made absolute from the
        vehicle file's folder.

    Raises
    ------
    ValueError
        On an unknown preset or an unreadable vehicle file (as :func:`load_vehicle_source`),
        or an ``aerodynamics`` entry that is not a mapping of those keys to a name, a path or
        a mapping (the message names the file).

    References
    ----------
    Thesis 9.2, point 1 (other vehicle types, each with its own coefficients); Tables 4.1
    and 6.4 (the thesis lorry's sets ``ground`` and ``deck``).
    """
    return _own_sets(ref, *_vehicle_file(ref, base_dir))


def _own_sets(ref: str, data: dict[str, Any], path: Path | None) -> dict[str, Any]:
    where = str(path) if path is not None else f"preset '{ref}'"
    aero = data.get("aerodynamics")
    if aero is None:
        return {}
    keys = AERODYNAMICS_KEYS + (TRAILER_AERODYNAMICS_KEYS if _is_articulated(data) else ())
    if not isinstance(aero, dict) or any(k not in keys for k in aero):
        raise ValueError(f"{where}: 'aerodynamics' must be a mapping with the keys {', '.join(keys)} "
                         f"(coefficient presets: {', '.join(COEFFICIENT_PRESETS)}, or a YAML / CSV file's path)")
    out: dict[str, Any] = {}
    for key, value in aero.items():
        if isinstance(value, str):
            is_path = value.endswith((".yaml", ".yml", ".csv")) or "/" in value
            if path is not None and is_path and value not in COEFFICIENT_PRESETS \
                    and not Path(value).expanduser().is_absolute():
                value = str(path.parent / value)  # a user file's own data sit next to it
        elif not isinstance(value, dict):
            raise ValueError(f"{where}: aerodynamics.{key}: give a coefficient preset's name, a file's path or a set "
                             f"inline, got {type(value).__name__}")
        out[key] = value
    return out


def with_vehicle_aerodynamics(data: Any, base_dir: Path | str | None = None,
                              default_source: str = "two_axle_lorry") -> Any:
    """A raw config mapping with the vehicle's own coefficient sets filled in where the config
    gives none (``aerodynamics.vehicle``, ``aerodynamics.vehicle_on_deck``).

    Parameters
    ----------
    data : Any
        The raw config mapping (not changed; a copy is returned when something is filled).
    base_dir : path, optional
        Folder relative paths of the config are taken from.
    default_source : str
        The vehicle of a config without ``vehicle.source`` (``VehicleConfig``'s default).

    Returns
    -------
    Any
        ``data``, or a copy whose ``aerodynamics`` holds the vehicle file's sets
        (:func:`load_vehicle_aerodynamics`) under the keys the config leaves out. Unchanged
        when there is no vehicle (``vehicle: null``), the vehicle names no sets, or the
        vehicle's source cannot be read (its own validator reports that).

    Raises
    ------
    ValueError
        On a malformed ``aerodynamics`` entry of the vehicle file, prefixed
        ``vehicle.source:``.
    """
    if not isinstance(data, dict):
        return data
    vehicle = data.get("vehicle", {})
    if not isinstance(vehicle, dict):
        return data  # null (no vehicle), or a type the model reports
    source = vehicle.get("source", default_source)
    aero = data.get("aerodynamics", {})
    if not isinstance(source, str) or not isinstance(aero, dict):
        return data
    try:
        vehicle_data, path = _vehicle_file(source, base_dir)
    except ValueError:
        return data  # reported under vehicle.source
    if all(k in aero for k in AERODYNAMICS_KEYS + (TRAILER_AERODYNAMICS_KEYS if _is_articulated(vehicle_data)
                                                   else ())):
        return data
    try:
        own = _own_sets(source, vehicle_data, path)
    except ValueError as exc:
        raise ValueError(f"vehicle.source: {exc}") from None
    missing = {k: v for k, v in own.items() if k not in aero}
    if not missing:
        return data
    return {**data, "aerodynamics": {**missing, **aero}}


def load_coefficient_source(ref: str, base_dir: Path | str | None = None) -> dict[str, Any]:
    """A coefficient set from a preset name, a YAML file or a CSV file, as a dict.

    CSV format: a header ``name,c0,c1,c2,c3`` and rows S, L, P, Y, R (and optionally
    dS_dbeta ... dR_dbeta for the incidence derivatives); yaw in degrees, range 0-90.

    Parameters
    ----------
    ref : str
        Preset name (``ground``, ``deck``, or another of :data:`COEFFICIENT_PRESETS`) or path
        of a YAML or CSV file.
    base_dir : path, optional
        Folder relative paths are taken from (the config file's folder).

    Returns
    -------
    dict
        The set's fields (``CoefficientSet``): polynomial constants [-/yaw_unit^k] and
        incidence derivatives [1/rad/yaw_unit^k]; a derived set's ``derivation`` record is
        dropped.

    Raises
    ------
    ValueError
        On an unknown preset, a missing or unreadable file, malformed YAML, or a CSV with a
        wrong header, a short row or a non-numeric constant.

    References
    ----------
    Thesis 4.3.3, equations 4.42-4.43 and Table 4.1 (preset ``ground``); 6.5, equation 6.27
    and Table 6.4 (preset ``deck``).
    """
    text = _preset_text("aero", ref) if ref in COEFFICIENT_PRESETS else None
    where = f"preset '{ref}'"
    if text is None:
        if not (ref.endswith((".yaml", ".yml", ".csv")) or "/" in ref):
            raise ValueError(
                f"unknown coefficient preset {ref!r}; presets: {', '.join(COEFFICIENT_PRESETS)}, "
                "or give a YAML or CSV file path"
            )
        text, path = _read_user_file(ref, base_dir)
        where = str(path)
        if path.suffix.lower() == ".csv":
            return _coefficients_from_csv(text, where)
    data = _parse_yaml(text, where)
    if not isinstance(data, dict):
        raise ValueError(f"{where}: a coefficient file needs a mapping with 'coefficients'")
    data.pop("derivation", None)  # a derived set's record of how it was made (docs/assumptions.md)
    return data


def _coefficients_from_csv(text: str, where: str) -> dict[str, Any]:
    reader = csv.reader(io.StringIO(text))
    rows = [r for r in reader if r and not r[0].lstrip().startswith("#")]
    if not rows:
        raise ValueError(f"{where}: empty CSV")
    header = [h.strip() for h in rows[0]]
    if header != ["name", "c0", "c1", "c2", "c3"]:
        raise ValueError(f"{where}: CSV header must be 'name,c0,c1,c2,c3', got {','.join(header)!r}")
    coefficients: dict[str, list[float]] = {}
    derivatives: dict[str, list[float]] = {}
    for lineno, row in enumerate(rows[1:], start=2):
        if len(row) != 5:
            raise ValueError(f"{where}: row {lineno} has {len(row)} fields, expected 5")
        name = row[0].strip()
        try:
            values = [float(v) for v in row[1:]]
        except ValueError:
            raise ValueError(f"{where}: row {lineno} ({name}) has a non-numeric constant") from None
        if name.startswith("d") and name.endswith("_dbeta"):
            derivatives[name[1:-6]] = values
        else:
            coefficients[name] = values
    return {
        "name": Path(where).stem,
        "source": where,
        "coefficients": coefficients,
        "beta_derivatives": derivatives,
    }


def load_shielding_source(ref: str, base_dir: Path | str | None = None) -> dict[str, Any]:
    """A tower shielding set (``towers.shielding``) from a preset name or a YAML file.

    Parameters
    ----------
    ref : str
        Preset name (``data/shielding/``, e.g. 'thesis_tower') or path of a YAML file (e.g.
        from ``cw aero fit --model gaussian``).
    base_dir : path, optional
        Folder relative paths are taken from (the config file's folder).

    Returns
    -------
    dict
        The set's fields (``ShieldingSet``); a file's ``reconstruction`` and ``fit`` reports
        are dropped.

    Raises
    ------
    ValueError
        On an unknown preset, a missing or unreadable file, malformed YAML or no ``ratios``
        mapping.

    References
    ----------
    Thesis 8.4.2, equations 8.5-8.8 (shielding ratios); the preset reconstructed from
    Table 7.5 (docs/assumptions.md).
    """
    text = _preset_text("shielding", ref) if ref in SHIELDING_PRESETS else None
    if text is not None:
        where = f"shielding preset {ref!r}"
    else:
        if not (ref.endswith((".yaml", ".yml")) or "/" in ref):
            raise ValueError(f"unknown shielding preset {ref!r}; presets: {', '.join(SHIELDING_PRESETS)}, "
                             "or give a YAML file path")
        text, path = _read_user_file(ref, base_dir)
        where = str(path)
    data = _parse_yaml(text, where)
    if not isinstance(data, dict) or "ratios" not in data:
        raise ValueError(f"{where}: a shielding file needs a 'ratios' mapping (docs/presets.md)")
    data = dict(data)
    data.pop("reconstruction", None)
    data.pop("fit", None)
    return data
