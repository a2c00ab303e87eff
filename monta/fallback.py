"""MonTA's fallback when nobody can give way (``handoff: true``, with ``decide: adapters``).

When the robot has been blocked ``patience`` ticks (its goal is reachable, but not around the
partner), :class:`Fallback` first asks an idle human to step aside, else the one holding the item
puts it on the counter both reach (:func:`handoff_counter`) and the other takes it ("I will drop
the onion onto the counter at (x, y)" then "Please pick up the onion from ..."); counted in
``handoffs``. An idle robot standing on the human's way steps off it on its own (``make_way``).
A planning-tool fallback: it reads the layout, never a model.
"""

from __future__ import annotations

import math
from typing import Any

from monta.goals import Goals
from monta.memory import Detour, Handoff, Memory, Override, Seat
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning import distances
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import (
    DROP_ITEM,
    PICKUP_DISH,
    PICKUP_ITEM,
    PICKUP_ONION,
    PICKUP_TOMATO,
    Subtask,
    greedy_plan,
    interact_cost,
)


def handoff_counter(layout: Layout, state: OvercookedState, giver: int, taker: int) -> Pos | None:
    """The empty counter the giver reaches without passing the taker and the taker reaches
    without passing the giver, cheapest for both together (None: no such counter)."""
    g, t = state.players[giver], state.players[taker]
    best: tuple[float, float, Pos] | None = None
    for cell in layout.counters:
        if cell in state.objects:
            continue
        cost_g = interact_cost(layout, g, cell, frozenset({t.position}))
        cost_t = interact_cost(layout, t, cell, frozenset({g.position}))
        if math.isinf(cost_g) or math.isinf(cost_t):
            continue
        key = (cost_g + cost_t, cost_g, cell)
        best = key if best is None or key < best else best
    return None if best is None else best[2]


def give_way_cell(layout: Layout, state: OvercookedState, agent: int, avoid: frozenset[Pos]) -> Pos | None:
    """The nearest floor cell ``agent`` reaches (the partner's cell blocked) off the cells in ``avoid``."""
    me = state.players[agent].position
    others = tuple(p.position for i, p in enumerate(state.players) if i != agent)
    dist = distances(layout, me, others)
    options = [c for c in dist if c not in avoid and c != me]
    return min(options, key=lambda c: (dist[c], c)) if options else None


def partner_intent(subtask: Subtask, held: str | None) -> dict[str, Any]:
    """An instruction's intent in the vocabulary a simulated partner follows (see
    :class:`~baselines.instructable.InstructableGreedy`), with the subtask kept for readers."""
    target = None if subtask.target is None else list(subtask.target)
    base = {"subtask": str(subtask), "target": target}
    if subtask.kind == DROP_ITEM and held:
        return {**base, "action": "drop", "item": held, "cell": target}
    items = {PICKUP_ONION: "onion", PICKUP_TOMATO: "tomato", PICKUP_DISH: "dish"}
    if subtask.kind in items:
        return {**base, "action": "pickup", "item": items[subtask.kind]}
    return {**base, "action": "subtask"}


class Fallback:
    """The hand-off and make-way steps (see the module docstring)."""

    def __init__(self, goals: Goals, memory: Memory, *, patience: int, adapt_timeout: int, cooldown: int) -> None:
        self.goals = goals
        self.memory = memory
        self.patience = patience
        self.adapt_timeout = adapt_timeout
        self.cooldown = cooldown
        self.seat: Seat | None = None
        self._blocked_ticks = 0

    def reset(self, seat: Seat) -> None:
        self.seat, self._blocked_ticks = seat, 0

    def step(self, state: OvercookedState) -> None:
        """Make way, else advance a hand-off under way, else start one after ``patience`` blocked ticks."""
        memory, seat = self.memory, self.seat
        assert seat is not None
        if self._make_way(state):
            return
        self._blocked_ticks = self._blocked_ticks + 1 if self._is_blocked(state) else 0
        if memory.handoff is not None:
            self._advance_handoff(state)
            return
        if memory.busy or self._blocked_ticks < self.patience:
            return
        if self._start_handoff(state):
            seat.stats.count("handoffs")
            seat.stats.count("adaptations")
            memory.adapting_since = state.timestep
            self._blocked_ticks = 0

    def _finish(self, tick: int) -> None:
        self.memory.finish_adaptation(tick, self.cooldown)

    def _is_blocked(self, state: OvercookedState) -> bool:
        """The robot's goal is reachable, but not around the partner."""
        assert self.seat is not None
        goal = self.goals.robot(state)
        if goal is None:
            return False
        layout, index = self.seat.layout, self.seat.index
        if greedy_plan(layout, state, index, goal, avoid_partner=True) is not None:
            return False
        return greedy_plan(layout, state, index, goal) is not None

    def _make_way(self, state: OvercookedState) -> bool:
        """An idle robot standing on the human's way steps off it ("I will adapt to location ...")."""
        seat = self.seat
        assert seat is not None
        goal = self.goals.human(state)
        if self.memory.detour is not None or self.goals.robot(state) is not None or goal is None:
            return False
        plan = greedy_plan(seat.layout, state, seat.human, goal)
        me = state.players[seat.index].position
        if plan is None or me not in plan.cells:
            return False
        cell = give_way_cell(seat.layout, state, seat.index, frozenset(plan.cells))
        if cell is None:
            return False
        self.memory.detour = Detour(cell, state.timestep)
        seat.send(
            oracle.path_instruction("robot", cell),
            kind="notice",
            timestep=state.timestep,
            **oracle.path_intent("robot", cell),
        )
        seat.stats.count("make_way")
        return True

    def _start_handoff(self, state: OvercookedState) -> bool:
        seat, memory = self.seat, self.memory
        assert seat is not None
        t, until = state.timestep, state.timestep + self.adapt_timeout
        robot, human = state.players[seat.index], state.players[seat.human]
        if self.goals.human(state) is None and self._ask_give_way(state):
            return True
        if robot.held is not None:
            cell = handoff_counter(seat.layout, state, seat.index, seat.human)
            if cell is None:
                return False
            drop = Subtask(DROP_ITEM, cell)
            memory.robot_override = Override(drop, until)
            memory.handoff = Handoff(cell, "robot", robot.held.name, t)
            seat.send(
                oracle.subtask_instruction("robot", drop, robot.held),
                kind="notice",
                timestep=t,
                **oracle.subtask_intent("robot", drop),
            )
            return True
        if human.held is not None:
            cell = handoff_counter(seat.layout, state, seat.human, seat.index)
            if cell is None:
                return False
            drop = Subtask(DROP_ITEM, cell)
            memory.handoff = Handoff(cell, "human", human.held.name, t)
            memory.human_override = Override(drop, until)
            seat.send(
                oracle.subtask_instruction("human", drop, human.held),
                kind="instruction",
                timestep=t,
                **partner_intent(drop, human.held.name),
            )
            return True
        return self._ask_give_way(state)

    def _ask_give_way(self, state: OvercookedState) -> bool:
        """Ask the human to step off the robot's path ("Could you adapt to location [x, y]?")."""
        seat = self.seat
        assert seat is not None
        goal = self.goals.robot(state)
        plan = None if goal is None else greedy_plan(seat.layout, state, seat.index, goal)
        cell = None if plan is None else give_way_cell(seat.layout, state, seat.human, frozenset(plan.cells))
        if cell is None:
            return False
        t = state.timestep
        seat.send(
            oracle.path_instruction("human", cell), kind="instruction", timestep=t, **oracle.path_intent("human", cell)
        )
        return True

    def _advance_handoff(self, state: OvercookedState) -> None:
        """Giving -> taking -> done (or abandoned after ``adapt_timeout``)."""
        seat, memory = self.seat, self.memory
        h = memory.handoff
        assert h is not None and seat is not None
        t, until = state.timestep, state.timestep + self.adapt_timeout
        placed = h.counter in state.objects
        if t - h.tick > 2 * self.adapt_timeout:
            memory.handoff = None
            self._finish(t)
            return
        if h.stage == "giving" and placed:
            memory.handoff = Handoff(h.counter, h.giver, h.item, t, "taking")
            take = Subtask(PICKUP_ITEM, h.counter)
            if h.giver == "robot" and state.players[seat.human].held is not None:
                memory.robot_override = None  # the human's hands are full: the drop only clears the way
                return
            if h.giver == "robot":
                memory.robot_override = None
                memory.human_override = Override(take, until)
                seat.send(
                    oracle.subtask_instruction("human", take, None).replace("the item", f"the {h.item}"),
                    kind="instruction",
                    timestep=t,
                    **partner_intent(take, None),
                )
            else:
                memory.robot_override = Override(take, until)
            return
        if h.stage == "giving" and memory.robot_override is None and h.giver == "robot":
            memory.handoff = None  # the drop was abandoned
            self._finish(t)
            return
        if h.stage == "taking" and not placed:
            memory.handoff = None
            self._finish(t)


__all__ = ["Fallback", "give_way_cell", "handoff_counter", "partner_intent"]
