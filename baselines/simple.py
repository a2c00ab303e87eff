"""Trivial partners: uniformly random actions, standing still, and parking out of the partner's way
(lower bounds in every table)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from overcooked_pz.constants import ACTION_STAY, NUM_ACTIONS, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import plan_to_cell
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks.parking import park_cell


class RandomAgent(Policy):
    """Uniformly random actions from ``self.rng`` (``allow_interact=False`` only moves and stays)."""

    name = "random"

    def __init__(self, allow_interact: bool = True) -> None:
        super().__init__()
        self.allow_interact = allow_interact

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        n = NUM_ACTIONS if self.allow_interact else NUM_ACTIONS - 1
        self.last_probs = tuple(1.0 / n if a < n else 0.0 for a in range(NUM_ACTIONS))
        """The distribution the action was drawn from (read by :mod:`overcooked_pz.likeness`)."""
        return self.rng.randrange(n)


class StayAgent(Policy):
    """Never moves: the partner does everything alone."""

    name = "stay"

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        return ACTION_STAY


def park_action(
    layout: Layout,
    state: OvercookedState,
    agent: int,
    cell: Pos,
    when_blocked: Callable[[], int | None] | None = None,
) -> int:
    """One tick of parking on ``cell``: a step towards it around the partner, then standing.
    While the partner blocks every way it waits (walking into it deadlocks a greedy partner in a
    corridor), unless ``when_blocked`` gives another action."""
    me = state.players[agent]
    others = tuple(p.position for i, p in enumerate(state.players) if i != agent)
    plan = plan_to_cell(layout, me.position, me.orientation, cell, others)
    if plan is None and when_blocked is not None and (action := when_blocked()) is not None:
        return action
    return plan.actions[0] if plan is not None and plan.actions else ACTION_STAY


class ParkAgent(Policy):
    """Walks to the cell out of its partner's work routes (:func:`~overcooked_pz.tasks.park_cell`,
    chosen from the first state it sees) and stands there all game: the partner works alone.
    ``cell``: park there instead (a forward game of a robot already parked keeps its cell: one
    picked again from a later state can stand in the partner's way)."""

    name = "park"

    def __init__(self, cell: Pos | None = None) -> None:
        super().__init__()
        self.start_cell = None if cell is None else (int(cell[0]), int(cell[1]))

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self.cell: Pos | None = self.start_cell

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        assert self.layout is not None
        if self.cell is None:
            self.cell = park_cell(self.layout, state, self.index)
        return park_action(self.layout, state, self.index, self.cell)
