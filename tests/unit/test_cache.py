"""The one in-process cache (crosswind_cli.cache): each key built once however many threads
ask at the same time, least recently used entries dropped beyond its size; and the three
caches of the physics (roads, wind fields, bridge modes) are instances of it."""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from crosswind_cli.cache import KeyedCache, cache_key


def test_a_key_is_built_once_under_concurrent_requests():
    cache: KeyedCache[int] = KeyedCache(4)
    calls: list[str] = []
    lock = threading.Lock()

    def build(key: str):
        def make() -> int:
            with lock:
                calls.append(key)
            time.sleep(0.05)  # long enough for every thread to ask while it builds
            return len(key)
        return make

    keys = ["a", "bb", "a", "bb", "a", "ccc"] * 4
    with ThreadPoolExecutor(8) as pool:
        values = list(pool.map(lambda k: cache.get(k, build(k)), keys))
    assert values == [len(k) for k in keys]
    assert sorted(calls) == ["a", "bb", "ccc"]
    assert cache.builds == 3


def test_least_recently_used_goes_first():
    cache: KeyedCache[str] = KeyedCache(2)
    cache.get("x", lambda: "x")
    cache.get("y", lambda: "y")
    cache.get("x", lambda: pytest.fail("x is cached"))  # x now the most recent
    cache.get("z", lambda: "z")  # drops y
    assert len(cache) == 2
    rebuilt = []
    cache.get("y", lambda: rebuilt.append("y") or "y")
    assert rebuilt == ["y"]


def test_a_failed_build_caches_nothing_and_can_be_retried():
    cache: KeyedCache[int] = KeyedCache(2)
    with pytest.raises(ValueError):
        cache.get("k", lambda: (_ for _ in ()).throw(ValueError("bad input")))
    assert cache.get("k", lambda: 7) == 7


def test_keys_are_stable_text():
    assert cache_key({"b": 1, "a": [1, 2]}, 3) == cache_key({"a": [1, 2], "b": 1}, 3)


def test_the_physics_caches_are_keyed_caches():
    from crosswind_cli.bridge.buffeting import MODES
    from crosswind_cli.vehicle.simulate import ROADS
    from crosswind_cli.wind.turbulence import FIELDS

    assert all(isinstance(c, KeyedCache) for c in (MODES, ROADS, FIELDS))


def test_a_threaded_sweep_over_bridge_keys_solves_each_bridge_once():
    """The modes cache was a one-entry dict, cleared and refilled without a lock: two bridges
    asked for by threads at once could be solved twice or raise KeyError."""
    from crosswind_cli.bridge import buffeting
    from crosswind_cli.case import Case

    solved = []
    real = buffeting.bridge_modes

    def counting(cfg, n_modes=None, base_dir=None):
        solved.append(cfg.n_modes)
        return real(cfg, n_modes, base_dir=base_dir)

    buffeting.MODES.clear()
    base = Case.from_file("configs/bridge_buffeting.yaml")
    cases = [base.with_values({"bridge.n_modes": n}).config for n in (6, 8)] * 3
    try:
        buffeting.bridge_modes = counting
        with ThreadPoolExecutor(6) as pool:
            modes = list(pool.map(lambda c: buffeting.modes_for(c, base.base_dir), cases))
    finally:
        buffeting.bridge_modes = real
        buffeting.MODES.clear()
    assert sorted(solved) == [6, 8]
    assert [len(m.frequencies_hz) for m in modes] == [6, 8] * 3
