"""The scripted partner of the paper: :class:`GreedyAgent` (GA); the instruction-following
stand-in for a human is :class:`baselines.instructable.InstructableGreedy`.

The subtask rules live in :func:`overcooked_pz.tasks.greedy_choices` (shared with the analysis);
this module adds motion, noise, and getting unstuck.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import replace
from functools import lru_cache
from typing import Any

from overcooked_pz.constants import (
    ACTION_DIRECTION,
    ACTION_INTERACT,
    ACTION_STAY,
    DIRECTION_ACTION,
    DIRECTIONS,
    NUM_ACTIONS,
    Pos,
)
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances, plan_to_cell, plan_to_interact
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState, PlayerState
from overcooked_pz.tasks import (
    Subtask,
    choice_order,
    greedy_choices,
    interact_cost,
    region,
)

WORK_TERRAIN = frozenset("OTPDS")
"""Cells agents come to work at: an idle agent does not wait next to them."""
STUCK_WINDOW = 4
"""Ticks of pose history: a pose seen again this soon after a move means no progress (blocked,
or dancing with the partner around the same cells)."""
BLOCK_MODES = ("always", "adjacent", "never")


def adjacent(a: Pos, b: Pos) -> bool:
    """Whether two cells are grid neighbours (players next to each other can block each other)."""
    return abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1


def waiting_cells(layout: Layout, pos: Pos) -> tuple[Pos, ...]:
    """Open floor cells of ``pos``'s region to wait on: three or more floor neighbours and no
    pot, dispenser or serving cell next to them (else any cell with three or more neighbours)."""
    return _waiting_cells(layout.terrain, layout.floor, region(layout, pos))


@lru_cache(maxsize=256)
def _waiting_cells(terrain: tuple[str, ...], floor: frozenset[Pos], cells: frozenset[Pos]) -> tuple[Pos, ...]:
    def degree(c: Pos) -> int:
        return sum((c[0] + dx, c[1] + dy) in floor for dx, dy in DIRECTIONS)

    def near_feature(c: Pos) -> bool:
        return any(terrain[c[1] + dy][c[0] + dx] in WORK_TERRAIN for dx, dy in DIRECTIONS)

    open_cells = [c for c in cells if degree(c) >= 3]
    quiet = [c for c in open_cells if not near_feature(c)]
    return tuple(sorted(quiet or open_cells))


class StillCounter:
    """How many ticks in a row some players have stood still (same cell, facing and held item),
    counted once a tick: the greedy play's ``still_partner_items`` and MonTA's ``trigger_idle``
    both read it."""

    def __init__(self) -> None:
        self.ticks = 0
        self._seen: tuple[PlayerState, ...] | None = None
        self._at = -1

    def update(self, state: OvercookedState, players: tuple[int, ...]) -> int:
        """Count ``state`` (a second call on the same tick counts nothing) and return the ticks."""
        if state.timestep != self._at:
            self._at = state.timestep
            now = tuple(state.players[i] for i in players)
            self.ticks = self.ticks + 1 if now == self._seen else 0
            self._seen = now
        return self.ticks


class GreedyAgent(Policy):
    """Overcooked-AI's GreedyHumanModel generalised to every order (see
    :func:`~overcooked_pz.tasks.greedy_choices`): each tick it picks the lowest-cost subtask of the
    first rule that applies and takes the first action of the BFS plan to it.

    ``block_partner``: ``"always"`` (default) plans around the partner's current cell, falling
    back to the plan through it when that is the only way (measured, 400 steps, seeds 0-2: it
    avoids the head-on deadlocks of ring kitchens, coordination_ring 100-120 -> 200,
    counter_circuit_o_1order 40-60 -> 160-180); ``"adjacent"`` only when the partner is next to
    it; ``"never"`` ignores the partner, as Overcooked-AI's GreedyHumanModel does.
    ``auto_unstuck``: when its (position, orientation, held item) repeats within
    :data:`STUCK_WINDOW` ticks after a move and the plan asks for another move, take a random
    action that changes its position, or stay (counted in ``stats.counters["stuck_steps"]``). An
    agent with nothing to do waits on an open cell (:func:`waiting_cells`) and steps aside when
    its partner comes next to it. ``handoffs`` (default True): what it cannot use itself goes on a
    counter its partner reaches (False: Overcooked-AI's rule, which scores 0 on
    forced_coordination). ``boltzmann_rationality`` (None: argmin)
    samples subtasks with probability ~ exp(-beta * cost), resampled only when the candidate set
    changes (so it does not dither), and actions by exp(-beta * cost-to-go). ``noise``: the
    probability of a uniformly random action. ``still_partner_items`` (0: off, Overcooked-AI's
    rule): once the partner has stood still (same cell, facing, held item) that many ticks, plan
    as if its hands were empty: the greedy rules count an item another player holds as on its way
    (:func:`~overcooked_pz.tasks.needs.ingredient_needs`), so beside a partner that stopped holding
    the pot's last onion the robot waits for that onion all game. ``solo`` (default False): plan
    as if the partner held and claimed nothing, every tick (the still partner's rule with no wait):
    beside a slow or erratic partner the greedy rules wait for items that arrive late or never;
    collisions are still avoided (the partner's cell is planned around as always). MonTA's mode
    ``solo`` plays it. It never adapts and never talks.
    """

    name = "greedy"

    def __init__(
        self,
        auto_unstuck: bool = True,
        boltzmann_rationality: float | None = None,
        noise: float = 0.0,
        block_partner: str = "always",
        handoffs: bool = True,
        old_dynamics: bool = False,
        still_partner_items: int = 0,
        solo: bool = False,
    ) -> None:
        super().__init__()
        if block_partner not in BLOCK_MODES:
            raise UserError(f"block_partner: {block_partner!r} is not one of {', '.join(BLOCK_MODES)}")
        if not 0 <= noise <= 1:
            raise UserError(f"noise: {noise} is not a probability in [0, 1]")
        if boltzmann_rationality is not None and boltzmann_rationality < 0:
            raise UserError(f"boltzmann_rationality: {boltzmann_rationality} must be >= 0")
        if isinstance(still_partner_items, bool) or not isinstance(still_partner_items, int) or still_partner_items < 0:
            raise UserError(f"still_partner_items: {still_partner_items!r} is not a whole number of ticks >= 0")
        if not isinstance(solo, bool):
            raise UserError(f"solo: {solo!r} is not true or false")
        self.still_partner_items = still_partner_items
        self.solo = solo
        """Plan as if the partner held nothing (MonTA's executor has it set while its mode is ``solo``)."""
        self.auto_unstuck = auto_unstuck
        self.boltzmann_rationality = boltzmann_rationality
        self.noise = noise
        self.block_partner = block_partner
        self.handoffs = handoffs
        self.old_dynamics = old_dynamics
        self._init_episode()

    def _init_episode(self) -> None:
        self.subtask: Subtask | None = None
        self._recent: deque[tuple[Pos, Pos, str | None]] = deque(maxlen=STUCK_WINDOW)
        self._last_action: int = ACTION_STAY
        self._options_key: tuple[Subtask, ...] = ()
        self._partner_still = StillCounter()

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self._init_episode()
        self.stats.counters.setdefault("stuck_steps", 0)

    # -------------------------------------------------------------- choice

    def choose_subtask(self, state: OvercookedState) -> Subtask | None:
        """The subtask to work on this tick."""
        assert self.layout is not None
        options = greedy_choices(self.layout, state, self.index, self.old_dynamics, self.handoffs)
        if not options:
            return None
        if self.boltzmann_rationality is None:
            return min(options, key=choice_order)[0]
        key = tuple(sorted((s for s, _ in options), key=lambda t: t.sort_key))
        if key == self._options_key and self.subtask in key:
            return self.subtask
        self._options_key = key
        return self._sample([s for s, _ in options], [c for _, c in options])

    def _sample(self, items: list[Any], costs: list[float]) -> Any:
        beta = self.boltzmann_rationality or 0.0
        low = min(costs)
        weights = [math.exp(-beta * (c - low)) if c < math.inf else 0.0 for c in costs]
        if sum(weights) <= 0:
            return self.rng.choice(items)
        return self.rng.choices(items, weights)[0]

    # -------------------------------------------------------------- motion

    def _blocked(self, state: OvercookedState) -> tuple[Pos, ...]:
        me = state.players[self.index].position
        others = [p.position for i, p in enumerate(state.players) if i != self.index]
        if self.block_partner == "never":
            return ()
        if self.block_partner == "always":
            return tuple(others)
        return tuple(p for p in others if adjacent(p, me))

    def action_towards(self, state: OvercookedState, target: Pos) -> int:
        """First action of the plan to interact with ``target`` (around the partner if possible)."""
        assert self.layout is not None
        me = state.players[self.index]
        blocked = self._blocked(state)
        plan = plan_to_interact(self.layout, me.position, me.orientation, target, blocked)
        if plan is None and blocked:
            blocked = ()
            plan = plan_to_interact(self.layout, me.position, me.orientation, target)
        if plan is None:
            return ACTION_STAY
        if self.boltzmann_rationality is not None:
            return self._boltzmann_action(state, target, blocked)
        return plan.actions[0]

    def action_to_cell(self, state: OvercookedState, cell: Pos) -> int:
        """First action of the plan to stand on ``cell``; stay when there or unreachable."""
        assert self.layout is not None
        me = state.players[self.index]
        blocked = self._blocked(state)
        plan = plan_to_cell(self.layout, me.position, me.orientation, cell, blocked)
        if plan is None and blocked:
            plan = plan_to_cell(self.layout, me.position, me.orientation, cell)
        return plan.actions[0] if plan is not None and plan.actions else ACTION_STAY

    def _boltzmann_action(self, state: OvercookedState, target: Pos, blocked: tuple[Pos, ...]) -> int:
        assert self.layout is not None
        me = state.players[self.index]
        block = frozenset(blocked)
        here = interact_cost(self.layout, me, target, block)
        costs = []
        for action in range(NUM_ACTIONS):
            if action == ACTION_INTERACT:
                costs.append(1.0 if here == 1 else here + 1)
            elif action == ACTION_STAY:
                costs.append(here + 1)
            else:
                d = ACTION_DIRECTION[action]
                nxt = self.layout.moves[(me.position, d)]
                nxt = me.position if nxt in block else nxt
                costs.append(1 + interact_cost(self.layout, PlayerState(nxt, d), target, block))
        return self._sample(list(range(NUM_ACTIONS)), costs)

    def _unstick(self, state: OvercookedState) -> int:
        """A random action that changes position, or stay (Overcooked-AI keeps staying among the
        options, which breaks the lock-step cycles two agents fall into in single-file passages)."""
        assert self.layout is not None
        me = state.players[self.index].position
        others = {p.position for i, p in enumerate(state.players) if i != self.index}
        moves = [DIRECTION_ACTION[d] for d in DIRECTIONS if (n := self.layout.moves[(me, d)]) != me and n not in others]
        return self.rng.choice(moves + [ACTION_STAY])

    # -------------------------------------------------------------- act

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        action = self._act(self._planned_on(state))
        return self._finish(state, action)

    @property
    def still_partner_ticks(self) -> int:
        """Ticks the partner has stood still, as last watched (0 with ``still_partner_items`` off)."""
        return self._partner_still.ticks

    def watch(self, state: OvercookedState) -> None:
        """Count how long the partner has stood still (once a tick; a player that does not act on
        every tick, MonTA's executor while it parks, is shown each state through this)."""
        if self.still_partner_items:
            self._partner_still.update(state, tuple(i for i in range(len(state.players)) if i != self.index))

    def _planned_on(self, state: OvercookedState) -> OvercookedState:
        """The state the plan is made on: ``state``, or with the partner's hands emptied (``solo``,
        or a partner still for ``still_partner_items`` ticks; the action is played on the real state)."""
        if not self.solo and not self.still_partner_items:
            return state
        self.watch(state)
        others = tuple(p for i, p in enumerate(state.players) if i != self.index)
        if all(p.held is None for p in others):
            return state
        if not self.solo and self._partner_still.ticks < self.still_partner_items:
            return state
        self.stats.count("solo_plans" if self.solo else "still_partner_plans")
        players = tuple(p if i == self.index else replace(p, held=None) for i, p in enumerate(state.players))
        return state.with_players(players)

    def _act(self, state: OvercookedState) -> int:
        assert self.layout is not None
        self.subtask = self.choose_subtask(state)
        if self.subtask is None:
            return self._idle(state)
        target = self.subtask.target
        assert target is not None
        return self.action_towards(state, target)

    def _idle(self, state: OvercookedState) -> int:
        """Nothing to do: wait on the nearest open cell (see :func:`waiting_cells`), so an idle
        agent never parks in a doorway or on a stand cell, and step aside when the partner is next
        to it."""
        assert self.layout is not None
        me = state.players[self.index].position
        others = {p.position for i, p in enumerate(state.players) if i != self.index}
        spots = [c for c in waiting_cells(self.layout, me) if c not in others]
        if spots and me not in spots:
            dist = distances(self.layout, me, tuple(others))
            reachable_spots = [c for c in spots if c in dist]
            if reachable_spots:
                return self.action_to_cell(state, min(reachable_spots, key=lambda c: (dist[c], c)))
        if self.auto_unstuck and any(adjacent(p, me) for p in others):
            return self._unstick(state)
        return ACTION_STAY

    def _finish(self, state: OvercookedState, action: int) -> int:
        me = state.players[self.index]
        pose = (me.position, me.orientation, None if me.held is None else me.held.name)
        moved_last = self._last_action in ACTION_DIRECTION
        if self.auto_unstuck and moved_last and pose in self._recent and action in ACTION_DIRECTION:
            self.stats.count("stuck_steps")
            action = self._unstick(state)
        self._recent.append(pose)
        if self.noise and self.rng.random() < self.noise:
            action = self.rng.randrange(NUM_ACTIONS)
        self._last_action = action
        return action
