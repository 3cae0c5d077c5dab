"""The sweep kinds: ``grid`` (every combination of swept values), ``critical`` (the
accident vehicle speed of each criterion for each value of an outer parameter, thesis
4.7.2 and Figure 4.30) and ``fragility`` (Monte Carlo accident probabilities,
:mod:`.fragility`). Each can run as one of N shards (HPC array jobs, ``cw merge``).

The accident vehicle speed of a criterion is the lowest vehicle speed in the range at
which it fails. The coarse grid of speeds is evaluated in full; the first failing grid
speed and the passing one below it form a bracket that is checked (the lower end must
pass, the upper end fail) and bisected down to the resolution. Monotonicity is not
assumed: a pass above the first failure is counted and reported (``non_monotone``).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..config.loading import ConfigError
from ..config.models import CaseConfig, CriticalSweep, GridSweep
from .execution import run_points
from .points import Point, make_point, parameter_values, range_values


@dataclass
class SweepOutcome:
    """Points and their metrics, plus the critical table for a ``critical`` sweep."""

    kind: str
    swept_paths: list[str]
    points: list[Point]
    metrics: list[dict[str, Any]]
    stages: list[str]
    critical: dict[str, Any] | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    order: list[tuple] = field(default_factory=list)  # per point: (index,) in the plan, or (round, outer index,
    # speed) of a critical sweep: sorting by it gives a single run's order
    shard: tuple[int, int] | None = None  # (I, N) when this is the I-th of N shards
    fragility: dict[str, Any] | None = None


def shard_select(n: int, shard: tuple[int, int] | None) -> list[int]:
    """Indices 0..n-1 of the I-th of N disjoint, strided slices (all without a shard)."""
    if shard is None:
        return list(range(n))
    i, count = shard
    return [k for k in range(n) if k % count == i - 1]


def plan_grid(case: CaseConfig, raw: dict[str, Any], where: str, base_dir: Path | None) -> list[Point]:
    """All points of a grid sweep, validated (nothing runs before every point is valid)."""
    sweep = case.sweep
    assert isinstance(sweep, GridSweep)
    axes = []
    for i, param in enumerate(sweep.parameters):
        axes.append([(param.path, v) for v in parameter_values(param, f"{where}: sweep.parameters[{i}]")])
    paths = [p.path for p in sweep.parameters]
    if len(set(paths)) != len(paths):
        raise ConfigError(f"{where}: sweep.parameters: a key is swept twice")
    if sweep.combine == "zip":
        lengths = {len(a) for a in axes}
        if len(lengths) != 1:
            raise ConfigError(f"{where}: sweep.combine is 'zip' but the value lists differ in length {sorted(lengths)}")
        combos = list(zip(*axes, strict=True))
    else:
        combos = list(itertools.product(*axes))
    return [make_point(raw, tuple(c), where, base_dir, case.seed, case.seed_mode) for c in combos]


def _run_plan(plan, jobs, progress, on_total, backend, journal, shard):
    """Run the shard's slice of a plan; returns the kept indices, points and metrics."""
    keep = shard_select(len(plan), shard)
    points = [plan[k] for k in keep]
    if on_total:
        on_total(len(points))
    return keep, points, run_points(points, jobs, progress, backend, journal=journal)


def run_grid(case, raw, where, base_dir, jobs=None, progress=None, on_total=None, backend="threads", journal=None,
             shard=None) -> SweepOutcome:
    """Evaluate every point of a grid sweep (of the shard's slice)."""
    keep, points, metrics = _run_plan(plan_grid(case, raw, where, base_dir), jobs, progress, on_total, backend,
                                      journal, shard)
    return SweepOutcome(kind="grid", swept_paths=[p.path for p in case.sweep.parameters], points=points,
                        metrics=metrics, stages=["grid"] * len(points), order=[(k,) for k in keep], shard=shard)


def run_fragility(case, raw, where, base_dir, jobs=None, progress=None, on_total=None, backend="threads",
                  journal=None, shard=None) -> SweepOutcome:
    """Every realisation of a fragility sweep (of the shard's slice), and, for a whole sweep,
    its fragility table."""
    from .fragility import aggregate, plan_fragility

    keep, points, metrics = _run_plan(plan_fragility(case, raw, where, base_dir), jobs, progress, on_total, backend,
                                      journal, shard)
    return SweepOutcome(kind="fragility", swept_paths=["vehicle.speed", case.sweep.wind.path, "realisation"],
                        points=points, metrics=metrics, stages=["realisation"] * len(points),
                        order=[(k,) for k in keep], shard=shard,
                        fragility=None if shard is not None else aggregate(case, points, metrics))


def critical_axes(case: CaseConfig, where: str) -> tuple[list[Any], list[float]]:
    """Outer values and coarse vehicle speeds [m/s] of a critical sweep, checked."""
    sweep = case.sweep
    assert isinstance(sweep, CriticalSweep)
    if sweep.outer.path == "vehicle.speed":
        raise ConfigError(f"{where}: sweep.outer.path: the outer parameter cannot be vehicle.speed itself")
    outer_values = parameter_values(sweep.outer, f"{where}: sweep.outer")
    speeds = range_values(sweep.vehicle_speed, "vehicle.speed", f"{where}: sweep.vehicle_speed")
    return outer_values, speeds


def plan_critical(case: CaseConfig, raw: dict[str, Any], where: str, base_dir: Path | None,
                  outer_indices: list[int] | None = None) -> list[Point]:
    """The coarse-grid points of a critical sweep (of the given outer values), validated."""
    outer_values, speeds = critical_axes(case, where)
    path = case.sweep.outer.path
    sel = range(len(outer_values)) if outer_indices is None else outer_indices
    return [
        make_point(raw, ((path, outer_values[oi]), ("vehicle.speed", v)), where, base_dir, case.seed, case.seed_mode)
        for oi in sel
        for v in speeds
    ]


def plan_sweep(case: CaseConfig, raw: dict[str, Any], where: str, base_dir: Path | None) -> list[Point]:
    """Check a sweep without running it: every point it starts from, validated."""
    if case.sweep is None:
        raise ConfigError(f"{where}: sweep: the config has no 'sweep:' section")
    if case.sweep.kind == "grid":
        return plan_grid(case, raw, where, base_dir)
    if case.sweep.kind == "fragility":
        from .fragility import plan_fragility

        return plan_fragility(case, raw, where, base_dir)
    points = plan_critical(case, raw, where, base_dir)
    comp = case.sweep.comparison
    if comp is not None:
        outer_values, _ = critical_axes(case, where)
        c_raw, c_case = comparison_config(raw, comp, outer_values, where, base_dir)
        points += plan_critical(c_case, c_raw, f"{where} (sweep.comparison)", base_dir)
    return points


def _speed_key(v: float) -> float:
    return round(v, 9)


def run_critical(
    case: CaseConfig,
    raw: dict[str, Any],
    where: str,
    base_dir: Path | None,
    jobs: int | None = None,
    progress: Callable[[int], None] | None = None,
    on_total: Callable[[int], None] | None = None,
    backend: str = "threads",
    journal=None,
    shard: tuple[int, int] | None = None,
) -> SweepOutcome:
    """Accident vehicle speeds (thesis 4.7.2) by coarse scan, bracket check and bisection; a
    shard takes its slice of the outer values (each outer value's search is independent)."""
    sweep = case.sweep
    assert isinstance(sweep, CriticalSweep)
    outer_path = sweep.outer.path
    outer_values, speeds = critical_axes(case, where)
    res = float(sweep.resolution)
    criteria = list(sweep.criteria)
    sel = shard_select(len(outer_values), shard)

    def point(o, v) -> Point:
        return make_point(raw, ((outer_path, o), ("vehicle.speed", v)), where, base_dir, case.seed, case.seed_mode)

    # 1. the coarse grid, validated in full before anything runs
    grid_points = plan_critical(case, raw, where, base_dir, sel)
    n_bisect_est = len(sel) * len(criteria) * max(1, math.ceil(math.log2(max(2.0, (speeds[1] - speeds[0]) / res if len(speeds) > 1 else 2.0))))
    if on_total:
        on_total(len(grid_points) + n_bisect_est)
    grid_metrics = run_points(grid_points, jobs, progress, backend, journal=journal)
    all_points = list(grid_points)
    all_metrics = list(grid_metrics)
    stages = ["grid"] * len(grid_points)
    order = [(0, sel[k // len(speeds)], speeds[k % len(speeds)]) for k in range(len(grid_points))]
    known: dict[tuple[int, float], dict[str, Any]] = {}
    for k, (pt, m) in enumerate(zip(grid_points, grid_metrics, strict=True)):
        oi = sel[k // len(speeds)]
        known[(oi, _speed_key(pt.values[1][1]))] = m

    # 2. brackets per (outer value, criterion)
    brackets: dict[tuple[int, str], list[float]] = {}
    status: dict[tuple[int, str], str] = {}
    non_monotone: dict[tuple[int, str], int] = {}
    for oi in sel:
        for crit in criteria:
            fails = [bool(known[(oi, _speed_key(v))][crit]) for v in speeds]
            key = (oi, crit)
            if not any(fails):
                status[key] = "none_in_range"
                non_monotone[key] = 0
                continue
            first = fails.index(True)
            non_monotone[key] = sum(1 for f in fails[first + 1 :] if not f)
            if first == 0:
                status[key] = "at_range_start"
                brackets[key] = [speeds[0], speeds[0]]
            else:
                status[key] = "found"
                brackets[key] = [speeds[first - 1], speeds[first]]

    # 3. bisection rounds, all open brackets in parallel; each speed simulated once
    base = speeds[0]

    def midpoint(lo: float, hi: float) -> float:
        """Middle of a bracket on the resolution grid anchored at the first speed."""
        mid = base + round((lo + 0.5 * (hi - lo) - base) / res) * res
        if mid <= lo + 1e-9 or mid >= hi - 1e-9:
            mid = base + round((lo + res - base) / res) * res
        return mid

    round_no = 0
    while True:
        round_no += 1
        wanted: dict[tuple[int, float], float] = {}
        for (oi, _crit), (lo, hi) in brackets.items():
            if hi - lo > res * (1 + 1e-9):
                mid = midpoint(lo, hi)
                k = (oi, _speed_key(mid))
                if k not in known:
                    wanted[k] = mid
        if not wanted:
            break
        new_keys = sorted(wanted)
        new_points = [point(outer_values[oi], wanted[(oi, sk)]) for oi, sk in new_keys]
        new_metrics = run_points(new_points, jobs, progress, backend, journal=journal)
        for k, pt, m in zip(new_keys, new_points, new_metrics, strict=True):
            known[k] = m
            all_points.append(pt)
            all_metrics.append(m)
            stages.append("bisection")
            order.append((round_no, k[0], pt.values[1][1]))
        for key, (lo, hi) in list(brackets.items()):
            oi, crit = key
            if hi - lo > res * (1 + 1e-9):
                mid = midpoint(lo, hi)
                if known[(oi, _speed_key(mid))][crit]:
                    brackets[key] = [lo, mid]
                else:
                    brackets[key] = [mid, hi]

    table: dict[str, Any] = {"outer_path": outer_path, "outer_values": [outer_values[oi] for oi in sel],
                             "outer_index": list(sel), "criteria": criteria}
    for crit in criteria:
        acc = []
        st = []
        nm = []
        for oi in sel:
            key = (oi, crit)
            st.append(status[key])
            nm.append(non_monotone[key])
            acc.append(round(brackets[key][1] * 3.6, 9) if key in brackets else math.nan)
        table[f"accident_vehicle_speed_{crit}"] = np.array(acc)
        table[f"status_{crit}"] = st
        table[f"non_monotone_{crit}"] = np.array(nm)
    outcome = SweepOutcome(
        kind="critical",
        swept_paths=[outer_path, "vehicle.speed"],
        points=all_points,
        metrics=all_metrics,
        stages=stages,
        critical=table,
        order=order,
        shard=shard,
    )
    if sweep.comparison is not None:
        comp = sweep.comparison
        c_raw, c_case = comparison_config(raw, comp, outer_values, where, base_dir)
        c_out = run_critical(c_case, c_raw, f"{where} (sweep.comparison)", base_dir, jobs, progress, None, backend,
                             journal=journal, shard=shard)
        c_out.critical["label"] = comp.label
        outcome.extra["comparisons"] = [(comp.group, c_out)]
    return outcome


def comparison_config(raw: dict[str, Any], comp, outer_values, where: str, base_dir):
    """The raw mapping and validated case of a critical sweep's comparison."""
    import copy

    from ..config.loading import set_dotted, validate_case

    data = copy.deepcopy(raw)
    sweep = data["sweep"]
    sweep.pop("comparison", None)
    for path, value in comp.set.items():
        set_dotted(data, path, value)
    sweep = data["sweep"]
    sweep["outer"] = {"path": comp.outer_path or sweep["outer"]["path"], "values": list(outer_values)}
    return data, validate_case(data, f"{where} (sweep.comparison)", base_dir)


def run_sweep(case, raw, where, base_dir, jobs=None, progress=None, on_total=None, backend="threads", journal=None,
              shard=None) -> SweepOutcome:
    """Run the sweep a case's ``sweep:`` section describes.

    Parameters
    ----------
    case, raw : CaseConfig, dict
        The validated config and the raw mapping it came from (points are built from it).
    where : str
        Name of the config (file) for messages.
    base_dir : Path or None
        Folder of the config, for relative paths.
    jobs : int, optional
        Parallel workers (None or 0: all cores).
    progress, on_total : callable, optional
        Called with the number of points finished, and with the expected total.
    backend : str
        joblib backend, ``threads``, ``processes`` or ``dask``.
    journal : execution.Journal, optional
        Finished points (skipped when resuming) and where new ones are recorded.
    shard : (int, int), optional
        Run only the I-th of N disjoint slices of the points (``cw sweep --shard I/N``).
    """
    if case.sweep is None:
        raise ConfigError(f"{where}: sweep: the config has no 'sweep:' section")
    run = {"grid": run_grid, "critical": run_critical, "fragility": run_fragility}[case.sweep.kind]
    return run(case, raw, where, base_dir, jobs, progress, on_total, backend, journal=journal, shard=shard)
