"""The one runner of a case and its one result (thesis Figure 4.9 on the ground, 6.7 on the
bridge): the vehicle on the ground (:func:`crosswind_cli.vehicle.simulate.simulate_ground`),
crossing the case's bridge (:func:`crosswind_cli.coupling.crossing.simulate_crossing`) or the
bridge alone under its wind (``vehicle: null``,
:func:`crosswind_cli.bridge.buffeting.simulate_bridge`), chosen by the case.

Every caller (the command line, the sweeps, the studies, a notebook through
:class:`crosswind_cli.case.Case`) runs a case through :func:`simulate`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .assessment.ride import ComfortResult
from .assessment.safety import SafetyMetrics
from .config.models import CaseConfig
from .vehicle.simulate import HISTORY_UNITS, VehicleRun, simulate_ground

if TYPE_CHECKING:  # the bridge's modules load only for a case with a bridge
    from .bridge.buffeting import BridgeRun
    from .coupling.traffic import TrafficRun


@dataclass
class RunResult:
    """The result of one run of a case.

    Attributes
    ----------
    kind : {'ground', 'crossing', 'bridge', 'traffic'}
        The vehicle on the ground, the vehicle crossing the bridge, the bridge alone, or the
        traffic on the bridge.
    seed : int
        Seed of the run's random streams.
    vehicle : VehicleRun or None
        The vehicle's output channels, histories (SI units, ``HISTORY_UNITS``), safety
        metrics with the run's ``status`` and ride comfort; None for the bridge alone.
    bridge : BridgeRun or None
        The bridge's midspan histories (lateral and vertical [m], torsion [rad]) and modes;
        None on the ground.
    iterations : ndarray of int or None
        Vehicle-bridge iterations of each time step [-] of a crossing or traffic; None otherwise.
    traffic : TrafficRun or None
        Every vehicle's verdicts, comfort and sampled histories of a traffic run; None otherwise.

    The vehicle's fields are also reached directly (``result.metrics``, ``result.history``,
    ``result.status``, ...); on the bridge alone and for traffic they raise ``ValueError``.
    """

    kind: str
    seed: int
    vehicle: VehicleRun | None = None
    bridge: BridgeRun | None = None
    iterations: np.ndarray | None = None
    traffic: TrafficRun | None = None

    def _vehicle(self) -> VehicleRun:
        if self.traffic is not None:
            raise ValueError("a traffic run has many vehicles: see result.traffic.vehicles")
        if self.vehicle is None:
            raise ValueError("the bridge alone (vehicle: null) has no vehicle histories or verdicts")
        return self.vehicle

    @property
    def history(self) -> dict[str, np.ndarray]:
        """The vehicle's named histories (units in :data:`HISTORY_UNITS`)."""
        return self._vehicle().history

    @property
    def metrics(self) -> SafetyMetrics:
        """The vehicle's safety metrics in the assessment window."""
        return self._vehicle().metrics

    @property
    def comfort(self) -> ComfortResult | None:
        """The vehicle's ride comfort (None when ``comfort.enabled`` is false)."""
        return self._vehicle().comfort

    @property
    def status(self) -> str:
        """How the vehicle's run ended (``assessment.safety.RUN_STATUSES``)."""
        return self._vehicle().status

    @property
    def window(self) -> tuple[float, float]:
        """The assessment window [s]."""
        return self._vehicle().window

    @property
    def out(self) -> np.ndarray:
        """The vehicle kernel's output channels per step (``vehicle.layout.O_*``)."""
        return self._vehicle().out

    @property
    def end(self) -> int:
        """How the vehicle kernel ended the run (``vehicle.layout.END_*``)."""
        return self._vehicle().end

    def point_metrics(self) -> dict[str, Any]:
        """The per-point metrics a sweep records: safety, and comfort when evaluated."""
        return self._vehicle().point_metrics()


def simulate(case: CaseConfig, seed: int | None = None, base_dir=None, road_seed: int | None = None,
             vehicle_acts_on_deck: bool = True, progress=None) -> RunResult:
    """Run one case: the vehicle on the ground, crossing the case's bridge, or the bridge alone.

    Parameters
    ----------
    case : CaseConfig
        The validated case.
    seed : int, optional
        Seed of the point's random streams; the case's ``seed`` by default.
    base_dir : path, optional
        Folder that relative bridge-file paths are taken from (the config's folder).
    road_seed : int, optional
        Seed of the road alone (a fragility sweep keeps one road for all wind realisations).
    vehicle_acts_on_deck : bool
        For a crossing: False keeps everything but the vehicle's action on the bridge (its tyre
        forces, its influence on the deck's wind loads), to isolate what it does to the bridge.
    progress : callable, optional
        For traffic: called with (time steps done, time steps) once its config is checked (0)
        and after every chunk of steps (``cw run``'s progress); other runs do not call it.

    Returns
    -------
    RunResult
        The vehicle's histories, verdicts and comfort, and the bridge's midspan histories.

    References
    ----------
    Thesis 4.6.1 (Figure 4.9) for the vehicle on the ground, 6.7 for the coupled crossing (and
    traffic, 9.2 point 1) and 6.4 to 6.6 for the bridge under wind.
    """
    seed = case.seed if seed is None else int(seed)
    if case.traffic is not None:
        from .coupling.traffic import simulate_traffic

        run = simulate_traffic(case, seed, base_dir, progress=progress)
        return RunResult(kind="traffic", seed=seed, bridge=run.bridge, iterations=run.iterations, traffic=run)
    if case.vehicle is None:
        from .bridge.buffeting import simulate_bridge

        return RunResult(kind="bridge", seed=seed, bridge=simulate_bridge(case, seed, base_dir))
    if case.bridge is not None:
        from .coupling.crossing import simulate_crossing

        if case.vehicle.articulated:
            from .coupling.combination_crossing import (
                simulate_combination_crossing as simulate_crossing,
            )
        run = simulate_crossing(case, seed, base_dir, vehicle_acts_on_deck=vehicle_acts_on_deck, road_seed=road_seed)
        return RunResult(kind="crossing", seed=seed, vehicle=run.vehicle, bridge=run.bridge, iterations=run.iterations)
    if case.vehicle.articulated:
        from .vehicle.articulated.simulate import simulate_articulated

        return RunResult(kind="ground", seed=seed, vehicle=simulate_articulated(case, seed, road_seed=road_seed))
    return RunResult(kind="ground", seed=seed, vehicle=simulate_ground(case, seed, road_seed=road_seed))


__all__ = ["HISTORY_UNITS", "RunResult", "simulate"]
