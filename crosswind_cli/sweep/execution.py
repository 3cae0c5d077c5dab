"""Running many points in parallel with joblib, in a deterministic order (the many runs of the
parameter studies of thesis 4.7.2 and 8.6 and of the Monte Carlo of 9.2).

Results come back in the order the points were given, whatever the number of workers or
the backend, so that any ``--jobs`` gives identical results. Three joblib backends:

* ``threads`` (default): the RK4 kernel releases the GIL (``nogil=True``), so threads run
  it in parallel without the start-up cost of worker processes;
* ``processes``: joblib's loky worker processes (for GIL-bound work or isolation);
* ``dask``: joblib's Dask backend on an existing dask.distributed cluster (the ``dask``
  extra).

A :class:`Journal` records finished points so that a killed sweep resumes.
"""

from __future__ import annotations

import contextlib
import json
import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from ..atomic import refusal
from ..errors import ConfigError, OutputError
from ..simulation import simulate
from ..values import jsonable
from .points import Point


def evaluate_point(point: Point) -> dict[str, Any]:
    """Simulate one point and return its safety metrics (runs in a worker).

    Parameters
    ----------
    point : Point
        The point: its case, seed, base folder and road seed.

    Returns
    -------
    dict
        The run's point metrics (units as ``METRIC_UNITS``, plus comfort when enabled).
    """
    result = simulate(point.case, seed=point.seed, base_dir=point.base_dir, road_seed=point.road_seed)
    return result.point_metrics()


def die_with_parent() -> None:
    """In a worker process: ask Linux to kill it when its parent dies (``PR_SET_PDEATHSIG``),
    so that a sweep killed with SIGKILL leaves no worker running; elsewhere a no-op (the
    workers then end when they find their parent gone)."""
    import ctypes
    import signal
    import sys

    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass
    if os.getppid() == 1:  # the parent died before the request took effect
        os._exit(1)


def resolve_jobs(jobs: int | None) -> int:
    """Workers to use: ``None`` or 0 means all cores; negative counts back from all cores.

    Parameters
    ----------
    jobs : int, optional
        Requested workers: > 0 as given, None or 0 all cores, -1 all cores, -2 all but one...

    Returns
    -------
    int
        The number of workers, at least 1 for a negative request.
    """
    n_cpu = os.cpu_count() or 1
    if jobs is None or jobs == 0:
        return n_cpu
    if jobs < 0:
        return max(1, n_cpu + 1 + jobs)
    return jobs


BACKENDS = ("threads", "processes", "dask")


class Journal:
    """The points a sweep has finished, one JSON line each, appended as they come back, so
    that a sweep killed at any moment can resume (``--resume``) with only the missing points.

    The first line holds the resolved config's sha256; a journal of another config is
    refused. A line cut by the kill is ignored. Floats round-trip exactly (repr), so resumed
    results equal an uninterrupted run's.

    Parameters
    ----------
    path : pathlib.Path or str
        The journal file.
    sha : str
        sha256 of the resolved config.
    resume : bool
        Read an existing journal and continue it (``--resume``).
    fresh : bool
        An existing journal is to be discarded (``--fresh``, see `start_fresh`); it is not
        refused.

    Raises
    ------
    ConfigError
        If the path is a folder; if a journal exists and neither ``resume`` nor ``fresh`` is
        given; or, resuming, if the journal cannot be read, is not a cw journal, belongs to
        another config or has a damaged line before its last.
    """

    VERSION = 1

    def __init__(self, path: Path | str, sha: str, resume: bool, fresh: bool = False):
        self.path = Path(path)
        self.sha = sha
        self.done: dict[str, tuple[int, dict[str, Any]]] = {}
        self.reused = 0
        self._new = 0  # points recorded by this run
        self.found = False  # a journal was there to resume
        if self.path.is_dir():
            raise ConfigError(f"{self.path}: the sweep's journal path is a folder; remove it or choose another output")
        if self.path.exists() and not resume and not fresh:
            n = self._count_records()
            raise ConfigError(
                f"{self.path}: the journal of an interrupted sweep to this output is there ({n} finished points); "
                "run with --resume to continue it, or with --fresh to discard it and start again")
        if resume and self.path.exists():
            self.found = True
            self._read()
            self._cut_partial_line()
            self._fh = self.path.open("a", encoding="utf-8")
        else:
            self._fh = None  # opened with the first finished point: bad input leaves nothing
        self._last_sync = time.monotonic()

    def _count_records(self) -> int:
        try:
            with self.path.open("r", encoding="utf-8", errors="replace") as fh:
                return max(0, sum(1 for _ in fh) - 1)
        except OSError:
            return 0

    def _read(self) -> None:
        try:
            lines = self.path.read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as exc:
            raise ConfigError(f"{self.path}: cannot read the journal ({exc}); remove it or run with --fresh") from None
        try:
            header = json.loads(lines[0]) if lines else None
        except json.JSONDecodeError:
            header = None
        if not isinstance(header, dict) or "cw_journal" not in header:
            what = "is empty" if not lines else "is not a cw journal (its first line is no journal header)"
            raise ConfigError(f"{self.path}: the journal {what}; remove it or run with --fresh")
        if header.get("config_sha256") != self.sha:
            raise ConfigError(f"{self.path}: the journal belongs to another config (config_sha256 "
                              f"{header.get('config_sha256')}, this one {self.sha}); remove it or run with --fresh")
        for k, line in enumerate(lines[1:], start=2):
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                if k == len(lines):
                    continue  # the last line, cut short by the kill
                raise ConfigError(f"{self.path}: line {k} of the journal is not a JSON record; the file is "
                                  "damaged: remove it or run with --fresh") from None
            if not (isinstance(rec, dict) and isinstance(rec.get("id"), str) and isinstance(rec.get("metrics"), dict)
                    and isinstance(rec.get("seed"), int)):
                raise ConfigError(f"{self.path}: line {k} of the journal lacks its point id, seed or metrics; the "
                                  "file is damaged: remove it or run with --fresh")
            self.done[rec["id"]] = (int(rec["seed"]), rec["metrics"])

    def _cut_partial_line(self) -> None:
        """Cut a last line left unfinished by a kill or a full disk, so that the points
        appended from here start on a line of their own."""
        try:
            with self.path.open("rb+") as fh:
                data = fh.read()
                if data and not data.endswith(b"\n"):
                    fh.truncate(data.rfind(b"\n") + 1)
        except OSError as exc:
            raise ConfigError(f"{self.path}: cannot continue the journal ({exc.strerror or exc})") from None

    def _open(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = self.path.open("w", encoding="utf-8")
        self._fh.write(json.dumps({"cw_journal": self.VERSION, "config_sha256": self.sha}) + "\n")
        self._sync(force=True)

    def get(self, point: Point) -> dict[str, Any] | None:
        """The recorded metrics of a point, or None.

        Parameters
        ----------
        point : Point
            The point; a record counts only if its id and seed match.

        Returns
        -------
        dict or None
            The metrics (counted in ``reused``), None when the journal lacks the point.
        """
        hit = self.done.get(point.id)
        if hit is None or hit[0] != point.seed:
            return None
        self.reused += 1
        return hit[1]

    @property
    def recorded(self) -> int:
        """Points the journal holds: resumed plus newly recorded."""
        return len(self.done) + self._new

    def record(self, point: Point, metrics: dict[str, Any]) -> None:
        """Append a finished point (the file and its header are written with the first one).

        Parameters
        ----------
        point : Point
            The point (its id and seed are recorded).
        metrics : dict
            Its metrics; numpy scalars are stored as Python numbers.
        """
        line = json.dumps({"id": point.id, "seed": point.seed, "metrics": jsonable(metrics, keep_nan=True)}) + "\n"
        try:
            if self._fh is None:
                self._open()
            self._fh.write(line)
            self._sync()
        except OSError as exc:
            raise self._write_error(exc) from None
        self._new += 1

    def _write_error(self, exc: OSError) -> OutputError:
        """The journal could not take a point (a full disk): name it and how to go on."""
        fh, self._fh = self._fh, None
        if fh is not None:
            with contextlib.suppress(OSError):
                fh.close()  # what the failed write left half-written is cut off on --resume
        if self.recorded == 0:
            with contextlib.suppress(OSError):
                self.path.unlink()
            return OutputError(f"{self.path}: cannot write the sweep's journal: {refusal(exc)}; the sweep stopped "
                               "before its first point was recorded: run it again once there is room")
        return OutputError(f"{self.path}: cannot append to the sweep's journal: {refusal(exc)}; the sweep stopped, its "
                           f"{self.recorded} finished points are kept there: run the same command with --resume once "
                           "there is room")

    def _sync(self, force: bool = False) -> None:
        self._fh.flush()
        now = time.monotonic()
        if force or now - getattr(self, "_last_sync", 0.0) > 0.5:
            os.fsync(self._fh.fileno())
            self._last_sync = now

    def close(self, remove: bool = False) -> None:
        """Close the journal; ``remove`` it only once the output is safely in place.

        Parameters
        ----------
        remove : bool
            Delete the journal file after closing it.
        """
        if self._fh is not None and not self._fh.closed:
            with contextlib.suppress(OSError):
                self._sync(force=True)
            self._fh.close()
        if remove:
            self.path.unlink(missing_ok=True)

    def start_fresh(self) -> int:
        """Discard an existing journal (``--fresh``); returns the points it held.

        Returns
        -------
        int
            The number of records the journal held (0 when there was none).
        """
        if not self.path.exists():
            return 0
        n = self._count_records()
        self.path.unlink()
        return n


def run_points(
    points: Sequence[Point],
    jobs: int | None = None,
    progress: Callable[[int], None] | None = None,
    backend: str = "threads",
    journal: Journal | None = None,
) -> list[dict[str, Any]]:
    """Evaluate points, in parallel when ``jobs`` > 1, returning metrics in input order.

    Points a ``journal`` already holds are not simulated again; new results are added to it
    as they come back. The ``dask`` backend needs a dask.distributed Client made current
    (``cw sweep --backend dask --scheduler ADDRESS`` does it), and uses all its workers.

    Parameters
    ----------
    points : sequence of Point
        The points.
    jobs : int, optional
        Workers (`resolve_jobs`); one job runs the points in the caller's thread.
    progress : callable, optional
        Called with 1 for every point finished (or taken from the journal).
    backend : {"threads", "processes", "dask"}
        joblib backend.
    journal : Journal, optional
        Finished points to reuse, and where new ones are recorded.

    Returns
    -------
    list of dict
        Each point's metrics (`evaluate_point`), in the order of ``points``.

    Raises
    ------
    ValueError
        For an unknown backend.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if not points:
        return []
    out: list[dict[str, Any] | None] = [None] * len(points)
    todo = []
    for k, pt in enumerate(points):
        hit = journal.get(pt) if journal is not None else None
        if hit is not None:
            out[k] = hit
            if progress:
                progress(1)
        else:
            todo.append(k)
    n_jobs = resolve_jobs(jobs)

    def done(k: int, res: dict[str, Any]) -> None:
        out[k] = res
        if journal is not None:
            journal.record(points[k], res)
        if progress:
            progress(1)

    if backend != "dask" and (n_jobs == 1 or len(todo) <= 1):
        from ..wind.turbulence import _IN_SWEEP

        token = _IN_SWEEP.set(True)  # one job, one core: no threads inside a point either
        try:
            for k in todo:
                done(k, evaluate_point(points[k]))
        finally:
            _IN_SWEEP.reset(token)
        return out  # type: ignore[return-value]
    from joblib import Parallel, delayed  # here: a one-job sweep does without joblib's import

    if backend == "dask":
        from joblib import parallel_backend

        context = parallel_backend("dask")
        parallel = Parallel(n_jobs=-1, return_as="generator", batch_size="auto")
    elif backend == "processes":
        from joblib import parallel_config

        # workers die with the sweep (a killed sweep leaves no orphans) and do not idle for long
        context = parallel_config(backend="loky", initializer=die_with_parent, idle_worker_timeout=10)
        parallel = Parallel(n_jobs=n_jobs, return_as="generator", batch_size=1)
    else:
        context = contextlib.nullcontext()
        parallel = Parallel(n_jobs=n_jobs, return_as="generator", batch_size=1, prefer="threads")
    with context:
        for k, res in zip(todo, parallel(delayed(evaluate_point)(points[k]) for k in todo), strict=True):
            done(k, res)
    return out  # type: ignore[return-value]
