"""What MonTA's modules see: both agents' goals and the robot's committed route, as a
:class:`~overcooked_pz.adaptation.frame.Situation`.

The robot's goal is its executor's (an adapted subtask, else the greedy choice); the human's is
what a greedy partner would do next or, for a partner that follows instructions
(``partner: instructable``), the subtask it was last asked to do while the request is fresh.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from monta.execute import Executor
from monta.memory import Memory
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.labels.live import standin_goal
from overcooked_pz.constants import Pos
from overcooked_pz.planning import plan_to_cell
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import Subtask, greedy_plan, greedy_subtask


class Goals:
    """Both agents' goals for one MonTA (``listens``: the partner follows instructions)."""

    def __init__(self, executor: Executor, memory: Memory, listens: bool) -> None:
        self.executor = executor
        self.memory = memory
        self.listens = listens

    def robot(self, state: OvercookedState) -> Subtask | None:
        return self.executor.robot_goal(state)

    def human(self, state: OvercookedState) -> Subtask | None:
        """The human's inferred goal (see the module docstring)."""
        layout = self.executor.layout
        assert layout is not None
        if self.listens and self.memory.human_override is not None:
            return self.memory.human_override.subtask
        return greedy_subtask(layout, state, 1 - self.executor.index)

    def situation(self, state: OvercookedState) -> Situation | None:
        """What the modules see now. An agent without a goal (idle, waiting, holding something
        useless) is judged by its stand-in goal (:func:`~overcooked_pz.adaptation.labels.live.standin_goal`),
        so the monitor is asked every tick; None only when an agent can do nothing at all."""
        layout, index = self.executor.layout, self.executor.index
        assert layout is not None
        mine = self.robot(state) or standin_goal(layout, state, index)
        theirs = self.human(state) or standin_goal(layout, state, 1 - index)
        if mine is None or theirs is None:
            return None
        goals = (mine, theirs) if index == 0 else (theirs, mine)
        return Situation(layout, state, goals, index, self._routes(state, mine))

    def _routes(self, state: OvercookedState, goal: Subtask) -> dict[int, tuple[Pos, ...]] | None:
        """The robot's committed route while it gives way: to the temporary cell (or there), then on."""
        layout, index, detour = self.executor.layout, self.executor.index, self.memory.detour
        assert layout is not None
        if detour is None:
            return None
        me = state.players[index]
        first = plan_to_cell(layout, me.position, me.orientation, detour.cell)
        if first is None:
            return None
        plan = greedy_plan(layout, state.with_players(_moved(state, index, detour.cell)), index, goal)
        if plan is None:
            return None
        return {index: first.cells + plan.cells[1:]}


def _moved(state: OvercookedState, agent: int, cell: Pos) -> tuple[Any, ...]:
    """The players with ``agent`` standing on ``cell`` (its route from there is planned)."""
    return tuple(replace(p, position=cell) if i == agent else p for i, p in enumerate(state.players))


__all__ = ["Goals"]
