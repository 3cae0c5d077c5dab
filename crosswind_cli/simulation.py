"""The one runner of a case (thesis Figure 4.9 on the ground, 6.7 on the bridge): the vehicle
on the ground (:func:`crosswind_cli.vehicle.simulate.simulate_ground`) or crossing the
case's bridge (:func:`crosswind_cli.coupling.crossing.simulate_crossing`), by the case.

The bridge alone under wind (``vehicle: null``) is
:func:`crosswind_cli.bridge.buffeting.simulate_bridge`.
"""

from __future__ import annotations

from .config.models import CaseConfig
from .vehicle.simulate import RunResult, simulate_ground


def simulate(case: CaseConfig, seed: int | None = None, base_dir=None, road_seed: int | None = None) -> RunResult:
    """Run one case: on the ground, or crossing the case's bridge.

    Parameters
    ----------
    case : CaseConfig
        The validated case (with a vehicle).
    seed : int, optional
        Seed of the point's random streams; the case's ``seed`` by default.
    base_dir : path, optional
        Folder that relative bridge-file paths are taken from (the config's folder).
    road_seed : int, optional
        Seed of the road alone (a fragility sweep keeps one road for all wind realisations).

    Returns
    -------
    RunResult
        Histories [SI units, ``HISTORY_UNITS``], safety metrics with the run's ``status``,
        comfort when enabled and, for a crossing, the bridge's midspan histories.
    """
    if case.bridge is not None:
        from .coupling.crossing import simulate_crossing

        seed = case.seed if seed is None else int(seed)
        return simulate_crossing(case, seed, base_dir, road_seed=road_seed)
    return simulate_ground(case, seed, road_seed=road_seed)


__all__ = ["simulate"]
