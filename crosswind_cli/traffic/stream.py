"""Random traffic streams: arrivals per lane from a flow, a mix of vehicle types and a speed
distribution, with a minimum time headway kept along the whole road (thesis 9.2, point 1;
part 12 of cw).

Each lane's vehicles enter the road (its start for the lane's direction) as a renewal process
whose headways are a minimum headway plus an exponential remainder, h = h_min + Exp(mean
3600 / q - h_min), the shifted-exponential headway model of traffic flow theory (a Poisson
stream of flow q with no two vehicles closer than h_min; e.g. May, A. D. (1990). *Traffic
Flow Fundamentals*, Prentice Hall, chapter 2). Each vehicle's type is drawn from the mix and
its speed from a normal distribution truncated to [min, max] (by rejection). Vehicles keep
their speed along the road (cw's vehicles do not follow one another) and do not overtake in a
lane, so a vehicle whose desired speed would bring it within h_min of the one ahead before the
road's end drives at that one's speed instead (a platoon behind a slower vehicle, as on a
single lane without passing): the headway is then at least h_min all along the road, the flow
is q, and the speeds are the desired ones where the road is free (``platooned`` marks the
others). A lane that also carries listed vehicles (which keep their speed) makes room for them
(``generate_stream``'s ``fixed``): drawn vehicles that would come within h_min of one are left
out, those that would catch one up platoon behind it. A mix's shares are relative weights,
normalised without overflow (:func:`mix_probabilities`); a speed distribution with less than
``MIN_SPEED_MASS`` of its probability in [min, max] is refused (:func:`speed_mass_problem`).

Randomness comes only from the point's seed (:func:`lane_rng`: the seed's ``STREAM_TRAFFIC``
stream, one child per lane), so a lane's vehicles do not depend on the other lanes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..config.traffic import MIN_SPEED_MASS, speed_mass, speed_mass_problem

STREAM_TRAFFIC = 3
"""The traffic's stream number (spawn key) of a point's seed (``seeds.STREAM_ROAD`` = 1,
``STREAM_WIND`` = 2)."""


@dataclass(frozen=True)
class LaneStream:
    """What one lane of traffic carries, as :func:`generate_stream` is asked for it.

    Attributes
    ----------
    flow : float
        Flow [vehicles/h].
    speed_mean, speed_std : float
        Mean and standard deviation of the speed's normal distribution [m/s].
    speed_min, speed_max : float
        Its truncation [m/s].
    mix : dict of str to float
        Vehicle type (a preset or file name) to its share of the traffic [-] (normalised).
    min_headway : float
        Smallest time headway between two vehicles of the lane, anywhere on the road [s].
    """

    flow: float
    speed_mean: float
    speed_std: float
    speed_min: float
    speed_max: float
    mix: dict[str, float]
    min_headway: float = 1.5

    def check(self) -> None:
        """Raise ValueError, naming the quantity, for a stream that cannot be generated."""
        if not self.flow > 0:
            raise ValueError(f"flow: {self.flow} vehicles/h; it must be positive")
        if not self.min_headway >= 0:
            raise ValueError(f"min_headway: {self.min_headway} s; it must not be negative")
        if 3600.0 / self.flow <= self.min_headway:
            raise ValueError(f"flow: {self.flow:g} vehicles/h needs a mean headway of {3600.0 / self.flow:.3g} s, not "
                             f"more than min_headway = {self.min_headway:g} s")
        if not 0 < self.speed_min <= self.speed_max:
            raise ValueError(f"speed_min, speed_max: {self.speed_min:g}, {self.speed_max:g} m/s; need 0 < min <= max")
        if not self.speed_std >= 0:
            raise ValueError(f"speed_std: {self.speed_std:g} m/s; it must not be negative")
        if not self.mix or any(not (w > 0 and math.isfinite(w)) for w in self.mix.values()):
            raise ValueError(f"mix: {self.mix}; give each vehicle type a positive finite share")


@dataclass(frozen=True)
class TrafficStream:
    """The vehicles of a stream, sorted by entry time (one entry per vehicle).

    Attributes
    ----------
    lane : ndarray of int
        Index of the vehicle's lane in the ``lanes`` given [-].
    vehicle_type : ndarray of str
        Its type (a key of the lane's mix).
    entry_time : ndarray of float
        When it enters the road [s] (from the run's start).
    speed : ndarray of float
        Its constant speed [m/s].
    platooned : ndarray of bool
        Whether it drives at the speed of the vehicle ahead rather than its desired speed
        (which would have brought it within the minimum headway of it on the road).
    """

    lane: np.ndarray
    vehicle_type: np.ndarray
    entry_time: np.ndarray
    speed: np.ndarray
    platooned: np.ndarray

    def __len__(self) -> int:
        return int(self.entry_time.shape[0])


def lane_rng(seed: int, lane: int) -> np.random.Generator:
    """The generator of one lane's traffic: SeedSequence(seed, spawn_key=(STREAM_TRAFFIC, lane)),
    a child of the point's traffic stream (``seeds.stream_rng(seed, STREAM_TRAFFIC)``'s spawn key
    extended by the lane), so that lanes are independent of one another.

    Parameters
    ----------
    seed : int
        The point's seed [-].
    lane : int
        The lane's index [-].

    Returns
    -------
    numpy.random.Generator
        Its PCG64 generator.
    """
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(STREAM_TRAFFIC, int(lane))))


def mix_probabilities(weights) -> np.ndarray:
    """A mix's shares as probabilities summing to 1: divided by their sum, or first by their
    largest where the sum would overflow (shares of 1e308), so that any positive finite shares
    are relative weights."""
    w = np.asarray(weights, dtype=float)
    with np.errstate(over="ignore"):
        total = w.sum()
    if not math.isfinite(total):
        w = w / w.max()
        total = w.sum()
    return w / total


def _truncated_normal(rng: np.random.Generator, n: int, mean: float, std: float, lo: float, hi: float) -> np.ndarray:
    """n draws of N(mean, std) kept in [lo, hi] by rejection (a point mass at the mean for std = 0,
    clipped to the bounds)."""
    if std == 0.0:
        return np.full(n, min(max(mean, lo), hi))
    mass = speed_mass(mean, std, lo, hi)
    problem = speed_mass_problem(mean, std, lo, hi)
    if problem is not None:
        raise ValueError(f"speed: {problem}")
    out = np.empty(0)
    while out.size < n:
        draw = rng.normal(mean, std, size=int(1.2 * (n - out.size) / mass) + 16)
        out = np.concatenate([out, draw[(draw >= lo) & (draw <= hi)]])
    return out[:n]


def generate_stream(lanes: list[LaneStream], duration: float, road_length: float, seed: int,
                    keys: list[int] | None = None,
                    fixed: list[list[tuple[float, float]]] | None = None) -> TrafficStream:
    """The vehicles entering the road within ``duration`` on each lane (module docstring).

    Parameters
    ----------
    lanes : list of LaneStream
        The lanes' traffic.
    duration : float
        Time over which vehicles enter [s] (from 0).
    road_length : float
        Length of road each vehicle drives at its speed [m]: the headway is kept at its end too.
    seed : int
        The point's seed [-] (``seeds.point_seed``).
    keys : list of int, optional
        Each lane's key of its random stream (:func:`lane_rng`), e.g. its lane number; the
        lanes' indices by default.
    fixed : list of list of (float, float), optional
        Per lane, the vehicles already in it that keep their speed (a config's listed
        vehicles): (entry time [s], speed [m/s]). The stream makes room for them: a drawn
        vehicle that would enter within ``min_headway`` of one, or that one would come within
        ``min_headway`` of anywhere on the road, is left out; one that would catch one up
        platoons behind it. The draws are those of the lane without them (the same random
        numbers), so a lane without fixed vehicles is unchanged.

    Returns
    -------
    TrafficStream
        All lanes' vehicles, sorted by entry time (then lane).

    Raises
    ------
    ValueError
        For a lane whose stream cannot be generated (:meth:`LaneStream.check`; the message
        starts ``lanes[i].``), a negative duration or a non-positive road length.
    """
    if not duration >= 0:
        raise ValueError(f"duration: {duration} s; it must not be negative")
    if not road_length > 0:
        raise ValueError(f"road_length: {road_length} m; it must be positive")
    parts = []
    for index, ln in enumerate(lanes):
        try:
            ln.check()
            problem = None if ln.speed_std == 0.0 else speed_mass_problem(ln.speed_mean, ln.speed_std, ln.speed_min,
                                                                           ln.speed_max)
        except ValueError as exc:
            raise ValueError(f"lanes[{index}].{exc}") from None
        if problem is not None:
            raise ValueError(f"lanes[{index}].speed: {problem}")
        rng = lane_rng(seed, index if keys is None else keys[index])
        mean_gap = 3600.0 / ln.flow - ln.min_headway
        n_max = int(np.ceil(duration * ln.flow / 3600.0 * 1.5 + 10 * np.sqrt(duration * ln.flow / 3600.0 + 1) + 10))
        heads = ln.min_headway + rng.exponential(mean_gap, size=n_max)
        heads[0] = rng.uniform(0.0, 3600.0 / ln.flow)  # the first: anywhere within one mean headway
        arrivals = np.cumsum(heads)
        arrivals = arrivals[arrivals <= duration]
        n = arrivals.size
        names = list(ln.mix)
        weights = np.array([ln.mix[k] for k in names], dtype=float)
        kinds = rng.choice(len(names), size=n, p=mix_probabilities(weights))
        speed = _truncated_normal(rng, n, ln.speed_mean, ln.speed_std, ln.speed_min, ln.speed_max)
        desired = speed.copy()
        platooned = np.zeros(n, dtype=bool)
        for k in range(1, n):  # no overtaking: at least min_headway behind the one ahead at the road's end too
            if arrivals[k] + road_length / speed[k] < arrivals[k - 1] + road_length / speed[k - 1] + ln.min_headway:
                speed[k] = speed[k - 1]
                platooned[k] = True
        kinds = np.asarray(names, dtype=object)[kinds]
        if fixed is not None and fixed[index]:
            keep, speed, platooned = _make_room(arrivals, desired, sorted(fixed[index]), road_length, ln.min_headway)
            arrivals, kinds, speed, platooned = arrivals[keep], kinds[keep], speed[keep], platooned[keep]
            n = arrivals.size
        parts.append((np.full(n, index), kinds, arrivals, speed, platooned))
    if not parts:
        empty = np.zeros(0)
        return TrafficStream(np.zeros(0, dtype=int), np.zeros(0, dtype=object), empty, empty, np.zeros(0, dtype=bool))
    lane, kind, entry, speed, platooned = (np.concatenate(x) for x in zip(*parts, strict=True))
    order = np.lexsort((lane, entry))
    return TrafficStream(lane[order].astype(int), kind[order], entry[order], speed[order], platooned[order])


def _make_room(arrivals: np.ndarray, desired: np.ndarray, fixed: list[tuple[float, float]], road_length: float,
               min_headway: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Which of a lane's drawn vehicles stay beside its fixed ones (``generate_stream``'s
    ``fixed``), and the speeds and platoon flags of all.

    Walks the lane by entry: the one ahead of a drawn vehicle is the last kept or fixed one
    entered before it; the drawn vehicle platoons behind it as in the stream (its desired
    speed, or the one ahead's where that would come within ``min_headway``), and is left out
    if it enters within ``min_headway`` of it, or if the next fixed vehicle would enter within
    ``min_headway`` after it or come within ``min_headway`` of it by the road's end (headways
    are linear along the road at constant speeds, so its two ends decide)."""
    keep = np.zeros(arrivals.size, dtype=bool)
    speed = np.array(desired, dtype=float)
    platooned = np.zeros(arrivals.size, dtype=bool)
    ahead: tuple[float, float] | None = None
    j = 0
    for k in range(arrivals.size):
        t = float(arrivals[k])
        while j < len(fixed) and fixed[j][0] <= t:
            ahead = fixed[j]
            j += 1
        v = float(speed[k])
        if ahead is not None:
            if t - ahead[0] < min_headway:
                continue
            if t + road_length / v < ahead[0] + road_length / ahead[1] + min_headway:
                v = ahead[1]
        if j < len(fixed):
            t_f, v_f = fixed[j]
            if t_f - t < min_headway or t_f + road_length / v_f < t + road_length / v + min_headway:
                continue
        if v != speed[k]:
            speed[k] = v
            platooned[k] = True
        keep[k] = True
        ahead = (t, v)
    return keep, speed, platooned


__all__ = ["LaneStream", "MIN_SPEED_MASS", "STREAM_TRAFFIC", "TrafficStream", "generate_stream", "lane_rng",
           "mix_probabilities", "speed_mass", "speed_mass_problem"]
