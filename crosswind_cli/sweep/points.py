"""Sweep points: swept values, stable human-readable point ids, per-point configs.

A point is an ordered mapping of dotted config paths to SI values. Its id lists them as
``path=value`` joined by ``;`` with vehicle speeds in km/h, e.g.
``wind.gust.speed=30;vehicle.speed=100 km/h``; the id never depends on the order points
run in, and in ``per_point`` seed mode it determines the point's random seed.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..config.loading import ConfigError, check_key_path, set_dotted, validate_case
from ..config.models import CaseConfig, SweepParameter, ValueRange
from ..config.units import parse_speed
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
    step of 1e-9 is refused at once, not after filling the memory)."""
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
    """The values of one swept parameter, after checking that its path is a config key."""
    try:
        check_key_path(param.path)
    except ConfigError as exc:
        raise ConfigError(f"{where}.path: {exc}") from None
    if param.values is not None:
        values = [_to_number(v, param.path, f"{where}.values[{i}]") for i, v in enumerate(param.values)]
        for i, v in enumerate(values):
            if isinstance(v, float) and not math.isfinite(v):
                raise ConfigError(f"{where}.values[{i}]: must be a finite number, got {v!r}")
        return values
    assert param.range is not None
    return range_values(param.range, param.path, f"{where}.range")


def format_value(path: str, value: Any) -> str:
    """Canonical text of a swept value in a point id."""
    if path in SPEED_PATHS and isinstance(value, int | float):
        return f"{value * 3.6:.10g} km/h"
    if isinstance(value, float):
        return f"{value:.10g}"
    return str(value)


@dataclass(frozen=True)
class Point:
    """One sweep point: its swept values (SI), id and validated case."""

    values: tuple[tuple[str, Any], ...]
    case: CaseConfig
    seed: int
    base_dir: Path | None = None  # the config's folder, for relative bridge-file paths
    road_seed: int | None = None  # the road's own seed when it differs from the point's (fragility)

    @property
    def id(self) -> str:
        return point_id(self.values)


def point_id(values: tuple[tuple[str, Any], ...]) -> str:
    return ";".join(f"{path}={format_value(path, v)}" for path, v in values)


def make_point(
    raw: dict[str, Any], values: tuple[tuple[str, Any], ...], where: str, base_dir: Path | None, root_seed: int, seed_mode: str
) -> Point:
    """Apply the swept values to the raw config and validate the point's case."""
    data = copy.deepcopy(raw)
    data.pop("sweep", None)
    for path, v in values:
        set_dotted(data, path, v)
    pid = point_id(values)
    case = validate_case(data, f"{where} (sweep point {pid})", base_dir)
    seed = root_seed if seed_mode == "common" else point_seed(root_seed, pid)
    return Point(values=values, case=case, seed=seed, base_dir=base_dir)


def parameter_count(param: SweepParameter, where: str) -> int:
    """How many values a swept parameter has, without building a range."""
    if param.values is not None:
        return len(param.values)
    assert param.range is not None
    return range_count(param.range, param.path, f"{where}.range")


def check_sweep_size(count: int, limit: int, what: str, where: str) -> None:
    """Refuse a sweep of more than ``limit`` points, naming both (sweep.max_points raises it)."""
    if count > limit:
        raise ConfigError(f"{where}: sweep: {what} make {count} points, more than sweep.max_points = {limit}; "
                          "raise sweep.max_points to run it (at a few hundredths of a second per point and core)")


def check_time_steps(points: list[Point], where: str) -> None:
    """Refuse a sweep whose time step is beyond the vehicle's RK4 stability limit, before
    anything runs (checked at the lowest and highest vehicle speed of the plan)."""
    from ..vehicle.simulate import check_time_step

    with_vehicle = [p for p in points if p.case.vehicle is not None]
    if not with_vehicle:
        return
    lo = min(with_vehicle, key=lambda p: p.case.vehicle.speed)
    hi = max(with_vehicle, key=lambda p: p.case.vehicle.speed)
    for p in {id(lo): lo, id(hi): hi}.values():
        check_time_step(p.case, where=f"{where} (sweep point {p.id})")
