"""MonTA's planning fallback when nobody can give way: hand the item over a counter.

When the robot has been blocked ``patience`` ticks (its goal is reachable, but not around the
partner), :class:`HandoffFallback` first asks an idle human to step aside, else the one holding
the item puts it on the counter both reach (:func:`handoff_counter`) and the other takes it
("I will drop the onion onto the counter at (x, y)" then "Please pick up the onion from ...").
An idle robot standing on the human's way steps off it on its own. It is a mixin of
:class:`monta.agent.MonTA`, which owns the goals, the adaptation bookkeeping and messages.
"""

from __future__ import annotations

import math
from abc import abstractmethod
from dataclasses import dataclass
from typing import Any

from baselines.greedy import GreedyAgent
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning import distances
from overcooked_pz.scenarios import oracle
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import (
    DROP_ITEM,
    PICKUP_DISH,
    PICKUP_ITEM,
    PICKUP_ONION,
    PICKUP_TOMATO,
    Subtask,
    greedy_choices,
    greedy_plan,
    interact_cost,
)


@dataclass(frozen=True)
class Detour:
    """The robot giving way: walk to ``cell``, wait there, then go on; started at ``tick``."""

    cell: Pos
    tick: int
    arrived: int | None = None


@dataclass(frozen=True)
class Override:
    """A subtask that replaces an agent's greedy choice until done or ``until``."""

    subtask: Subtask
    until: int


@dataclass(frozen=True)
class Handoff:
    """An item passed over a counter when nobody can give way: ``giver`` (``robot``/``human``)
    puts ``item`` on ``counter``, then the other takes it (``stage`` ``giving`` -> ``taking``)."""

    counter: Pos
    giver: str
    item: str
    tick: int
    stage: str = "giving"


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


class HandoffFallback(GreedyAgent):
    """The hand-off and make-way steps of :class:`monta.agent.MonTA` (see the module docstring).

    MonTA provides the goals (:meth:`robot_goal`, :meth:`human_goal`), the human's index and the
    end of an adaptation (:meth:`_finish_adaptation`); the attributes below are MonTA's state.
    """

    patience: int
    adapt_timeout: int
    _handoff: Handoff | None
    _detour: Detour | None
    _robot_override: Override | None
    _human_override: Override | None
    _blocked_ticks: int
    _adapter_thought: Any
    _adapting_since: int | None

    # The hooks MonTA implements (abstract: the mixin is never an agent on its own).
    @property
    @abstractmethod
    def human(self) -> int:
        """The partner's player index."""

    @abstractmethod
    def robot_goal(self, state: OvercookedState) -> Subtask | None:
        """The robot's current goal."""

    @abstractmethod
    def human_goal(self, state: OvercookedState) -> Subtask | None:
        """The partner's inferred goal."""

    @abstractmethod
    def _finish_adaptation(self, tick: int) -> None:
        """End the adaptation under way at ``tick``."""

    def choose_subtask(self, state: OvercookedState) -> Subtask | None:
        """The greedy choice, never taking back an item the robot just handed over."""
        assert self.layout is not None
        h = self._handoff
        if h is None or h.giver != "robot" or h.stage != "taking":
            return super().choose_subtask(state)
        options = [o for o in greedy_choices(self.layout, state, self.index, self.old_dynamics, self.handoffs)]
        options = [o for o in options if o[0].target != h.counter]
        return min(options, key=lambda o: (o[1], o[0].sort_key))[0] if options else None

    def _is_blocked(self, state: OvercookedState) -> bool:
        """The robot's goal is reachable, but not around the partner."""
        assert self.layout is not None
        goal = self.robot_goal(state)
        if goal is None:
            return False
        if greedy_plan(self.layout, state, self.index, goal, avoid_partner=True) is not None:
            return False
        return greedy_plan(self.layout, state, self.index, goal) is not None

    def _make_way(self, state: OvercookedState) -> bool:
        """An idle robot standing on the human's way steps off it ("I will adapt to location ...")."""
        assert self.layout is not None
        goal = self.human_goal(state)
        if self._detour is not None or self.robot_goal(state) is not None or goal is None:
            return False
        plan = greedy_plan(self.layout, state, self.human, goal)
        me = state.players[self.index].position
        if plan is None or me not in plan.cells:
            return False
        cell = give_way_cell(self.layout, state, self.index, frozenset(plan.cells))
        if cell is None:
            return False
        self._detour = Detour(cell, state.timestep)
        self.send(
            oracle.path_instruction("robot", cell),
            kind="notice",
            timestep=state.timestep,
            **oracle.path_intent("robot", cell),
        )
        self.stats.count("make_way")
        return True

    def _handoff_step(self, state: OvercookedState) -> None:
        if self._make_way(state):
            return
        self._blocked_ticks = self._blocked_ticks + 1 if self._is_blocked(state) else 0
        if self._handoff is not None:
            self._advance_handoff(state)
            return
        busy = self._adapter_thought is not None or self._adapting_since is not None or self._detour is not None
        if busy or self._blocked_ticks < self.patience:
            return
        if self._start_handoff(state):
            self.stats.count("handoffs")
            self.stats.count("adaptations")
            self._adapting_since = state.timestep
            self._blocked_ticks = 0

    def _start_handoff(self, state: OvercookedState) -> bool:
        assert self.layout is not None
        t, until = state.timestep, state.timestep + self.adapt_timeout
        robot, human = state.players[self.index], state.players[self.human]
        if self.human_goal(state) is None and self._ask_give_way(state):
            return True
        if robot.held is not None:
            cell = handoff_counter(self.layout, state, self.index, self.human)
            if cell is None:
                return False
            drop = Subtask(DROP_ITEM, cell)
            self._robot_override = Override(drop, until)
            self._handoff = Handoff(cell, "robot", robot.held.name, t)
            self.send(
                oracle.subtask_instruction("robot", drop, robot.held),
                kind="notice",
                timestep=t,
                **oracle.subtask_intent("robot", drop),
            )
            return True
        if human.held is not None:
            cell = handoff_counter(self.layout, state, self.human, self.index)
            if cell is None:
                return False
            drop = Subtask(DROP_ITEM, cell)
            self._handoff = Handoff(cell, "human", human.held.name, t)
            self._human_override = Override(drop, until)
            self.send(
                oracle.subtask_instruction("human", drop, human.held),
                kind="instruction",
                timestep=t,
                **partner_intent(drop, human.held.name),
            )
            return True
        return self._ask_give_way(state)

    def _ask_give_way(self, state: OvercookedState) -> bool:
        """Ask the human to step off the robot's path ("Could you adapt to location [x, y]?")."""
        assert self.layout is not None
        goal = self.robot_goal(state)
        plan = None if goal is None else greedy_plan(self.layout, state, self.index, goal)
        cell = None if plan is None else give_way_cell(self.layout, state, self.human, frozenset(plan.cells))
        if cell is None:
            return False
        t = state.timestep
        self.send(
            oracle.path_instruction("human", cell), kind="instruction", timestep=t, **oracle.path_intent("human", cell)
        )
        return True

    def _advance_handoff(self, state: OvercookedState) -> None:
        """Giving -> taking -> done (or abandoned after ``adapt_timeout``)."""
        h = self._handoff
        assert h is not None and self.layout is not None
        t, until = state.timestep, state.timestep + self.adapt_timeout
        placed = h.counter in state.objects
        if t - h.tick > 2 * self.adapt_timeout:
            self._handoff = None
            self._finish_adaptation(t)
            return
        if h.stage == "giving" and placed:
            self._handoff = Handoff(h.counter, h.giver, h.item, t, "taking")
            take = Subtask(PICKUP_ITEM, h.counter)
            if h.giver == "robot" and state.players[self.human].held is not None:
                self._robot_override = None  # the human's hands are full: the drop only clears the way
                return
            if h.giver == "robot":
                self._robot_override = None
                self._human_override = Override(take, until)
                self.send(
                    oracle.subtask_instruction("human", take, None).replace("the item", f"the {h.item}"),
                    kind="instruction",
                    timestep=t,
                    **partner_intent(take, None),
                )
            else:
                self._robot_override = Override(take, until)
            return
        if h.stage == "giving" and self._robot_override is None and h.giver == "robot":
            self._handoff = None  # the drop was abandoned
            self._finish_adaptation(t)
            return
        if h.stage == "taking" and not placed:
            self._handoff = None
            self._finish_adaptation(t)
