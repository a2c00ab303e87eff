"""Trivial partners: uniformly random actions, standing still, and parking out of the partner's way
(lower bounds in every table)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from overcooked_pz.adaptation.candidates import step_aside
from overcooked_pz.constants import ACTION_STAY, NUM_ACTIONS, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import plan_to_cell, plan_to_interact
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks.parking import park_cell
from overcooked_pz.tasks.reach import reachable

HANDS = ("keep", "set_down")
"""What a parking agent does with what it holds: ``keep`` it (the trivial park+GA, which starts
empty-handed and never picks anything up), or ``set_down`` first on a free counter. Why: the greedy
rules count an ingredient or a dish another player holds as on its way to the pot
(:func:`~overcooked_pz.tasks.needs.ingredient_needs`), so a robot that parks holding the pot's last
onion leaves a greedy partner waiting for it all game (on cramped dev kitchens a park from mid-game
holding an onion scored 0 in 150 ticks, the same park empty-handed 40)."""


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


def set_down_action(layout: Layout, state: OvercookedState, agent: int) -> int | None:
    """The next move of setting down what ``agent`` holds: towards (then interacting with) a free
    counter around its partner, one the partner reaches first (so it can use the item), then the
    nearest (the one BFS, :func:`~overcooked_pz.planning.bfs.plan_to_interact`); None when its hands
    are empty or no free counter is reachable now."""
    me = state.players[agent]
    if me.held is None:
        return None
    others = tuple(p.position for i, p in enumerate(state.players) if i != agent)
    theirs = frozenset().union(*(reachable(layout, o) for o in others)) if others else frozenset()
    mine = reachable(layout, me.position)
    options = [
        (c not in theirs, plan.cost, c, plan)
        for c in layout.counters
        if c in mine and c not in state.objects
        and (plan := plan_to_interact(layout, me.position, me.orientation, c, others)) is not None
    ]
    if not options:
        return None
    return min(options, key=lambda o: o[:3])[3].actions[0]


def park_action(
    layout: Layout,
    state: OvercookedState,
    agent: int,
    cell: Pos,
    when_blocked: Callable[[], int | None] | None = None,
    hands: str = "keep",
) -> int:
    """One tick of parking on ``cell``: a step towards it around the partner, then standing.
    While the partner blocks every way it waits (walking into it deadlocks a greedy partner in a
    corridor), unless ``when_blocked`` gives another action. ``hands: set_down``: first set down
    what it holds (:data:`HANDS`)."""
    if hands == "set_down" and (action := set_down_action(layout, state, agent)) is not None:
        return action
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
    picked again from a later state can stand in the partner's way). ``hands``: see :data:`HANDS`;
    ``yield_way``: while the partner blocks every way to the cell, step off its greedy route
    (:func:`~overcooked_pz.adaptation.candidates.step_aside`) instead of waiting on it."""

    name = "park"

    def __init__(
        self, cell: Pos | None = None, hands: str = "keep", yield_way: bool = False, old_dynamics: bool = False
    ) -> None:
        super().__init__()
        if hands not in HANDS:
            raise UserError(f"park.hands: expected one of {', '.join(HANDS)}, got {hands!r}")
        if not isinstance(yield_way, bool):
            raise UserError(f"park.yield_way: expected true or false, got {yield_way!r}")
        self.start_cell = None if cell is None else (int(cell[0]), int(cell[1]))
        self.hands, self.yield_way, self.old_dynamics = hands, yield_way, old_dynamics

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self.cell: Pos | None = self.start_cell

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        assert self.layout is not None
        if self.cell is None:
            self.cell = park_cell(self.layout, state, self.index)
        layout, index = self.layout, self.index
        aside = (lambda: step_aside(layout, state, index, self.old_dynamics)) if self.yield_way else None
        return park_action(layout, state, index, self.cell, aside, self.hands)
