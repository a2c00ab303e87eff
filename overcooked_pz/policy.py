"""The one interface every partner implements: greedy, random, stay, SAA, MonTA, a person in
the browser, a trained RL policy.

A policy is reset with the layout and its player index, then asked for one action per tick
with :meth:`Policy.act`. Policies that think for a while (language models) do not block the
game: they hand slow work to the ``clock`` they are given (:class:`overcooked_pz.clock.Clock`),
which runs it and delivers the result after the latency it cost (measured, or drawn from a
latency model), while the policy keeps executing its previous plan. Instructions between
partners travel as :class:`Message` objects: a policy puts them in its ``outbox``; the runner
delivers them to the partner's :meth:`Policy.receive` (and, in the browser, to the panel).
"""

from __future__ import annotations

import random
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.clock import Clock
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState
from overcooked_pz.stats import PolicyStats


@dataclass(frozen=True)
class Message:
    """A line of the communication channel.

    ``kind`` is ``"instruction"`` (asks the partner to do something), ``"notice"`` (announces
    the sender's own adaptation, e.g. "I will adapt to location [3, 2]") or ``"chat"``.
    ``intent`` is the machine-readable meaning (e.g. ``{"action": "adapt_to", "cell": [3, 2]}``,
    ``{"action": "pickup", "item": "dish"}``, ``{"action": "drop", "item": "onion", "cell":
    [2, 0]}``) so a simulated partner can follow it without parsing text.
    """

    sender: int
    text: str
    kind: str = "instruction"
    intent: dict[str, Any] = field(default_factory=dict)
    timestep: int = 0


class Policy(ABC):
    """Base class of every partner. Subclasses implement :meth:`act`; the rest is optional."""

    name: str = "policy"

    def __init__(self) -> None:
        self.layout: Layout | None = None
        self.index: int = 0
        self.rng = random.Random(0)
        self.outbox: list[Message] = []
        self.stats = PolicyStats()

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        """Start an episode as player ``index`` on ``layout``; all randomness comes from ``seed``."""
        self.layout = layout
        self.index = index
        self.rng = random.Random(seed)
        self.outbox = []
        self.stats = PolicyStats()

    @abstractmethod
    def act(self, state: OvercookedState, clock: Clock) -> int:
        """The action for this tick (0 N, 1 S, 2 E, 3 W, 4 stay, 5 interact)."""

    def receive(self, message: Message) -> None:
        """A message from the partner. Policies that cannot follow instructions ignore it."""

    def send(self, text: str, kind: str = "instruction", timestep: int = 0, **intent: Any) -> Message:
        message = Message(self.index, text, kind, dict(intent), timestep)
        self.outbox.append(message)
        self.stats.count("instructions_sent" if kind == "instruction" else f"{kind}s_sent")
        return message

    def close(self) -> None:
        """Release resources (model handles, threads)."""


def exchange_messages(policies: Sequence[Policy]) -> list[tuple[int, Message]]:
    """Empty every player's outbox into the others' :meth:`Policy.receive`: the one delivery
    rule (the runner each tick, simulated games alike). Returns ``(sender index, message)`` in
    delivery order."""
    delivered = []
    for i, policy in enumerate(policies):
        outbox, policy.outbox = policy.outbox, []
        for message in outbox:
            for j, other in enumerate(policies):
                if j != i:
                    other.receive(message)
            delivered.append((i, message))
    return delivered


def partner_index(index: int) -> int:
    """The other player of a two-player team."""
    return 1 - index


def cell_of(value: Any) -> Pos:
    """``[x, y]`` or ``(x, y)`` as a cell tuple."""
    return (int(value[0]), int(value[1]))
