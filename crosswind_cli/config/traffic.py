"""Configuration of the traffic on a bridge: lanes, explicit vehicles and random streams (thesis
9.2, point 1: "Different types of road vehicles require evaluation in the future. The
aerodynamic forces on the bridge deck under a group of vehicles also need to be calculated";
part 12 of cw).

A case with ``traffic`` (and ``vehicle: null``) runs every vehicle of the traffic over the
case's bridge at once in one coupled road vehicle-bridge-wind run
(:mod:`crosswind_cli.coupling.traffic`).
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, ValidationInfo, field_validator, model_validator

from .base import StrictModel
from .driver import DriverConfig
from .units import Speed, from_kmh

THESIS_LANES = (
    (-11.0, "forward"),
    (-7.25, "forward"),
    (7.25, "backward"),
    (11.0, "backward"),
)
"""The four lanes of the thesis deck's dual two-lane highway (thesis 6.8, Figure 6.7; 3.75 m
lanes, Lane 1 at 11.0 m as ``bridge.crossing.lane_offset``): (deck-axis Y [m], direction).
With the wind from the right (+Y-ward) Lanes 1 and 2 are the upwind carriageway."""


class LaneConfig(StrictModel):
    """One traffic lane on the deck."""

    offset: float = Field(-11.0, ge=-40, le=40, description="Deck-axis Y of the lane's centre, left positive looking "
                          "along +X (the wind from the right blows towards +Y). A lane that carries traffic must lie "
                          "on the deck (|offset| + its widest vehicle's half-width, half_track + 0.2 m, at most half "
                          "the deck width) and at least 2.5 m and the two widest vehicles' half-widths from every "
                          "other such lane; checked by `cw validate` [m].")
    direction: Literal["forward", "backward"] = Field(
        "forward", description="Direction of travel: 'forward' along +X (from the deck's first node), 'backward' along -X [-]."
    )


TYPE_CHECKS: list = []
"""Checks of a traffic vehicle type beyond loading it, ``check(ref, base_dir)`` raising
ValueError: :func:`crosswind_cli.config.models.check_vehicle_type` (its parameters and its own
coefficient sets, as ``vehicle.source`` is checked), installed by that module, which defines the
models this one cannot import (it imports this one)."""


def _check_type(value: str, info: ValidationInfo) -> str:
    """A vehicle type must load (a preset or the user's file, relative to the config's folder),
    with its parameters and its own coefficient sets valid (:data:`TYPE_CHECKS`)."""
    from .presets import load_vehicle_source

    base_dir = (info.context or {}).get("base_dir")
    load_vehicle_source(value, base_dir)
    for check in TYPE_CHECKS:
        check(value, base_dir)
    return value


MIN_SPEED_MASS = 1e-3
"""Least probability a stream's speed distribution must give to its [min, max] (below it the
rejection draws of :mod:`crosswind_cli.traffic.stream` would take for ever and the speeds would
all sit at a bound)."""


def speed_mass(mean: float, std: float, lo: float, hi: float) -> float:
    """Probability of N(mean, std) within [lo, hi] [-] (1 for std = 0: the speeds are then the
    mean clipped to the bounds)."""
    if std == 0.0:
        return 1.0
    return 0.5 * (math.erf((hi - mean) / (std * math.sqrt(2.0))) - math.erf((lo - mean) / (std * math.sqrt(2.0))))


def speed_mass_problem(mean: float, std: float, lo: float, hi: float) -> str | None:
    """Why a speed distribution cannot be drawn from (too little mass in [lo, hi]), or None;
    speeds in m/s, the message also in km/h."""
    mass = speed_mass(mean, std, lo, hi)
    if mass >= MIN_SPEED_MASS:
        return None
    return (f"a normal distribution of mean {mean:g} m/s ({mean * 3.6:.4g} km/h) and std {std:g} m/s "
            f"({std * 3.6:.4g} km/h) has almost no mass ({mass:.2g}, less than {MIN_SPEED_MASS:g}) in [min, max] = "
            f"[{lo:g}, {hi:g}] m/s ([{lo * 3.6:.4g}, {hi * 3.6:.4g}] km/h); move the mean into the bounds or widen "
            "them")


def _thesis_lanes() -> list[LaneConfig]:
    return [LaneConfig(offset=y, direction=d) for y, d in THESIS_LANES]


class TrafficVehicle(StrictModel):
    """One vehicle of an explicit traffic list."""

    type: str = Field("two_axle_lorry", description="Vehicle: a preset name (`cw vehicles`) or the path of a vehicle "
                      "YAML file [-].")
    lane: int = Field(1, ge=1, le=16, description="Lane number, 1-based into traffic.lanes [-].")
    speed: Speed = Field(from_kmh(60.0), gt=0.0, le=60.0, description="Constant forward speed [m/s]; accepts "
                         "'80 km/h'.")
    start_time: float = Field(0.0, ge=0, description="When the vehicle starts at its road's start, "
                              "bridge.crossing.approach_length before the deck's end it meets first. It keeps its "
                              "speed, so it must stay at least the lane's minimum headway (the stream's min_headway, "
                              "else 1.5 s) and half the two lengths + 2 m behind the vehicle ahead of it in its lane "
                              "all along its road; a stream makes room for it [s].")
    driver: DriverConfig | None = Field(None, description="Its driver; null for the case's `driver` (units per key).")

    @field_validator("type")
    @classmethod
    def _type(cls, value: str, info: ValidationInfo) -> str:
        return _check_type(value, info)


class SpeedDistribution(StrictModel):
    """Desired speeds of a stream: a normal distribution truncated to [min, max]."""

    mean: Speed = Field(from_kmh(80.0), gt=0, le=60.0, description="Mean speed [m/s]; accepts '80 km/h'.")
    std: Speed = Field(from_kmh(8.0), ge=0, le=30.0, description="Standard deviation [m/s]; accepts '8 km/h'.")
    min: Speed = Field(from_kmh(50.0), gt=0, le=60.0, description="Lowest speed drawn [m/s]; accepts '50 km/h'.")
    max: Speed = Field(from_kmh(110.0), gt=0, le=60.0, description="Highest speed drawn [m/s]; accepts '110 km/h'.")

    @model_validator(mode="after")
    def _bounds(self):
        if not self.min <= self.max:
            raise ValueError(f"min {self.min:g} m/s is above max {self.max:g} m/s")
        problem = speed_mass_problem(self.mean, self.std, self.min, self.max)
        if problem is not None:
            raise ValueError(problem)
        return self


class LaneStreamConfig(StrictModel):
    """The random traffic of one lane (:mod:`crosswind_cli.traffic.stream`)."""

    lane: int = Field(1, ge=1, le=16, description="Lane number, 1-based into traffic.lanes [-].")
    flow: float = Field(1000.0, gt=0, le=3000, description="Flow [vehicles/h].")
    mix: dict[str, float] = Field(
        default_factory=lambda: {"two_axle_lorry": 1.0}, min_length=1,
        description="Vehicle type (preset or file) to its share of the traffic: positive finite relative weights, "
        "normalised (divided by their largest first where their sum would overflow, so 1e308 and 1e308 are half "
        "and half) [-].",
    )
    speed: SpeedDistribution = Field(default_factory=SpeedDistribution, description="Desired speeds (m/s per key).")
    min_headway: float = Field(1.5, ge=0, le=60, description="Smallest time headway between two vehicles of the lane "
                               "anywhere on its road, the stream's and the listed ones (traffic.vehicles) alike; "
                               "vehicles must also stay half their two lengths + 2 m apart (refused otherwise) [s].")

    @field_validator("mix", mode="before")
    @classmethod
    def _no_yes_no_shares(cls, value):
        if isinstance(value, dict):
            for name, share in value.items():
                if isinstance(share, bool):
                    raise ValueError(f"{name}: {str(share).lower()} is a yes/no, not a number; give a share")
        return value

    @field_validator("mix")
    @classmethod
    def _types(cls, value: dict[str, float], info: ValidationInfo) -> dict[str, float]:
        for name, share in value.items():
            _check_type(name, info)
            if not share > 0:
                raise ValueError(f"{name}: share {share}; give each vehicle type a positive share")
        return value


class TrafficStreamConfig(StrictModel):
    """Random arrivals on the lanes, per lane a flow, a mix of types and a speed distribution."""

    duration: float | None = Field(None, gt=0, description="Time over which vehicles arrive, from t = 0; null for the "
                                   "whole run (simulation.duration) [s].")
    lanes: list[LaneStreamConfig] = Field(default_factory=lambda: [LaneStreamConfig(lane=i) for i in (1, 2, 3, 4)],
                                          min_length=1, description="The lanes' streams; by default 1000 vehicles/h "
                                          "of the thesis lorry on each of the four lanes (units per key).")


class TrafficConfig(StrictModel):
    """Several vehicles at once on the bridge (part 12, thesis 9.2 point 1): lanes, an explicit list
    of vehicles and/or random streams, and what is recorded of each vehicle."""

    lanes: list[LaneConfig] = Field(default_factory=_thesis_lanes, min_length=1, max_length=16,
                                    description="The deck's lanes; by default the thesis deck's four (Lane 1 at "
                                    "-11.0 m and Lane 2 at -7.25 m forward, Lanes 3 and 4 at 7.25 m and 11.0 m "
                                    "backward) (units per key).")
    vehicles: list[TrafficVehicle] = Field(default_factory=list, description="Explicit vehicles, each at its own "
                                           "constant speed; two in one lane must keep the lane's headway all along "
                                           "their road (`cw validate` refuses one that would drive into another) "
                                           "(units per key).")
    stream: TrafficStreamConfig | None = Field(None, description="Random streams; null for none (units per key).")
    drivers: dict[str, DriverConfig] = Field(
        default_factory=dict, description="Driver per vehicle type (a preset or file name as in the mix): e.g. "
        "gains for a short wheelbase; types not named drive with the case's `driver`, a vehicle's own `driver` wins "
        "(units per key).")
    driver_scaling: Literal["wheelbase", "none"] = Field(
        "wheelbase", description="How a type without its own driver takes the case's `driver`: 'wheelbase' scales "
        "lambda1 and lambda2 by its wheelbase over the thesis lorry's 8 m (the same lateral closed loop for every "
        "type; the thesis's gains are the lorry's), 'none' uses them as they are [-].")
    exit_length: float = Field(40.0, ge=0, le=1e4, description="Road past the deck's far end where a vehicle's run "
                               "ends (it then leaves the model) [m].")
    vehicles_act_on_deck: bool = Field(True, description="Let the vehicles load the deck (tyre forces and the "
                                       "influence factors of Tables 6.1-6.3); false: the bridge under the wind alone, "
                                       "the vehicles driving over a rigid deck with their on-deck coefficient sets and "
                                       "the towers' shielding (the practical method of thesis 8.6.3) [-].")
    history_step: float = Field(0.01, gt=0, le=1.0, description="Sampling interval of each vehicle's histories "
                                "written to the output (the verdicts and comfort use every step) [s].")
    midspan_half_length: float = Field(50.0, gt=0, le=1e4, description="Half-length of the midspan window of the "
                                       "verdicts, around the deck's middle [m].")
    max_memory_gb: float = Field(8.0, gt=0, le=1e4, description="Most memory the vehicles' full-rate histories may "
                                 "take at once, estimated from the planned vehicles by `cw validate` and before the "
                                 "run does any work (refused beyond, with the estimate) [GB].")
    max_vehicles: int = Field(2000, ge=1, le=100_000, description="Most vehicles a run may carry, counted from the "
                              "planned vehicles by `cw validate` and before the run does any work (refused beyond, "
                              "with the count) [-].")

    @field_validator("drivers")
    @classmethod
    def _driver_types(cls, value: dict, info: ValidationInfo) -> dict:
        for name in value:
            _check_type(name, info)
        return value

    def all_drivers(self) -> list[tuple[str, DriverConfig]]:
        """Every driver the traffic names, with where: ``drivers.<type>`` and ``vehicles[i].driver``."""
        out = [(f"traffic.drivers.{k}", d) for k, d in self.drivers.items()]
        out += [(f"traffic.vehicles[{i}].driver", v.driver) for i, v in enumerate(self.vehicles) if v.driver is not None]
        return out

    @model_validator(mode="after")
    def _lanes(self):
        n = len(self.lanes)
        for i, v in enumerate(self.vehicles):
            if v.lane > n:
                raise ValueError(f"vehicles[{i}].lane: {v.lane}; there are {n} lanes")
        if self.stream is not None:
            seen = set()
            for i, s in enumerate(self.stream.lanes):
                if s.lane > n:
                    raise ValueError(f"stream.lanes[{i}].lane: {s.lane}; there are {n} lanes")
                if s.lane in seen:
                    raise ValueError(f"stream.lanes[{i}].lane: lane {s.lane} has two streams")
                seen.add(s.lane)
                if 3600.0 / s.flow <= s.min_headway:
                    raise ValueError(f"stream.lanes[{i}].flow: {s.flow:g} vehicles/h needs a mean headway of "
                                     f"{3600.0 / s.flow:.3g} s, not above min_headway = {s.min_headway:g} s")
        if not self.vehicles and self.stream is None:
            raise ValueError("give vehicles, a stream, or both")
        return self


__all__ = ["LaneConfig", "LaneStreamConfig", "MIN_SPEED_MASS", "SpeedDistribution", "THESIS_LANES", "TYPE_CHECKS",
           "TrafficConfig", "speed_mass", "speed_mass_problem",
           "TrafficStreamConfig", "TrafficVehicle"]
