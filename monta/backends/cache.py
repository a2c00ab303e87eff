"""A small per-process LRU cache of model results.

An agent asks its models the same question again and again (the Monitor re-scores the same
situation every tick while nothing changes), so an exact repeat is answered from memory in
microseconds instead of a forward pass: evaluations and paused games run faster. Never where a
latency is measured: inside a decision a real-time or wall clock times
(:func:`overcooked_pz.latency.deciding`) the cache stays silent, and a paused decision it answered
is left out of the latency samples. Keys are ``(backend id, method, inputs)``; inputs are
serialised to canonical JSON so that equal prompts (str or message lists) give equal keys.
"""

from __future__ import annotations

import json
import threading
from collections import Counter, OrderedDict
from collections.abc import Hashable
from dataclasses import dataclass
from typing import Any

__all__ = ["CacheInfo", "ResultCache", "make_key", "process_cache"]

CacheKey = tuple[str, str, str]


@dataclass(frozen=True)
class CacheInfo:
    """A snapshot of a cache's counters: how often it saved a model call."""

    hits: int
    misses: int
    size: int
    maxsize: int
    hits_by_method: dict[str, int]

    @property
    def hit_rate(self) -> float:
        total = self.hits + self.misses
        return self.hits / total if total else 0.0


def make_key(backend_id: str, method: str, inputs: Any) -> CacheKey:
    """A hashable key for one call; ``inputs`` must be JSON-serialisable (str, numbers, lists, dicts)."""
    return backend_id, method, json.dumps(inputs, sort_keys=True, ensure_ascii=False, separators=(",", ":"))


class ResultCache:
    """Thread-safe LRU map from call keys to results, counting hits and misses.

    Values should be immutable (frozen dataclasses, read-only arrays): a hit returns the stored
    object itself, shared by every caller.
    """

    def __init__(self, maxsize: int = 4096) -> None:
        if maxsize < 1:
            raise ValueError(f"maxsize must be >= 1, got {maxsize}")
        self._maxsize = maxsize
        self._data: OrderedDict[Hashable, Any] = OrderedDict()
        self._lock = threading.Lock()
        self._hits = 0
        self._misses = 0
        self._hits_by_method: Counter[str] = Counter()

    def get(self, key: CacheKey) -> tuple[bool, Any]:
        """``(True, value)`` on a hit (and marks it most recently used), else ``(False, None)``."""
        with self._lock:
            if key in self._data:
                self._data.move_to_end(key)
                self._hits += 1
                self._hits_by_method[key[1]] += 1
                return True, self._data[key]
            self._misses += 1
            return False, None

    def put(self, key: CacheKey, value: Any) -> None:
        with self._lock:
            self._data[key] = value
            self._data.move_to_end(key)
            while len(self._data) > self._maxsize:
                self._data.popitem(last=False)

    def clear(self) -> None:
        """Forget every entry and reset the counters."""
        with self._lock:
            self._data.clear()
            self._hits = self._misses = 0
            self._hits_by_method.clear()

    def info(self) -> CacheInfo:
        with self._lock:
            return CacheInfo(self._hits, self._misses, len(self._data), self._maxsize, dict(self._hits_by_method))

    def __len__(self) -> int:
        return len(self._data)


_PROCESS_CACHE = ResultCache()


def process_cache() -> ResultCache:
    """The cache every backend shares unless it is given its own (a memo, not configuration)."""
    return _PROCESS_CACHE
