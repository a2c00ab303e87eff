"""Trivial partners: uniformly random actions, and standing still (lower bounds in every table)."""

from __future__ import annotations

from typing import Any

from overcooked_pz.constants import ACTION_STAY, NUM_ACTIONS
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState


class RandomAgent(Policy):
    """Uniformly random actions from ``self.rng`` (``allow_interact=False`` only moves and stays)."""

    name = "random"

    def __init__(self, allow_interact: bool = True) -> None:
        super().__init__()
        self.allow_interact = allow_interact

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        return self.rng.randrange(NUM_ACTIONS if self.allow_interact else NUM_ACTIONS - 1)


class StayAgent(Policy):
    """Never moves: the partner does everything alone."""

    name = "stay"

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        return ACTION_STAY
