"""The paper's decision: monitor, then adapt (``decide: adapters``).

Each tick the monitor (:class:`~monta.monitoring.Monitor`) is asked about the tick's situation.
Only when it says "adapt" is the matching slow adapter asked, also through the clock; while it
thinks the robot keeps executing its plan. Its proposal is then carried out:

* a new robot subtask: executed greedily until done (a notice "I will ..." is sent);
* a new human subtask: an instruction ("Please drop the onion onto the counter at (x, y)") with
  the intent :class:`~baselines.instructable.InstructableGreedy` follows;
* the robot gives way: it walks to the temporary cell, waits until the monitor, shown its
  committed route from there, sees no collision (or ``max_wait`` ticks), then resumes;
* the human gives way: "Could you adapt to location [x, y]?" with ``{"action": "adapt_to"}``.

An adaptation is over when the monitor says no adaptation is needed (or ``adapt_timeout``
passes); ``cooldown`` ticks later the next one may start.
"""

from __future__ import annotations

from typing import Any

from monta.fallback import partner_intent
from monta.goals import Goals
from monta.memory import Detour, Memory, Override, Seat
from monta.monitoring import Monitor
from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import MonitorDecision, PathProposal, SubtaskProposal
from overcooked_pz.planning import plan_to_cell
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import subtask_done, valid_subtasks


class AdapterDecider:
    """``adapters``: ``{"subtask_adapter": module, "path_adapter": module}`` (None disables one)."""

    def __init__(
        self,
        monitor: Monitor,
        adapters: dict[str, Any],
        goals: Goals,
        memory: Memory,
        *,
        cooldown: int,
        max_wait: int,
        adapt_timeout: int,
    ) -> None:
        self.monitor = monitor
        self.adapters = adapters
        self.goals = goals
        self.memory = memory
        self.cooldown = cooldown
        self.max_wait = max_wait
        self.adapt_timeout = adapt_timeout
        self.seat: Seat | None = None
        self.decision: MonitorDecision | None = None
        self._thought: Any = None
        self._role: str | None = None
        self._prev: OvercookedState | None = None

    def reset(self, seat: Seat) -> None:
        self.seat, self.decision, self._thought, self._role, self._prev = seat, None, None, None, None

    def step(self, state: OvercookedState) -> None:
        """Expire what is over, hear the monitor (a verdict asked on an earlier tick, then this
        tick's, which lands at once under the paused clock) and carry out a landed proposal."""
        self._track_progress(state)
        self._end_stale(state)
        situation = self.goals.situation(state)
        self._hear(state, self.monitor.collect(state), situation)
        if situation is not None and self.monitor.idle and self.monitor.due(state):
            self.monitor.ask(state, situation)
            self._hear(state, self.monitor.collect(state), situation)
        self._collect_adapter(state)

    # -------------------------------------------------------------- progress and timeouts

    def _track_progress(self, state: OvercookedState) -> None:
        seat, memory = self.seat, self.memory
        assert seat is not None
        prev, self._prev = self._prev, state
        if prev is None:
            return
        for attr, agent in (("robot_override", seat.index), ("human_override", seat.human)):
            override: Override | None = getattr(memory, attr)
            if override is not None and subtask_done(seat.layout, prev, state, agent, override.subtask):
                setattr(memory, attr, None)
                seat.stats.count("adapted_subtasks_done")

    def _end_stale(self, state: OvercookedState) -> None:
        """Drop overrides that expired or stopped being valid, and adaptations that timed out."""
        seat, memory = self.seat, self.memory
        assert seat is not None
        t = state.timestep
        for attr, agent in (("robot_override", seat.index), ("human_override", seat.human)):
            override: Override | None = getattr(memory, attr)
            if override is None:
                continue
            if t > override.until or override.subtask not in valid_subtasks(seat.layout, state, agent):
                setattr(memory, attr, None)
        detour = memory.detour
        if detour is not None and detour.arrived is not None and t - detour.arrived > self.max_wait:
            memory.detour = None
        if memory.detour is not None and t - memory.detour.tick > self.adapt_timeout:
            memory.detour = None
        if memory.adapting_since is not None and t - memory.adapting_since > self.adapt_timeout:
            memory.finish_adaptation(t, self.cooldown)

    # -------------------------------------------------------------- monitor

    def _hear(self, state: OvercookedState, decision: MonitorDecision | None, situation: Situation | None) -> None:
        if decision is None:
            return
        memory = self.memory
        assert self.seat is not None
        if decision.failure:
            self.seat.fail("monitor", state, decision.raw_text, decision.failure)
        self.decision = decision
        if not decision.adapt:
            if memory.detour is not None and memory.detour.arrived is not None:
                memory.detour = None  # the way is clear: resume
            if memory.adapting_since is not None and memory.detour is None:
                memory.finish_adaptation(state.timestep, self.cooldown)
            return
        if memory.busy or situation is None or state.timestep < memory.next_adapt:
            return
        role = "subtask_adapter" if decision.kind == "subtask" else "path_adapter"
        adapter = self.adapters.get(role)
        if adapter is None:
            return
        self._role = role
        self._thought = self.seat.think(role, adapter.propose, situation)
        memory.adapter_busy = True

    # -------------------------------------------------------------- adapters

    def _collect_adapter(self, state: OvercookedState) -> None:
        thought, role, memory, seat = self._thought, self._role, self.memory, self.seat
        if thought is None or role is None or not thought.ready:
            return
        assert seat is not None
        self._thought = self._role = None
        memory.adapter_busy = False
        proposal = seat.result(thought, role, state)
        if proposal is None:
            return
        if getattr(proposal, "failure", None):
            seat.fail(role, state, proposal.raw_text, proposal.failure)
            memory.next_adapt = state.timestep + self.cooldown
            return
        applied = (
            self._apply_subtask(state, proposal)
            if isinstance(proposal, SubtaskProposal)
            else self._apply_path(state, proposal)
        )
        if applied:
            seat.stats.count("adaptations")
            seat.stats.count("subtask_adaptations" if role == "subtask_adapter" else "path_adaptations")
            memory.adapting_since = state.timestep
        else:
            memory.next_adapt = state.timestep + self.cooldown

    def _apply_subtask(self, state: OvercookedState, proposal: SubtaskProposal) -> bool:
        """Carry out a subtask proposal if it still fits the (possibly newer) state."""
        seat, memory = self.seat, self.memory
        assert seat is not None
        until = state.timestep + self.adapt_timeout
        human = proposal.human_subtask
        if human is not None:
            if human not in valid_subtasks(seat.layout, state, seat.human):
                seat.stats.count("stale_proposals")
                return False
            held = state.players[seat.human].held
            seat.send(
                proposal.instruction,
                kind="instruction",
                timestep=state.timestep,
                **partner_intent(human, None if held is None else held.name),
            )
            memory.human_override = Override(human, until)
            return True
        robot = proposal.robot_subtask
        if robot is None or robot not in valid_subtasks(seat.layout, state, seat.index):
            seat.stats.count("stale_proposals")
            return False
        memory.robot_override = Override(robot, until)
        seat.send(proposal.instruction, kind="notice", timestep=state.timestep, **dict(proposal.intent))
        return True

    def _apply_path(self, state: OvercookedState, proposal: PathProposal) -> bool:
        seat = self.seat
        assert seat is not None
        cell = proposal.temp_cell
        if proposal.adapting_agent is None or cell is None or cell not in seat.layout.floor:
            return False
        intent = dict(proposal.intent) or {"action": "adapt_to", "cell": list(cell)}
        intent.setdefault("action", "adapt_to")
        if proposal.adapting_agent == "human":
            seat.send(proposal.instruction, kind="instruction", timestep=state.timestep, **intent)
            return True
        me = state.players[seat.index]
        if plan_to_cell(seat.layout, me.position, me.orientation, cell) is None:
            return False
        self.memory.detour = Detour(cell, state.timestep)
        seat.send(proposal.instruction, kind="notice", timestep=state.timestep, **intent)
        return True


__all__ = ["AdapterDecider"]
