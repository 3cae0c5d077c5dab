"""``Case``: the one way in to cw from Python, the object the command line, the sweeps, the
studies and a notebook all use.

    from crosswind_cli import Case

    case = Case.from_file("configs/ground.yaml")
    run = case.with_values({"vehicle.speed": "80 km/h", "wind.gust.speed": 25}).simulate()
    print(run.status, run.metrics.max_abs_ltr_v)
    outcome = case.sweep(jobs=2)           # the config's sweep: section
    case.write(outcome, "results/ground.h5")

A ``Case`` is a :class:`crosswind_cli.config.case.CaseSpec` (the validated config, the mapping
it came from, its name and folder; what the sweep layer builds its points from) with the
runner, the sweeps and the writers added; it sits above all of them (docs/architecture.md).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from .config.case import CaseSpec
from .errors import ConfigError

if TYPE_CHECKING:  # for the annotations only: the modules load when a method needs them
    from .bridge.modes import BridgeModes
    from .road.roughness import RoadGrid
    from .simulation import RunResult
    from .sweep.kinds import SweepOutcome
    from .sweep.points import Point
    from .wind.turbulence import TurbulentField


class Case(CaseSpec):
    """A case to run: ``Case.from_file(path, overrides)``, ``Case.from_dict(mapping)``,
    ``case.with_values({...})``; then ``.simulate()``, ``.sweep()``, ``.write()``.

    Attributes
    ----------
    config : CaseConfig
        The validated config (SI units inside).
    raw : dict
        The mapping it was validated from.
    where : str
        Its name in messages.
    base_dir : Path or None
        The folder its relative paths are read from.
    """

    def check(self) -> str:
        """Check what a run or sweep of this case would refuse, without running it: the time
        step against the vehicle's RK4 stability limit; for a sweep, every point it starts
        from; for traffic, everything its config decides (the planned vehicles, their lanes,
        headways, count and memory: :func:`crosswind_cli.coupling.traffic.check_traffic`, what
        a run checks first). Returns a short description (``"critical, 4300 points to start
        from"``).

        Raises
        ------
        ConfigError
            Naming the case, the key and the problem.
        """
        if self.config.traffic is not None:
            from .coupling.traffic import check_traffic

            try:
                return check_traffic(self.config, self.config.seed, self.base_dir).describe(self.config)
            except ConfigError as exc:
                text = str(exc)
                raise ConfigError(text if text.startswith(self.where) else f"{self.where}: {text}") from None
        if self.config.vehicle is not None:
            from .vehicle.simulate import check_time_step

            check_time_step(self.config, where=self.where)
        if self.config.sweep is None:
            return "no sweep"
        return f"{self.config.sweep.kind}, {len(self.plan())} points to start from"

    def simulate(self, seed: int | None = None, road_seed: int | None = None,
                 vehicle_acts_on_deck: bool = True, progress=None) -> RunResult:
        """One run of the case (its ``sweep:`` section ignored): on the ground, crossing the
        bridge, the bridge alone or traffic; see :func:`crosswind_cli.simulation.simulate`
        (``progress(steps done, steps)``: a traffic run's, as ``cw run`` shows it)."""
        from .simulation import simulate

        try:
            return simulate(self.config, seed, self.base_dir, road_seed=road_seed,
                            vehicle_acts_on_deck=vehicle_acts_on_deck, progress=progress)
        except ConfigError as exc:  # an input found bad while computing: named after the case
            text = str(exc)
            raise ConfigError(text if text.startswith(self.where) else f"{self.where}: {text}") from None

    def plan(self) -> list[Point]:
        """Every point the case's sweep starts from, validated (nothing runs)."""
        from .sweep.kinds import plan_sweep

        return plan_sweep(self)

    def sweep(self, jobs: int | None = None, backend: str = "threads", progress=None, on_total=None,
              journal=None, shard: tuple[int, int] | None = None) -> SweepOutcome:
        """Run the case's ``sweep:`` section; see :func:`crosswind_cli.sweep.kinds.run_sweep`.

        Parameters
        ----------
        jobs : int, optional
            Parallel workers (None or 0: all cores; -2 all but one).
        backend : {'threads', 'processes', 'dask'}
            joblib backend (``dask`` needs a ``dask.distributed`` client).
        progress, on_total : callable, optional
            Called with the number of points finished, and with the total known so far
            (a critical sweep's grows as its bisection rounds are planned; see `run_sweep`).
        journal : crosswind_cli.sweep.execution.Journal, optional
            Finished points (reused on ``--resume``) and where new ones are recorded.
        shard : (int, int), optional
            Run only the I-th of N disjoint slices (HPC array jobs; ``cw merge`` joins them).
        """
        from .sweep.kinds import run_sweep

        try:
            return run_sweep(self, jobs=jobs, progress=progress, on_total=on_total, backend=backend,
                             journal=journal, shard=shard)
        except ConfigError as exc:
            text = str(exc)
            raise ConfigError(text if text.startswith(self.where) else f"{self.where}: {text}") from None

    def wind_field(self, seed: int | None = None) -> TurbulentField:
        """The turbulent wind field a run of the case drives through (``wind.turbulence``): the
        one vehicle's field along its road, or without a vehicle the field the run's bridge sees
        (along the deck for the bridge alone; both approaches and the deck for traffic)."""
        if self.config.wind.turbulence is None:
            raise ConfigError(f"{self.where}: wind.turbulence: null; this config has no turbulent wind to generate")
        seed = self.config.seed if seed is None else int(seed)
        if self.config.vehicle is None and self.config.traffic is not None:
            from .coupling.traffic import traffic_wind_field

            return traffic_wind_field(self.config, seed, self.base_dir)
        if self.config.vehicle is None and self.config.bridge is not None:
            from .bridge.buffeting import bridge_wind_field, modes_for

            field = bridge_wind_field(self.config, seed, modes_for(self.config, self.base_dir))
            if field is None:
                raise ConfigError(f"{self.where}: wind.mean_speed: 0; the bridge alone sees no turbulent wind "
                                  "without a mean wind")
            return field
        from .vehicle.simulate import wind_field_for

        return wind_field_for(self.config, seed)

    def road(self, seed: int | None = None) -> RoadGrid:
        """The road realisation a run of the case drives on."""
        from .vehicle.simulate import road_for

        return road_for(self.config, self.config.seed if seed is None else int(seed))

    def bridge_modes(self, count: int | None = None) -> BridgeModes:
        """Natural frequencies and mode shapes of the case's bridge (``count`` modes; default
        ``bridge.n_modes``)."""
        if self.config.bridge is None:
            raise ConfigError(f"{self.where}: bridge: null; this config has no bridge")
        from .bridge.modes import bridge_modes

        return bridge_modes(self.config.bridge, count, base_dir=self.base_dir)

    def write(self, result, path: Path | str) -> Path:
        """Write a run, a sweep outcome, a wind field, a road or bridge modes of this case to an
        HDF5 file (atomically; the case's resolved config and its SHA-256 go with it)."""
        from .results import files

        text, sha = self.resolved_yaml, self.sha256
        kind = type(result).__name__
        if kind == "RunResult":
            files.write_run(path, result, text, sha)
        elif kind == "SweepOutcome":
            files.write_sweep(path, result, text, sha)
        elif kind == "TurbulentField":
            files.write_wind(path, result, text, sha, self.config.seed)
        elif kind == "RoadGrid":
            files.write_road(path, result, text, sha, self.config.seed)
        elif kind == "BridgeModes":
            files.write_modes(path, result, text, sha)
        else:
            raise TypeError(f"Case.write: cannot write a {kind}")
        return Path(path)


__all__ = ["Case"]
