"""What one MonTA remembers within an episode, shared by its parts: the seat it plays, the
commitments under way (an adapted subtask, a detour, a hand-off, an adopted candidate, a pending
request to the human) and how the game is going (the stall counter, whether the partner listens).

The parts (:mod:`monta.decide`, :mod:`monta.strategy`, :mod:`monta.fallback`,
:mod:`monta.execute`) read and write it; none of them holds another part. :class:`Seat` also
asks a module through the game clock (:meth:`Seat.think`), so every part's latency is recorded
under its own module name.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from baselines.joint import task_signature
from overcooked_pz.adaptation.candidates import Candidate, CandidateController
from overcooked_pz.clock import PausedClock
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Message
from overcooked_pz.state import OvercookedState
from overcooked_pz.stats import PolicyStats
from overcooked_pz.tasks import Subtask

LISTEN_TICKS = 4
"""Ticks after a request to wait in which a partner that moves shows it does not listen."""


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


class Seat:
    """The episode's fixed facts (layout, player index, stats, the partner's index) and the two
    ways a part acts on the world: :meth:`think` (through the clock) and :meth:`send`."""

    def __init__(
        self, layout: Layout, index: int, stats: PolicyStats, send: Callable[..., Message], old_dynamics: bool
    ) -> None:
        self.layout = layout
        self.index = index
        self.human = 1 - index
        self.stats = stats
        self.send = send
        self.old_dynamics = old_dynamics
        self.clock: Any = None

    def think(self, module: str, fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        """Ask ``fn`` as ``module`` through this tick's clock (a paused one when none was given:
        simulated games play MonTA without a clock)."""
        if self.clock is None or not hasattr(self.clock, "think"):
            self.clock = PausedClock(self.stats)
        return self.clock.think(module, fn, *args, **kwargs)

    def result(self, thought: Any, module: str, state: OvercookedState) -> Any:
        """A landed thought's value, or None (a module that raised counts as a failure)."""
        try:
            return thought.result()
        except Exception as exc:  # a module must never end the episode
            self.fail(module, state, "", f"{type(exc).__name__}: {exc}")
            return None

    def fail(self, module: str, state: OvercookedState, raw: str, reason: str) -> None:
        self.stats.count("failures")
        self.stats.failures.append({"module": module, "tick": state.timestep, "raw_text": raw[:500], "failure": reason})


class Memory:
    """The commitments under way and how the game goes (see the module docstring); one per episode."""

    def __init__(self) -> None:
        self.clear()

    def clear(self) -> None:
        """Forget everything (a new episode)."""
        # the paper's adaptations (monitor and adapters) and the hand-off fallback
        self.robot_override: Override | None = None
        self.human_override: Override | None = None
        self.detour: Detour | None = None
        self.handoff: Handoff | None = None
        self.adapting_since: int | None = None
        self.next_adapt = 0
        self.adapter_busy = False
        # an adopted candidate (simulated or learned decisions) and a request the human follows
        self.plan: CandidateController | None = None
        self.pending: Message | None = None
        self.pending_candidate: Candidate | None = None
        # how the game goes
        self.listens = True
        self.heard_wait = False
        """Whether the partner has shown it listens (stood still through a request to wait)."""
        self.wait_watch: tuple[int, Any] | None = None
        self._signature: Any = None
        self._progress_tick = 0
        self._timestep = 0

    def finish_adaptation(self, tick: int, cooldown: int) -> None:
        """The adaptation under way is over; the next may start ``cooldown`` ticks later."""
        self.adapting_since = None
        self.next_adapt = tick + cooldown

    @property
    def busy(self) -> bool:
        """An adapter is thinking or an adaptation (or a detour) is under way."""
        return self.adapter_busy or self.adapting_since is not None or self.detour is not None

    def drop_plan(self) -> None:
        """Forget the adopted candidate and the pending request (a whole-game strategy takes over)."""
        self.plan, self.pending, self.pending_candidate = None, None, None

    def incumbent(self) -> Candidate | None:
        """The adaptation under way (the robot's plan, else the human's pending request)."""
        if self.plan is not None and not self.plan.done:
            return self.plan.candidate
        return self.pending_candidate if self.pending is not None else None

    @property
    def shown_listening(self) -> bool:
        """Whether the partner listens as far as the game has shown: never before it has stood
        still through a request to wait (the first-tick strategy assumes no listener)."""
        return self.listens and self.heard_wait

    @property
    def stalled(self) -> int:
        """Ticks since the task state last changed (:func:`~baselines.joint.task_signature`)."""
        return self._timestep - self._progress_tick

    def track_stall(self, state: OvercookedState) -> None:
        self._timestep = state.timestep
        signature = task_signature(state)
        if signature != self._signature:
            self._signature, self._progress_tick = signature, state.timestep


def watch_listener(memory: Memory, seat: Seat, state: OvercookedState) -> None:
    """Whether the partner follows a request to wait: it must not move in the
    :data:`LISTEN_TICKS` ticks after it heard one; once it does, the robot stops asking."""
    watch = memory.wait_watch
    if watch is None:
        return
    tick, cell = watch
    here = state.players[seat.human].position
    if cell is None:
        memory.wait_watch = (tick, here)
    elif here != cell:
        memory.listens, memory.wait_watch = False, None
        seat.stats.count("partner_ignored_wait")
    elif state.timestep - tick > LISTEN_TICKS:
        memory.wait_watch, memory.heard_wait = None, True


__all__ = ["LISTEN_TICKS", "Detour", "Handoff", "Memory", "Override", "Seat", "watch_listener"]
