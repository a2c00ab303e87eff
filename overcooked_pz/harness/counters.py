"""A record's per-episode counters (``deliveries``, ``adaptations``, ...), read one way everywhere.

A leaf module (no project imports): the results schema, the report and the gain tables all read
counters, and :mod:`~overcooked_pz.harness.results` sits above the config that imports the gain tables.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any


def record_count(rec: Mapping[str, Any], key: str) -> float:
    """A record's counter: absent and ``null`` both read 0, since the schema allows either for a
    counter a run did not keep."""
    value = rec.get(key)
    return 0.0 if value is None else float(value)


__all__ = ["record_count"]
