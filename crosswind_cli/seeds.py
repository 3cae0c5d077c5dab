"""Random streams: every random input derives from the config's seed and the point's id (the
random phases of the road roughness, thesis 4.4, and of the turbulent wind, 4.3.1).

Nothing depends on the worker, the order of points or the sharding: a point's seed is a
hash of (config seed, point id) through numpy's SeedSequence, and each random input (road,
wind) draws from its own child stream of that seed.
"""

from __future__ import annotations

import hashlib

import numpy as np

STREAM_ROAD = 1
STREAM_WIND = 2


def point_seed(case_seed: int, point_id: str) -> int:
    """A 63-bit seed from the case seed and a point id (stable across runs and machines).

    The SeedSequence of (the case seed's two 32-bit words, the first 16 bytes of the id's
    sha256) gives two 32-bit words, combined into a non-negative 63-bit integer.

    Parameters
    ----------
    case_seed : int
        The case's root seed [-], 0 to 2^63 - 1.
    point_id : str
        The point's id (`crosswind_cli.sweep.points.point_id`).

    Returns
    -------
    int
        The point's seed [-], 0 to 2^63 - 1.
    """
    digest = hashlib.sha256(point_id.encode("utf-8")).digest()
    words = [int.from_bytes(digest[i : i + 4], "little") for i in range(0, 16, 4)]
    ss = np.random.SeedSequence([int(case_seed) & 0xFFFFFFFF, int(case_seed) >> 32, *words])
    state = ss.generate_state(2, dtype=np.uint32)
    return int((int(state[0]) << 31) ^ int(state[1])) & (2**63 - 1)


def stream_rng(seed: int, stream: int) -> np.random.Generator:
    """The generator of one random input (``STREAM_ROAD``, ``STREAM_WIND``) of a point.

    Parameters
    ----------
    seed : int
        The point's seed [-].
    stream : int
        The input's stream number (spawn key) [-].

    Returns
    -------
    numpy.random.Generator
        The default (PCG64) generator of SeedSequence(seed, spawn_key=(stream,)).
    """
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(stream,)))
