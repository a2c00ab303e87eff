"""What a policy reports at the end of an episode: latencies, counters and failures.

Its own module because both the policies (:mod:`overcooked_pz.policy`) and the clocks that time
their thinking (:mod:`overcooked_pz.clock`) write into it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass
class PolicyStats:
    """What a policy reports at the end of an episode (goes into the results file)."""

    latencies: dict[str, list[float]] = field(default_factory=dict)
    """Seconds per decision, by module (e.g. ``"monitor"``, ``"subtask_adapter"``)."""
    counters: dict[str, int] = field(default_factory=dict)
    """Event counts, e.g. ``adaptations``, ``instructions_sent``, ``stuck_steps``."""
    failures: list[dict[str, Any]] = field(default_factory=list)
    """Malformed model outputs and the like, with the raw text kept."""

    def count(self, key: str, n: int = 1) -> None:
        self.counters[key] = self.counters.get(key, 0) + n

    def record_latency(self, module: str, seconds: float) -> None:
        self.latencies.setdefault(module, []).append(seconds)
