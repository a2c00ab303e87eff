"""MonTA's monitor part: the fast module asked every ``monitor_every`` ticks whether to adapt.

The module (``monitor: {kind: embedding, path: DIR}``, ``oracle``, ``never``, ...) is asked
through the clock as module ``monitor`` with the :class:`~overcooked_pz.adaptation.frame.Situation`
of the tick, so under a real-time clock its latency costs ticks and its verdict is about a
slightly old state. A module that fails or answers out of format is counted in
``stats.failures``; its verdict is then ignored.
"""

from __future__ import annotations

from typing import Any

from monta.memory import Seat
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision
from overcooked_pz.state import OvercookedState

NEVER = -(10**9)


class Monitor:
    """Asks ``module`` (anything with ``assess(situation) -> MonitorDecision``) and collects."""

    def __init__(self, module: Any, every: int) -> None:
        self.module = module
        self.every = every
        self.seat: Seat | None = None
        self._thought: Any = None
        self._last = NEVER

    def reset(self, seat: Seat) -> None:
        self.seat, self._thought, self._last = seat, None, NEVER

    @property
    def idle(self) -> bool:
        """No verdict is on its way."""
        return self._thought is None

    def due(self, state: OvercookedState) -> bool:
        """Time to ask again (never without a module: ``decide: learned`` may run without one)."""
        return self.module is not None and state.timestep - self._last >= self.every

    def ask(self, state: OvercookedState, situation: Situation) -> None:
        assert self.seat is not None
        self._thought = self.seat.think("monitor", self.module.assess, situation)
        self._last = state.timestep

    def collect(self, state: OvercookedState) -> MonitorDecision | None:
        """The verdict that landed by this tick (None: none landed, or it failed)."""
        thought = self._thought
        if thought is None or not thought.ready:
            return None
        assert self.seat is not None
        self._thought = None
        decision = self.seat.result(thought, "monitor", state)
        return decision if isinstance(decision, MonitorDecision) else None


__all__ = ["Monitor"]
