"""One keyed, thread-safe, size-bounded in-process cache for deterministic inputs that are
costly to build and shared by many runs of a sweep: road realisations, turbulent wind fields,
a bridge's modes (a low module every layer may use).

A value is built at most once per key even when several threads ask for it at the same time:
the first builds it while the others wait on that key's lock (other keys are not held up).
The oldest entries go first once ``size`` is exceeded (least recently used).
"""

from __future__ import annotations

import json
import threading
from collections import OrderedDict
from collections.abc import Callable
from typing import Any, Generic, TypeVar

V = TypeVar("V")


def cache_key(*parts: Any) -> str:
    """A stable text key of JSON-serialisable parts (dicts sorted by key)."""
    return json.dumps(parts, sort_keys=True)


class KeyedCache(Generic[V]):
    """A least-recently-used cache of at most ``size`` values, each built once per key.

    Parameters
    ----------
    size : int
        Entries kept; the least recently used goes first beyond it.
    name : str
        What the cache holds (for reports and tests).
    """

    def __init__(self, size: int, name: str = ""):
        if size < 1:
            raise ValueError("a cache keeps at least one entry")
        self.size = int(size)
        self.name = name
        self._values: OrderedDict[str, V] = OrderedDict()
        self._lock = threading.Lock()
        self._key_locks: dict[str, threading.Lock] = {}
        self.builds = 0  # values built (a test reads it: one build per key)

    def get(self, key: str, build: Callable[[], V]) -> V:
        """The value of ``key``, built by ``build()`` when not cached (once, however many
        threads ask at the same time)."""
        with self._lock:
            if key in self._values:
                self._values.move_to_end(key)
                return self._values[key]
            key_lock = self._key_locks.setdefault(key, threading.Lock())
        with key_lock:
            with self._lock:
                if key in self._values:
                    self._values.move_to_end(key)
                    return self._values[key]
            value = build()
            with self._lock:
                self._values[key] = value
                self.builds += 1
                while len(self._values) > self.size:
                    self._values.popitem(last=False)
                self._key_locks.pop(key, None)
            return value

    def clear(self) -> None:
        """Forget every value."""
        with self._lock:
            self._values.clear()

    def __len__(self) -> int:
        return len(self._values)


__all__ = ["KeyedCache", "cache_key"]
