"""MonTA's executor: carries out what was decided, with the greedy agent's motion.

Each tick it plays, in this order, the first commitment of :class:`~monta.memory.Memory` that
applies: an adopted candidate (its :class:`~overcooked_pz.adaptation.candidates.CandidateController`),
a detour (walk to the temporary cell, wait there), an adapted robot subtask, else the greedy
subtask (never taking back an item the robot just handed over). The greedy agent's unsticking and
noise apply to all of them, as for :class:`~baselines.greedy.GreedyAgent`.
"""

from __future__ import annotations

from typing import Any

from baselines.greedy import GreedyAgent
from monta.memory import Detour, Memory
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import Subtask, choice_order, greedy_choices


class Executor(GreedyAgent):
    """The greedy body of MonTA (keywords: :class:`~baselines.greedy.GreedyAgent`'s)."""

    name = "monta-executor"

    def __init__(self, memory: Memory, **greedy: Any) -> None:
        super().__init__(**greedy)
        self.memory = memory

    def choose_subtask(self, state: OvercookedState) -> Subtask | None:
        """The greedy choice, never taking back an item the robot just handed over."""
        assert self.layout is not None
        h = self.memory.handoff
        if h is None or h.giver != "robot" or h.stage != "taking":
            return super().choose_subtask(state)
        options = [o for o in greedy_choices(self.layout, state, self.index, self.old_dynamics, self.handoffs)]
        options = [o for o in options if o[0].target != h.counter]
        return min(options, key=choice_order)[0] if options else None

    def robot_goal(self, state: OvercookedState) -> Subtask | None:
        """The robot's own goal: an adapted subtask while it lasts, else the greedy choice."""
        if self.memory.robot_override is not None:
            return self.memory.robot_override.subtask
        return self.choose_subtask(state)

    def _act(self, state: OvercookedState) -> int:
        memory = self.memory
        if memory.plan is not None:
            assert self.layout is not None
            action = memory.plan.action(self.layout, state, self.index)
            if action is not None:
                return action
        detour = memory.detour
        if detour is not None:
            me = state.players[self.index].position
            if me != detour.cell:
                return self.action_to_cell(state, detour.cell)
            if detour.arrived is None:
                memory.detour = Detour(detour.cell, detour.tick, state.timestep)
            self.stats.count("wait_steps")
            return ACTION_STAY
        if memory.robot_override is not None:
            self.subtask = memory.robot_override.subtask
            assert self.subtask.target is not None
            return self.action_towards(state, self.subtask.target)
        return super()._act(state)


__all__ = ["Executor"]
