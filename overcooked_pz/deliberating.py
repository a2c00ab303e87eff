"""A policy made to pay for its decisions under the clock (a stand-in for a slow model's pace).

Apart from :mod:`overcooked_pz.clock` so that the clocks do not depend on the policy interface
(the policy's ``act`` takes a :class:`~overcooked_pz.clock.Clock`).
"""

from __future__ import annotations

from overcooked_pz.clock import Clock, PausedClock, Thought, check_while_thinking
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Message, Policy
from overcooked_pz.state import OvercookedState
from overcooked_pz.stats import PolicyStats


class DeliberatingPolicy(Policy):
    """Any policy made to pay for its decisions: each ``act`` of the inner policy goes through
    ``clock.think(module, ...)`` on the state of the tick it was asked on, so under a realtime
    clock it lands late, on a stale state, like a language-model agent's. While a decision is
    pending the wrapper stays (``while_thinking="stay"``) or repeats its last action
    (``"continue"``). Under the paused clock it plays exactly like the inner policy.
    """

    def __init__(self, inner: Policy, module: str = "decide", while_thinking: str = "stay") -> None:
        self.inner = inner
        super().__init__()
        self.module = module
        self.while_thinking = check_while_thinking(while_thinking)
        self.name = f"{inner.name}~"
        self._pending: Thought | None = None
        self._last = ACTION_STAY
        self._inner_clock = PausedClock()

    # The inner policy's stats and outbox are the wrapper's, so the runner sees what it reports.
    @property  # type: ignore[override]
    def stats(self) -> PolicyStats:
        return self.inner.stats

    @stats.setter
    def stats(self, value: PolicyStats) -> None:
        self.inner.stats = value

    @property  # type: ignore[override]
    def outbox(self) -> list[Message]:
        return self.inner.outbox

    @outbox.setter
    def outbox(self, value: list[Message]) -> None:
        self.inner.outbox = value

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        self.inner.reset(layout, index, seed)
        self.layout, self.index = layout, index
        self._inner_clock = PausedClock(PolicyStats())
        self._pending, self._last = None, ACTION_STAY

    def act(self, state: OvercookedState, clock: Clock) -> int:
        if self._pending is None:
            self._pending = clock.think(self.module, self._decide, state)
        if not self._pending.ready:
            self.stats.count("ticks_thinking")
            return ACTION_STAY if self.while_thinking == "stay" else self._last
        action, self._pending = self._pending.result(), None
        self._last = action
        return action

    def _decide(self, state: OvercookedState) -> int:
        self._inner_clock.tick = state.timestep
        return int(self.inner.act(state, self._inner_clock))

    def receive(self, message: Message) -> None:
        self.inner.receive(message)

    def close(self) -> None:
        self.inner.close()
