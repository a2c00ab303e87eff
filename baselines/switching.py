"""A partner that changes behaviour mid-game: one registry policy until tick ``at``, another after.

Why: against a partner that plays one way all game, a whole-game strategy picked at the first
tick (work greedily, park out of its way) is near-optimal, so live adaptation cannot pay. A
partner that stops working at tick 200 (greedy, then idle) makes parking fail by construction;
one that starts working at tick 200 (idle, then greedy) makes never adapting fail wherever two
greedy players block each other (low-fluency kitchens): the best play works alone, then gives
way. The switch reads the state's tick, so a copy started mid-game (the oracle's simulations)
switches at the same tick.

    partners: [greedy, {name: switching, params: {before: greedy, after: stay, at: 200}}]
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from overcooked_pz.clock import Clock
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Message, Policy
from overcooked_pz.state import OvercookedState


def _build(spec: Any, where: str) -> Policy:
    """A registry policy from a name or ``{name, params}``; one clear line when malformed."""
    if isinstance(spec, str):
        name, params = spec, {}
    elif isinstance(spec, Mapping) and isinstance(spec.get("name"), str):
        name, params = spec["name"], spec.get("params") or {}
        extra = sorted(set(spec) - {"name", "params"})
        if extra:
            raise UserError(f"switching.{where}.{extra[0]}: unknown field (known: name, params)")
        if not isinstance(params, Mapping):
            raise UserError(f"switching.{where}.params: expected a mapping, got {params!r}")
    else:
        raise UserError(f"switching.{where}: expected a policy name or {{name: ..., params: {{...}}}}, got {spec!r}")
    try:
        return make_policy(name, **dict(params))
    except UserError as exc:
        raise UserError(f"switching.{where}: {exc}") from None


class SwitchingPartner(Policy):
    """``before`` until tick ``at`` (the state's ``timestep``), ``after`` from then on (see the
    module docstring). Both are reset with this player's seed; messages reach both (one that
    cannot follow instructions ignores them); both count into this player's stats."""

    name = "switching"

    def __init__(self, before: Any = "greedy", after: Any = "stay", at: int = 200) -> None:
        super().__init__()
        if not isinstance(at, int) or isinstance(at, bool) or at < 0:
            raise UserError(f"switching.at: expected a whole number of ticks >= 0, got {at!r}")
        self.at = at
        self.parts = (_build(before, "before"), _build(after, "after"))

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        for part in self.parts:
            part.reset(layout, index, seed)
            part.stats = self.stats

    def act(self, state: OvercookedState, clock: Clock) -> int:
        part = self.parts[state.timestep >= self.at]
        action = part.act(state, clock)
        self.outbox.extend(part.outbox)
        part.outbox.clear()
        return action

    def receive(self, message: Message) -> None:
        for part in self.parts:
            part.receive(message)

    def close(self) -> None:
        for part in self.parts:
            part.close()


__all__ = ["SwitchingPartner"]
