"""The mode switch: MonTA's live adaptation between working and parking, learned and gated.

Every ``every`` ticks, once a whole window of the partner's play is seen, the **monitor** reads the partner's last ticks (how it
moves, stands, handles items, whether the robot stands on its route: the online inference of the
partner's type, :func:`~monta.features.modes.mode_features`), and the **mode model** (the
adapter, :class:`~monta.training.modes.ModeModel`) predicts the points the other mode would win
over the one played for the rest of the game. The robot switches only when that gain passes the
model's gate (``margin``, picked on the training run's val kitchens, where its switches won the
most points; a model whose switches won nothing there has no margin and never switches: an
adapter that loses points is gated off), not within ``cooldown`` ticks of its last switch, and at
most ``max_switches`` times a game (switching back and forth cost 180 points in one val game:
the first switch carries what the partner showed, later ones mostly the noise of the model).
Both are asked through the clock (modules ``monitor`` and ``mode_model``), so under a real-time
clock the switch lands later, while the robot keeps playing its mode.

With a **check** (:mod:`monta.mode_check`, ``switch_check: agree`` or ``simulate``) a third module,
``mode_check``, infers the partner's type from a small library and plays both modes forward
against it; the switch then acts only on what the simulated game says (``agree``: the model
proposes, the simulation must confirm; ``simulate``: the simulation decides at every due tick).
With ``check_modes: [work, park, solo]`` the check plays a third mode, ``solo`` (greedy play
planned as if the partner held nothing), and the switch goes to whichever mode won.

**Event-triggered checks** (``trigger_idle: k``, the MonTA idea: the fast monitor that runs every
tick decides when the slow part runs): besides the periodic schedule, the check runs at once when
the partner has stood still (same cell, facing and held item) for ``k`` ticks, and that check reads
the partner over those ``k`` ticks only, not the whole window: a partner that stops mid-game is read
as the idle member at once instead of after the window has filled with idle ticks, while the greedy
script's own waits (at most 12-17 ticks beside a working or parked robot on the dev kitchens) stay
below ``k = 20``. ``check_alone: true`` (with ``switch_check: simulate``, where the monitor's read
and the mode model's prediction decide nothing): a due check is played at once, without asking the
monitor and the model first, so under a real-time clock the switch lands two thoughts earlier.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

from baselines.greedy import StillCounter
from monta.features.modes import PLAYED, WINDOW, Kitchen, mode_features
from monta.memory import Seat
from monta.mode_check import CheckConfig, Verdict, check_modes, mode_of
from monta.partner_inference import ForwardPartners, PartnerTracker, available
from monta.training.modes import ModeModel
from overcooked_pz.constants import Pos
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState

NEVER = -(10**9)


class StrategyPlay(Protocol):
    """What the switch changes: the strategy part's strategy in play (:class:`monta.strategy.play.StrategyPlay`)."""

    chosen: str | None

    @property
    def parked_on(self) -> Pos | None: ...

    def switch(self, strategy: str, state: OvercookedState) -> None: ...


class ModeSwitch:
    """The part (see the module docstring)."""

    def __init__(
        self,
        model: ModeModel,
        every: int = 20,
        cooldown: int = 40,
        max_switches: int = 1,
        check: CheckConfig | None = None,
        work: Callable[[], Policy] | None = None,
        start: int = WINDOW,
        trigger_idle: int = 0,
        check_alone: bool = False,
    ) -> None:
        self.model = model
        self.every = every
        self.cooldown = cooldown
        self.max_switches = max_switches
        self.check = check
        self.work = work
        self.start = start
        self.trigger_idle = trigger_idle
        self.check_alone = check_alone
        self.seat: Seat | None = None
        self.seed = 0
        self._recent: deque[OvercookedState] = deque(maxlen=WINDOW + 1)
        self._states: list[OvercookedState] = []
        self._tracker: PartnerTracker | None = None
        self._forward: ForwardPartners | None = None
        self._kitchen: Kitchen | None = None
        self._thought: Any = None
        self._module = "monitor"
        self._last: int | None = None
        self._last_switch = NEVER
        self._switches = 0
        self._still = StillCounter()
        self._triggered = False

    def reset(self, seat: Seat, seed: int = 0) -> None:
        self.seat, self._kitchen, self._thought, self._module = seat, Kitchen.of(seat.layout), None, "monitor"
        self.seed = seed
        self._recent.clear()
        self._states = []
        self._last_switch, self._switches = NEVER, 0
        self._still, self._triggered = StillCounter(), False
        if self.check is not None:
            names = available(self.check.library, seat.layout, seat.old_dynamics)
            self._tracker = PartnerTracker(seat.layout, seat.human, names, self.check.window, seed, seat.old_dynamics)
            self._forward = ForwardPartners(seat.layout, seat.human, seat.old_dynamics)

    @property
    def partners(self) -> tuple[PartnerTracker | None, ForwardPartners | None]:
        """The check's partner tracker and forward replicas (None without a check), which the
        subtask check (:mod:`monta.subtask_check`) shares: one inference a tick, one set of replicas."""
        return self._tracker, self._forward

    @property
    def gated_off(self) -> bool:
        """Whether the switch never acts: the model's switches lost points on its val kitchens and
        no simulation decides in its place."""
        simulates = self.check is not None and self.check.rule == "simulate"
        return self.model.margin is None and not simulates

    def step(self, state: OvercookedState, play: StrategyPlay) -> None:
        """Remember the state; on a due tick ask the monitor, then the model; switch when both land
        and the predicted gain passes the gate."""
        seat = self.seat
        assert seat is not None
        self._watch(state)
        self._recent.append(state)
        if self.check is not None:
            self._states.append(state)
        if self.gated_off or play.chosen not in PLAYED.values() or self._switches >= self.max_switches:
            return
        t = state.timestep
        periodic = (t - self.start) % self.every == 0
        due = t >= self.start and (periodic or self._triggered) and t - self._last_switch >= self.cooldown
        if self._thought is None and due:
            self._last = self.trigger_idle if self._triggered else None
            if self._triggered:
                seat.stats.count("mode_check_triggers")
            self._triggered = False
            if self.check_alone and self.check is not None and self.check.rule == "simulate":
                self._module = "mode_check"
                self._thought = seat.think("mode_check", self._simulate, tuple(self._states), play.chosen,
                                           play.parked_on, self._last)
            else:
                self._module = "monitor"
                self._thought = seat.think("monitor", self._observe, tuple(self._recent))
        while self._thought is not None and self._thought.ready:
            thought, self._thought = self._thought, None
            value = seat.result(thought, self._module, state)
            if value is None:
                return
            if self._module == "monitor":  # the partner read: ask the model what the other mode wins
                self._module = "mode_model"
                self._thought = seat.think("mode_model", self._gain, value, play.chosen)
            elif self._module == "mode_model" and self._checks(float(value)):  # play both modes forward
                self._module = "mode_check"
                self._thought = seat.think("mode_check", self._simulate, tuple(self._states), play.chosen,
                                           play.parked_on, self._last)
            elif self._module == "mode_check":
                self._verdict(state, play, value)
            else:
                self._decide(state, play, float(value))

    def _watch(self, state: OvercookedState) -> None:
        """The fast monitor's tick: how long the partner has stood still (cell, facing, held item);
        at ``trigger_idle`` ticks a check is due at once (once a stretch; the partner moving re-arms it)."""
        if not self.trigger_idle or self.check is None or self.seat is None:
            return
        ticks = self._still.update(state, (self.seat.human,))
        if ticks == 0:
            self._triggered = False
        elif ticks == self.trigger_idle:
            self._triggered = True

    def _observe(self, recent: tuple[OvercookedState, ...]) -> np.ndarray:
        assert self.seat is not None and self._kitchen is not None
        return mode_features(self.seat.layout, self._kitchen, recent, self.seat.index, self.seat.old_dynamics)

    def _gain(self, features: np.ndarray, playing: str) -> float:
        """Predicted points the other mode wins over ``playing`` for the rest of the game."""
        park_gain = float(self.model.predict(features)[0])
        return park_gain if playing == PLAYED["work"] else -park_gain

    def _checks(self, gain: float) -> bool:
        """Whether the forward games are played: under ``agree`` only for a proposal (the model's
        gain passes its gate), under ``simulate`` at every due tick."""
        if self.check is None:
            return False
        if self.check.rule == "simulate":
            return True
        return self.model.margin is not None and gain > self.model.margin

    def _simulate(
        self, states: tuple[OvercookedState, ...], playing: str, parked_on: Pos | None, last: int | None = None
    ) -> Verdict:
        seat = self.seat
        assert seat is not None and self.check is not None and self.work is not None and self._tracker is not None
        mode = mode_of(playing)
        assert mode is not None
        return check_modes(seat.layout, states, seat.index, mode, self.check, self._tracker, self.work, self.seed,
                           seat.old_dynamics, parked_on, self._forward, last)

    def _verdict(self, state: OvercookedState, play: StrategyPlay, verdict: Verdict) -> None:
        """Switch when the forward games' gain passes the check's margin (counted either way)."""
        seat = self.seat
        assert seat is not None and self.check is not None
        seat.stats.count("mode_checks")
        seat.stats.count(f"partner_inferred_{verdict.inference.partner}")
        if verdict.gain <= self.check.margin:
            seat.stats.count("mode_check_vetoes" if self.check.rule == "agree" else "mode_check_stays")
            return
        self._switch(state, play, verdict.switch_to)

    def _decide(self, state: OvercookedState, play: StrategyPlay, gain: float) -> None:
        assert self.model.margin is not None
        if gain > self.model.margin:
            self._switch(state, play)

    def _switch(self, state: OvercookedState, play: StrategyPlay, to: str = "") -> None:
        """Play mode ``to`` (the check's pick) from now; without one, the other of work and park."""
        seat = self.seat
        assert seat is not None
        if play.chosen not in PLAYED.values():
            return
        other = PLAYED[to] if to else PLAYED["park"] if play.chosen == PLAYED["work"] else PLAYED["work"]
        play.switch(other, state)
        self._last_switch = state.timestep
        self._switches += 1
        seat.stats.count("adaptations")
        seat.stats.count("mode_switches")


__all__ = ["ModeSwitch"]
