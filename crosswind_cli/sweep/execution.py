"""Running many points in parallel with joblib, in a deterministic order.

Results come back in the order the points were given, whatever the number of workers or
the backend, so that any ``--jobs`` gives identical results. Two joblib backends:

* ``threads`` (default): the RK4 kernel releases the GIL (``nogil=True``), so threads run
  it in parallel without the start-up cost of worker processes;
* ``processes``: joblib's loky worker processes (for GIL-bound work or isolation).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from typing import Any

from joblib import Parallel, delayed

from ..vehicle.simulate import simulate
from .points import Point


def evaluate_point(point: Point) -> dict[str, Any]:
    """Simulate one point and return its safety metrics (runs in a worker)."""
    result = simulate(point.case, seed=point.seed, base_dir=point.base_dir)
    return result.point_metrics()


def resolve_jobs(jobs: int | None) -> int:
    """Workers to use: ``None`` or 0 means all cores; negative counts back from all cores."""
    n_cpu = os.cpu_count() or 1
    if jobs is None or jobs == 0:
        return n_cpu
    if jobs < 0:
        return max(1, n_cpu + 1 + jobs)
    return jobs


BACKENDS = ("threads", "processes")


def run_points(
    points: Sequence[Point],
    jobs: int | None = None,
    progress: Callable[[int], None] | None = None,
    backend: str = "threads",
) -> list[dict[str, Any]]:
    """Evaluate points, in parallel when ``jobs`` > 1, returning metrics in input order."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    n_jobs = resolve_jobs(jobs)
    if not points:
        return []
    if n_jobs == 1 or len(points) == 1:
        out = []
        for pt in points:
            out.append(evaluate_point(pt))
            if progress:
                progress(1)
        return out
    parallel = Parallel(
        n_jobs=n_jobs,
        return_as="generator",
        batch_size="auto",
        prefer="threads" if backend == "threads" else "processes",
    )
    out = []
    for res in parallel(delayed(evaluate_point)(pt) for pt in points):
        out.append(res)
        if progress:
            progress(1)
    return out
