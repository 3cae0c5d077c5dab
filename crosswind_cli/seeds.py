"""Random streams: every random input derives from the config's seed and the point's id.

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
    """A 63-bit seed from the case seed and a point id (stable across runs and machines)."""
    digest = hashlib.sha256(point_id.encode("utf-8")).digest()
    words = [int.from_bytes(digest[i : i + 4], "little") for i in range(0, 16, 4)]
    ss = np.random.SeedSequence([int(case_seed) & 0xFFFFFFFF, int(case_seed) >> 32, *words])
    state = ss.generate_state(2, dtype=np.uint32)
    return int((int(state[0]) << 31) ^ int(state[1])) & (2**63 - 1)


def stream_rng(seed: int, stream: int) -> np.random.Generator:
    """The generator of one random input (``STREAM_ROAD``, ``STREAM_WIND``) of a point."""
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(stream,)))
