"""The candidate loop shared by ``decide: simulate`` and ``decide: learned``.

Every ``decide_every`` ticks, when there is trouble (the first tick, an adaptation under way, the
monitor's "adapt", a live situation of :func:`~overcooked_pz.adaptation.labels.live.live_situations`, an
idle agent), a decision is asked through the clock: :class:`~monta.decide.simulate.SimulateDecider`
simulates every candidate of :func:`~overcooked_pz.adaptation.candidates.candidates`,
:class:`~monta.decide.learned.LearnedDecider` scores them. The best is played by the same
:class:`~overcooked_pz.adaptation.candidates.CandidateController` the simulation used (through
:class:`~monta.execute.Executor`); a human candidate is sent as an instruction the instructable
partner follows (a wait is renewed before it runs out).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any

from monta.memory import Memory, Seat, watch_listener
from overcooked_pz.adaptation.candidates import Candidate, CandidateController, CounterfactualConfig
from overcooked_pz.adaptation.labels.live import live_situations
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import greedy_subtask

NEVER = -(10**9)


class CandidateDecider(ABC):
    """The loop (see the module docstring); subclasses say how a decision is asked."""

    watches_listener = False
    """Whether a request to wait is watched for a partner that does not listen (the learned
    chooser's; the simulation knows its partner model)."""

    def __init__(self, config: CounterfactualConfig, memory: Memory, decide_every: int) -> None:
        self.config = config
        self.memory = memory
        self.decide_every = decide_every
        self.seat: Seat | None = None
        self.alarm = False
        self._thought: Any = None
        self._last = NEVER

    def reset(self, seat: Seat) -> None:
        self.seat, self.alarm, self._thought, self._last = seat, False, None, NEVER

    @property
    @abstractmethod
    def module(self) -> str:
        """The name its decisions are timed under."""

    @abstractmethod
    def ask(self, state: OvercookedState) -> Any:
        """Start a decision through the clock (a thought whose value has ``best``)."""

    def step(self, state: OvercookedState) -> None:
        """Every ``decide_every`` ticks, when there is trouble, ask for a decision; play its best
        candidate when it lands."""
        memory, seat = self.memory, self.seat
        assert seat is not None
        if memory.pending is not None and state.timestep - memory.pending.timestep > self.config.horizon:
            memory.pending = None
        memory.track_stall(state)
        watch_listener(memory, seat, state)
        due = state.timestep - self._last >= self.decide_every
        if self._thought is None and due and self._in_trouble(state):
            self._last = state.timestep
            self._thought = self.ask(state)
        thought = self._thought
        if thought is None or not thought.ready:
            return
        self._thought = None
        label = seat.result(thought, self.module, state)
        if label is not None:
            seat.stats.count("counterfactual_decisions")
            self.landed(state, label)

    def landed(self, state: OvercookedState, label: Any) -> None:
        """A decision arrived (anything with ``best``): play its best candidate."""
        self.adopt(state, label.best)

    def _in_trouble(self, state: OvercookedState) -> bool:
        """Whether a decision is worth its cost: the first tick, an adaptation under way, the
        monitor's alarm, a live situation (the stall counted from the last change of the task
        state) or an idle agent."""
        seat = self.seat
        assert seat is not None
        if self._last < 0 or self.memory.incumbent() is not None or self.alarm:
            return True
        goals = [greedy_subtask(seat.layout, state, i, seat.old_dynamics) for i in range(2)]
        return None in goals or bool(live_situations(seat.layout, state, seat.index, tuple(goals), self.memory.stalled))

    def adopt(self, state: OvercookedState, best: Candidate) -> None:
        """Play ``best`` from now: a robot candidate through its controller, a human one by an
        instruction (a wait is renewed before it runs out)."""
        memory, seat = self.memory, self.seat
        assert seat is not None
        current = None if memory.plan is None or memory.plan.done else memory.plan.candidate
        if best.adapting != "robot":
            memory.plan = None
        if best.adapting is None or best == current:
            return
        t = state.timestep
        if best.adapting == "human":
            pending = memory.pending
            fresh = pending is not None and pending.intent == dict(best.intent)
            if fresh and t - pending.timestep < self.config.horizon - self.decide_every:
                return
            memory.pending = seat.send(best.instruction, kind="instruction", timestep=t, **dict(best.intent))
            memory.pending_candidate = best
            if self.watches_listener and best.kind == "human_wait" and memory.listens:
                memory.wait_watch = (t, None)
        else:
            memory.plan = CandidateController(best, t)
            seat.send(best.instruction, kind="notice", timestep=t, **dict(best.intent))
        seat.stats.count("adaptations")
        seat.stats.count("subtask_adaptations" if best.kind == "robot_subtask" else "path_adaptations")


__all__ = ["CandidateDecider"]
