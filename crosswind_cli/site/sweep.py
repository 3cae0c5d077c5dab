"""A site's warning table as one cw sweep (part 17): the site's case with a ``fragility`` sweep
whose groups are the fleet's classes x the direction sectors (thesis 9.2, recommendation 4: the
fragility from many realisations of the wind; chapters 4 and 8 for the vehicle and the tower).

Each group is the case with

* ``vehicle.source`` the class's vehicle and ``aerodynamics`` its own coefficient sets where the
  case names its own vehicle's (a set borrowed from one vehicle is not evidence about another:
  a case that names another set is refused for a fleet of several classes);
* ``wind.bearing`` the sector's centre beside the site's ``road_bearing`` (part 16 turns them
  into the angle to the road and the side), ``wind.reference_height`` the anemometer's height
  and the log profile over the case's z0 (the site's terrain);
* vehicle speeds the class's legal and advisory speeds;

and the swept wind is ``wind.mean_speed``: each anemometer mean of ``wind_speeds`` times the
exposure factor from the anemometer's terrain to the site's (:mod:`crosswind_cli.wind.anemometer`,
Wieringa's blending height). Traffic in the backward lanes is the forward run with the wind from
the opposite sector (the same angle to the vehicle; the lane's own place on the deck and the
tower's side are the forward lanes': docs/assumptions.md). A (speed, wind) whose mean relative
wind turns past the coefficient tables' yaw range (a tail wind faster than the vehicle) is
outside the model: :func:`in_model_range` marks it, and the table leaves it out. The sweep is a plain cw config: its
points, journal, resume, shards, ``cw merge`` and the Dask and Slurm backends are the sweep
machinery's own.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import numpy as np

from ..case import Case
from ..config.presets import load_vehicle_aerodynamics
from ..config.site import SiteConfig
from ..errors import ConfigError
from ..wind.anemometer import BLENDING_HEIGHT, exposure_factor


def sector_centres(site: SiteConfig) -> list[float]:
    """Centres of the table's direction sectors, clockwise from the climate's first centre (0:
    north) [deg from north]."""
    first = getattr(site.climate, "first_centre", 0.0) if site.climate is not None else 0.0
    return [float((first + i * 360.0 / site.sectors) % 360.0) for i in range(site.sectors)]


def site_exposure(site: SiteConfig, case: Any, where: str) -> float:
    """The anemometer's mean carried to the site's terrain at the anemometer's height [-]
    (exactly 1 over the same z0).

    Raises
    ------
    ConfigError
        If the terrains differ and the anemometer stands above the blending height (the two
        profiles have met below it: its terrain no longer shows; give the site's z0 to it).
    """
    z0_a, z0_s = site.anemometer.roughness_length, float(case.wind.roughness_length)
    if math.isclose(z0_a, z0_s):
        return 1.0
    if site.anemometer.height > BLENDING_HEIGHT:
        raise ConfigError(f"{where}: anemometer.height: {site.anemometer.height:g} m is above the {BLENDING_HEIGHT:g} m "
                          f"blending height, where its terrain (roughness_length {z0_a:g} m) no longer differs from "
                          f"the site's ({z0_s:g} m): give it the site's roughness_length")
    return exposure_factor(site.anemometer.height, z0_a, z0_s)


def group_name(vehicle: str, centre: float) -> str:
    """A group's name: the vehicle's name and the sector's centre, e.g. ``van_030``."""
    stem = Path(vehicle).stem if ("/" in vehicle or vehicle.endswith((".yaml", ".yml"))) else vehicle
    safe = "".join(ch if ch.isalnum() or ch in "_-" else "_" for ch in stem)
    return f"{safe}_{round(centre * 10) / 10:05.1f}".replace(".0", "").replace(".", "p")


def _class_source(vehicle: str, site_dir: Path) -> str:
    path = Path(vehicle)
    if vehicle.endswith((".yaml", ".yml")) or "/" in vehicle:
        return str((site_dir / path).resolve()) if not path.is_absolute() else vehicle
    return vehicle


def _aerodynamics_keys(site: SiteConfig, case: Case, sources: list[str], where: str) -> dict[str, list[str]]:
    """Per aerodynamics key the case names, each class's set in the case vehicle's role."""
    raw_aero = case.raw.get("aerodynamics") or {}
    own = load_vehicle_aerodynamics(case.config.vehicle.source, case.base_dir)
    out: dict[str, list[str]] = {}
    for key in ("vehicle", "vehicle_on_deck"):
        given = raw_aero.get(key)
        if given is None:
            continue  # each class's own set applies (with_vehicle_aerodynamics)
        role = next((r for r, name in own.items() if isinstance(given, str) and name == given), None)
        if role is None:
            if len(set(sources)) > 1:
                raise ConfigError(f"{where}: case: its aerodynamics.{key} ({given!r}) is not one of its vehicle's own "
                                  f"sets ({', '.join(f'{r}: {n}' for r, n in own.items())}); the fleet's classes "
                                  "need their own coefficients: leave the key out of the case or name its vehicle's "
                                  "own set, which each class then replaces by its own")
            out[key] = [given] * len(sources)
            continue
        sets, trailers = [], []
        for src in sources:
            theirs = load_vehicle_aerodynamics(src, None)
            if role not in theirs or not isinstance(theirs[role], str):
                raise ConfigError(f"{where}: fleet: vehicle {src!r} has no coefficient set of its own for "
                                  f"aerodynamics.{role} (the case's {key} is its vehicle's {role} set)")
            sets.append(theirs[role])
            # an articulated class's trailer takes its own set in the same role
            trailers.append(theirs.get(TRAILER_ROLE[role]) if "trailer" in theirs else None)
        out[key] = sets
        if any(t is not None for t in trailers):
            out[TRAILER_ROLE[key]] = trailers
    return out


TRAILER_ROLE = {"vehicle": "trailer", "vehicle_on_deck": "trailer_on_deck"}
"""The trailer's coefficient set in each of the vehicle's roles (an articulated lorry's)."""


def in_model_range(config: Any, speeds: list[float], winds: list[float]) -> np.ndarray:
    """Whether the mean relative wind's yaw at each (vehicle speed, case wind) lies inside the
    vehicle's coefficient sets' yaw range [-] (thesis 4.3.3: the quasi-steady loads are fitted
    on 0-90 deg; a tail wind faster than the vehicle along the road turns the relative wind past
    90 deg, where cw clips the yaw: a result there is not the vehicle's, docs/assumptions.md).

    Parameters
    ----------
    config : CaseConfig
        A group's case (its wind direction, profile and height; its coefficient sets).
    speeds : list of float
        Vehicle speeds [m/s].
    winds : list of float
        The swept ``wind.mean_speed`` values [m/s, at the wind's reference height].

    Returns
    -------
    ndarray of bool (len(speeds), len(winds))
    """
    wind = config.wind
    theta = math.radians(wind.road_angle)
    factor = wind.speed_factor(config.wind_height)
    limits = []
    aero = config.aerodynamics
    for cs in (aero.vehicle, getattr(aero, "vehicle_on_deck", None) if getattr(config, "bridge", None) else None):
        if cs is None:
            continue
        lo, hi = cs.yaw_range
        if cs.yaw_unit == "rad":
            lo, hi = math.degrees(lo), math.degrees(hi)
        limits.append((lo, hi))
    out = np.ones((len(speeds), len(winds)), dtype=bool)
    for a, v in enumerate(speeds):
        for b, u in enumerate(winds):
            uu = u * factor
            yaw = math.degrees(math.atan2(uu * math.sin(theta), v + uu * math.cos(theta)))
            out[a, b] = all(lo - 1e-9 <= yaw <= hi + 1e-9 for lo, hi in limits)
    return out


def site_case(site: SiteConfig, case: Case, site_path: Path | str) -> tuple[Case, dict[str, Any]]:
    """The site's sweep: its case with a ``fragility`` sweep of classes x sectors (module docstring).

    Parameters
    ----------
    site : SiteConfig
        The site.
    case : Case
        The case the site names (its own ``sweep`` is not used).
    site_path : path
        The site file, for messages and relative vehicle files.

    Returns
    -------
    (Case, dict)
        The sweep's case, and the layout: ``classes`` (the fleet's vehicle names), ``centres``
        [deg], ``exposure`` [-], ``speeds`` per class [m/s], ``groups`` [class][sector] names,
        ``in_range`` [class][sector] (speeds x winds) of :func:`in_model_range`.

    Raises
    ------
    ConfigError
        If the case has no turbulence (the realisations are its seeds), no vehicle, or names a
        coefficient set of its own vehicle that a class lacks.
    """
    where = str(site_path)
    site_dir = Path(site_path).parent
    cfg = case.config
    if cfg.vehicle is None:
        raise ConfigError(f"{where}: case: {site.case} has no vehicle (vehicle: null): the site runs its fleet on it")
    if cfg.wind is None or cfg.wind.turbulence is None:
        raise ConfigError(f"{where}: case: {site.case} has no wind.turbulence: a warning table's fragility comes from "
                          "turbulent realisations (give wind.turbulence: {} for Kaimal's)")
    if getattr(cfg, "traffic", None) is not None:
        raise ConfigError(f"{where}: case: {site.case} is a traffic run; a site runs one vehicle at a time")
    exposure = site_exposure(site, cfg, where)
    centres = sector_centres(site)
    sources = [_class_source(c.vehicle, site_dir) for c in site.fleet]
    aero = _aerodynamics_keys(site, case, sources, where)
    raw = copy.deepcopy(case.raw)
    raw.pop("sweep", None)
    wind = dict(raw.get("wind") or {})
    for key in ("from_side", "direction", "bearing", "road_bearing"):
        wind.pop(key, None)
    wind["road_bearing"] = float(site.road_bearing)
    wind["bearing"] = centres[0]
    wind["reference_height"] = float(site.anemometer.height)
    wind["profile"] = {"kind": "log", "roughness_length": float(cfg.wind.roughness_length)}
    raw["wind"] = wind
    raw["seed_mode"] = "per_point"
    groups, names = [], []
    for c, (cls, src) in enumerate(zip(site.fleet, sources, strict=True)):
        row = []
        for centre in centres:
            name = group_name(cls.vehicle, centre)
            if name in names or name in row:
                name = f"{name}_c{c + 1}"
            settings: dict[str, Any] = {"vehicle.source": src}
            for key, sets in aero.items():  # (a rigid class's trailer set null: every group sets the same keys)
                settings[f"aerodynamics.{key}"] = sets[c]
            settings["wind.bearing"] = centre
            groups.append({"name": name, "set": settings,
                           "vehicle_speeds": [float(v) for v in (cls.legal_speed, *cls.advisory_speeds)]})
            row.append(name)
        names += row
    raw["sweep"] = {
        "kind": "fragility",
        "wind": {"path": "wind.mean_speed", "values": [float(u * exposure) for u in site.wind_speeds]},
        "vehicle_speeds": [float(site.fleet[0].legal_speed)],
        "realisations": site.realisations,
        "criteria": list(site.criteria),
        "confidence": site.acceptance.level,
        "probability_levels": [site.acceptance.probability],
        "max_points": site.max_points,
        "groups": groups,
    }
    built = Case.from_dict(raw, base_dir=case.base_dir, where=f"{where} (the site's sweep on {site.case})")
    winds = raw["sweep"]["wind"]["values"]
    in_range = [[in_model_range(built.with_values(g["set"]).config, g["vehicle_speeds"], winds)
                 for g in groups[i * len(centres):(i + 1) * len(centres)]] for i in range(len(site.fleet))]
    layout = {"classes": [c.vehicle for c in site.fleet], "centres": centres, "exposure": exposure,
              "speeds": [[float(v) for v in (c.legal_speed, *c.advisory_speeds)] for c in site.fleet],
              "groups": [names[i * len(centres):(i + 1) * len(centres)] for i in range(len(site.fleet))],
              "in_range": in_range}
    return built, layout


__all__ = ["group_name", "in_model_range", "sector_centres", "site_case", "site_exposure"]
