"""Sweep points: swept values, stable human-readable point ids, per-point configs (the
parameter studies of thesis 4.7.2, 4.7.3 and 8.6).

A point is an ordered mapping of dotted config paths to SI values. Its id lists them as
``path=value`` joined by ``;`` with vehicle speeds in km/h, e.g.
``wind.gust.speed=30;vehicle.speed=100 km/h``; the id never depends on the order points
run in, and in ``per_point`` seed mode it determines the point's random seed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..config.case import CaseSpec
from ..config.loading import check_key_path
from ..config.models import CaseConfig, SweepParameter, ValueRange
from ..config.units import kmh, parse_speed
from ..errors import ConfigError
from ..seeds import point_seed

SPEED_PATHS = {"vehicle.speed"}


def _to_number(value: Any, path: str, where: str) -> Any:
    if isinstance(value, str):
        try:
            return parse_speed(value)
        except ValueError as exc:
            raise ConfigError(f"{where}: {exc}") from None
    return value


MAX_RANGE_VALUES = 100_000
"""Values one range may hold (a sweep's total is bounded by its ``max_points``)."""


def range_values(rng: ValueRange, path: str, where: str, max_values: int = MAX_RANGE_VALUES) -> list[float]:
    """Inclusive arithmetic range, in SI (km/h strings converted to m/s).

    ``where`` is the key path of the range itself, prefixed by the file, e.g.
    ``configs/x.yaml: sweep.vehicle_speed``.

    Parameters
    ----------
    rng : ValueRange
        start, stop and step [unit of the swept key; speed strings such as "20 km/h"].
    path : str
        Dotted config path the range sweeps (e.g. "vehicle.speed").
    where : str
        Where the range is, for messages.
    max_values : int
        Most values allowed [-].

    Returns
    -------
    list of float
        start, start + step, ... up to stop (within 1e-9 of a step) [SI unit of the key;
        speeds in m/s].

    Raises
    ------
    ConfigError
        If a bound or the step is not a finite number or speed, the step is not positive,
        stop < start, or the range holds more than ``max_values`` values.
    """
    start = _to_number(rng.start, path, f"{where}.start")
    stop = _to_number(rng.stop, path, f"{where}.stop")
    step = _to_number(rng.step, path, f"{where}.step")
    n = range_count(rng, path, where, (start, stop, step))
    if n > max_values:
        raise ConfigError(f"{where}: {n} values from {start:g} to {stop:g} by {step:g} exceed the limit of "
                          f"{max_values} values of one range; use a coarser step (or raise sweep.max_points)")
    return [float(start + i * step) for i in range(n)]


def range_count(rng: ValueRange, path: str, where: str, numbers=None) -> int:
    """How many values an inclusive range holds, counted without building them (so that a
    step of 1e-9 is refused at once, not after filling the memory).

    Parameters
    ----------
    rng : ValueRange
        start, stop and step [unit of the swept key; speed strings accepted].
    path : str
        Dotted config path the range sweeps.
    where : str
        Where the range is, for messages.
    numbers : (float, float, float), optional
        start, stop, step already converted to SI; read from ``rng`` when None.

    Returns
    -------
    int
        floor((stop - start) / step + 1e-9) + 1 [-].

    Raises
    ------
    ConfigError
        If a bound or the step is not a finite number, the step is not positive, stop <
        start, or the range holds more than 10^12 values.
    """
    if numbers is None:
        numbers = tuple(_to_number(getattr(rng, k), path, f"{where}.{k}") for k in ("start", "stop", "step"))
    start, stop, step = numbers
    for name, v in (("start", start), ("stop", stop), ("step", step)):
        if not isinstance(v, int | float) or isinstance(v, bool):
            raise ConfigError(f"{where}.{name}: expected a number, got {v!r}")
        if not math.isfinite(v):
            raise ConfigError(f"{where}.{name}: must be a finite number, got {v!r}")
    if step <= 0:
        raise ConfigError(f"{where}.step: must be positive, got {step!r}")
    if stop < start:
        raise ConfigError(f"{where}: stop {stop!r} is below start {start!r}")
    ratio = (stop - start) / step
    if not math.isfinite(ratio) or ratio > 1e12:
        raise ConfigError(f"{where}: from {start:g} to {stop:g} by {step:g} is more than 10^12 values")
    return int(math.floor(ratio + 1e-9)) + 1


def parameter_values(param: SweepParameter, where: str) -> list[Any]:
    """The values of one swept parameter, after checking that its path is a config key.

    Parameters
    ----------
    param : SweepParameter
        The parameter: its dotted ``path`` and either ``values`` or a ``range``.
    where : str
        Where the parameter is, for messages.

    Returns
    -------
    list
        The values, speed strings converted to m/s, other values as given [SI unit of the
        key].

    Raises
    ------
    ConfigError
        If the path is not a config key, a value is a bad speed string or not finite, or the
        range is invalid (`range_values`).
    """
    try:
        check_key_path(param.path)
    except ConfigError as exc:
        raise ConfigError(f"{where}.path: {exc}") from None
    if param.values is not None:
        values = [_to_number(v, param.path, f"{where}.values[{i}]") for i, v in enumerate(param.values)]
        seen: dict[str, int] = {}
        for i, v in enumerate(values):
            if isinstance(v, float) and not math.isfinite(v):
                raise ConfigError(f"{where}.values[{i}]: must be a finite number, got {v!r}")
            text = format_value(param.path, v)
            if text in seen:  # (one point id for both: computed twice, stored once)
                raise ConfigError(f"{where}.values[{i}]: {param.values[i]!r} repeats values[{seen[text]}] "
                                  f"({param.path}={text}); give each value once")
            seen[text] = i
        return values
    assert param.range is not None
    return range_values(param.range, param.path, f"{where}.range")


def format_value(path: str, value: Any) -> str:
    """Canonical text of a swept value in a point id.

    Parameters
    ----------
    path : str
        Dotted config path of the value.
    value : object
        The value [SI; vehicle speeds in m/s].

    Returns
    -------
    str
        Vehicle speeds in km/h ("100 km/h"), floats with 10 significant digits, anything
        else as ``str``.
    """
    if path in SPEED_PATHS and isinstance(value, int | float):
        return f"{kmh(value):.10g} km/h"
    if isinstance(value, float):
        return f"{value:.10g}"
    return str(value)


@dataclass(frozen=True)
class Point:
    """One sweep point: its swept values (SI), id and validated case.

    Attributes
    ----------
    values : tuple of (str, object)
        The swept (dotted path, value) pairs, in the sweep's order [SI; speeds in m/s].
    case : CaseConfig
        The validated case of the point.
    seed : int
        The point's random seed [-].
    base_dir : pathlib.Path, optional
        The config's folder, for relative bridge-file paths.
    road_seed : int, optional
        The road's own seed when it differs from the point's (fragility) [-].
    """

    values: tuple[tuple[str, Any], ...]
    case: CaseConfig
    seed: int
    base_dir: Path | None = None  # the config's folder, for relative bridge-file paths
    road_seed: int | None = None  # the road's own seed when it differs from the point's (fragility)

    @property
    def id(self) -> str:
        """The point id (`point_id` of ``values``)."""
        return point_id(self.values)


def point_id(values: tuple[tuple[str, Any], ...]) -> str:
    """The stable, human-readable id of a point.

    Parameters
    ----------
    values : tuple of (str, object)
        The swept (dotted path, value) pairs [SI; speeds in m/s].

    Returns
    -------
    str
        ``path=value`` pairs (`format_value`) joined by ``;``, e.g.
        ``wind.gust.speed=30;vehicle.speed=100 km/h``; a key set to null is left out (a rigid
        class's ``aerodynamics.trailer`` beside an articulated class in a site's fleet: its
        points keep the ids, and so the seeds, they have in a fleet without one).
    """
    return ";".join(f"{path}={format_value(path, v)}" for path, v in values if v is not None)


def make_point(spec: CaseSpec, values: tuple[tuple[str, Any], ...]) -> Point:
    """The sweep point of ``values``: the case with them set (without its ``sweep:``),
    validated, and its seed (the case's own in ``common`` seed mode, else from the point id).

    Parameters
    ----------
    spec : CaseSpec
        The sweep's case.
    values : tuple of (str, object)
        The swept (dotted path, value) pairs [SI; speeds in m/s].

    Returns
    -------
    Point

    Raises
    ------
    ConfigError
        If the case with the values set is not valid.
    """
    pid = point_id(values)
    case = spec.with_values(values, f"{spec.where} (sweep point {pid})").config
    root = spec.config
    seed = root.seed if root.seed_mode == "common" else point_seed(root.seed, pid)
    return Point(values=values, case=case, seed=seed, base_dir=spec.base_dir)


def parameter_count(param: SweepParameter, where: str) -> int:
    """How many values a swept parameter has, without building a range.

    Parameters
    ----------
    param : SweepParameter
        The parameter.
    where : str
        Where the parameter is, for messages.

    Returns
    -------
    int
        The number of values [-].

    Raises
    ------
    ConfigError
        For an invalid range (`range_count`).
    """
    if param.values is not None:
        return len(param.values)
    assert param.range is not None
    return range_count(param.range, param.path, f"{where}.range")


def check_sweep_size(count: int, limit: int, what: str, where: str) -> None:
    """Refuse a sweep of more than ``limit`` points, naming both (sweep.max_points raises it).

    Parameters
    ----------
    count : int
        Points the sweep would run [-].
    limit : int
        ``sweep.max_points`` [-].
    what : str
        How the count comes about, for the message (e.g. "3 x 4 values").
    where : str
        The config, for the message.

    Raises
    ------
    ConfigError
        If ``count`` > ``limit``.
    """
    if count > limit:
        raise ConfigError(f"{where}: sweep: {what} make {count} points, more than sweep.max_points = {limit}; "
                          "raise sweep.max_points to run it (at a few hundredths of a second per point and core)")


def check_time_steps(points: list[Point], where: str) -> None:
    """Refuse a sweep whose time step is beyond the vehicle's RK4 stability limit, before
    anything runs (checked at the lowest and highest vehicle speed of the plan).

    Parameters
    ----------
    points : list of Point
        The planned points; those without a vehicle are skipped.
    where : str
        The config, for the message.

    Raises
    ------
    ConfigError
        If ``simulation.time_step`` [s] exceeds the stability limit at either speed.

    References
    ----------
    Thesis 4.6.1 (the fourth-order Runge-Kutta integration of the vehicle model).
    """
    from ..vehicle.simulate import check_time_step

    with_vehicle = [p for p in points if p.case.vehicle is not None]
    if not with_vehicle:
        return
    lo = min(with_vehicle, key=lambda p: p.case.vehicle.speed)
    hi = max(with_vehicle, key=lambda p: p.case.vehicle.speed)
    for p in {id(lo): lo, id(hi): hi}.values():
        check_time_step(p.case, where=f"{where} (sweep point {p.id})")
