"""Playing the whole-game strategy that :mod:`monta.strategy.simulate` or :mod:`monta.strategy.learned` picked.

On the first tick the source is asked through the clock (the robot plays adaptively while it
thinks); ``stay``, ``park`` and MonTA-oracle's delegates (``plan_oracle``, ``joint``: the player
the check played, seeded as it was) then replace play (:meth:`StrategyPlay.move`), ``greedy`` and
``human_wait`` hand the robot to its executor without adaptations, ``adaptive`` to the ``decide``
part; under ``human_wait`` the request is renewed every ``wait_every`` ticks.

When the check knows the partner's random draws, the game it played for its pick is the game
about to be played: the robot replays it move for move (:meth:`StrategyPlay._scripted`), and plays
the strategy live from the first state that differs (a real-time clock lands the pick late; a
partner that follows the robot's messages, which are not replayed).

The source is told the partner listens only once the partner has shown it: it stood still through
a request to wait (:attr:`~monta.memory.Memory.heard_wait`), never on the first tick, so a predicted
strategy never starts by asking a partner that may not listen to wait.

A predicted (not played-forward) strategy is checked against the game: it is dropped for
adaptive play when the kitchen makes no progress for :data:`STRATEGY_STALL` ticks, a partner
asked to wait walks on (the prediction is made again for a partner that does not listen), a
predicted wait starts only once the partner would hear it somewhere that leaves the robot able to
deliver alone (:meth:`StrategyPlay._hold_wait`: under a real-time clock the prediction lands a tick
late, when the partner may already stand in the robot's one corridor), and a late park first
steps off the partner's greedy route (:meth:`StrategyPlay._clear_way`). With ``park_hands:
set_down`` every park first sets down what the robot holds (:func:`baselines.simple.set_down_action`);
with ``park_yield: true`` every park (a switch's too) clears the way as a predicted one does.
"""

from __future__ import annotations

from typing import Any, Protocol

from baselines.simple import park_action
from monta.features.candidate_rows import can_finish_alone, when_heard
from monta.memory import Memory, Seat, watch_listener
from monta.strategy.simulate import wait_message
from overcooked_pz.adaptation.candidates import step_aside, wait_intent
from overcooked_pz.constants import ACTION_STAY, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Policy
from overcooked_pz.rollout import Rollout, StrategyScores
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import park_cell

NEVER = -(10**9)
RESUME_WORDS = "Thanks, you can carry on now."
STRATEGY_STALL = 40
"""Ticks without progress after which a predicted whole-game strategy gives way to adaptive play."""


class StrategySource(Protocol):
    """What picks the strategy: :class:`~monta.strategy.simulate.SimulatedStrategy` or
    :class:`~monta.strategy.learned.LearnedStrategy`."""

    module: str
    predicted: bool

    def pick(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores: ...


class StrategyPlay:
    """The strategy part (see the module docstring)."""

    def __init__(
        self, source: StrategySource, memory: Memory, wait_every: int, park_hands: str = "keep", park_yield: bool = False
    ) -> None:
        self.source = source
        self.park_hands = park_hands
        """What a park does with what the robot holds (:data:`baselines.simple.HANDS`)."""
        self.park_yield = park_yield
        """Whether every park (not only a predicted one) clears the way when its cell is out of reach."""
        self.memory = memory
        self.wait_every = wait_every
        self.seat: Seat | None = None
        self.chosen: str | None = None
        """The strategy played (None until the source's answer lands)."""
        self._thought: Any = None
        self._asked: OvercookedState | None = None
        self._park: Pos | None = None
        self._wait_sent = NEVER
        self._wait_held: int | None = None
        self._delegate: Policy | None = None
        self._script: Rollout | None = None

    def reset(self, seat: Seat) -> None:
        self.seat, self.chosen, self._thought, self._asked, self._park = seat, None, None, None, None
        self._wait_sent, self._wait_held, self._delegate, self._script = NEVER, None, None, None

    @property
    def predicted(self) -> bool:
        return self.source.predicted

    @property
    def parked_on(self) -> Pos | None:
        """The cell the robot parks on (None unless it plays ``park``)."""
        return self._park if self.chosen == "park" else None

    @property
    def adaptive(self) -> bool:
        """Whether the robot plays adaptively now (the source chose it or is still thinking, or a
        predicted wait is held back)."""
        return self.chosen in (None, "adaptive") or self._wait_held is not None

    def step(self, state: OvercookedState) -> None:
        """Ask on the first tick, adopt what lands, check a prediction, renew a wait request."""
        seat, memory = self.seat, self.memory
        assert seat is not None
        if self.chosen is None and self._thought is None:
            self._asked = state
            self._thought = seat.think(self.source.module, self._pick, state)
        thought = self._thought
        if thought is not None and thought.ready:
            self._thought = None
            scores = seat.result(thought, self.source.module, state)
            if scores is not None and not self.predicted:  # the check's own game of its pick
                seat.stats.counters["strategy_check_score"] = round(scores.scores[scores.best])
            self._adopt("adaptive" if scores is None else scores.best, self._asked or state)
            if scores is not None and not self.predicted and scores.rollout is not None and scores.rollout.states:
                self._replay(scores)
            if self.chosen != "adaptive":
                memory.drop_plan()
        if self.predicted and not self.adaptive:
            self._check_prediction(state)
            if self.adaptive:
                return
        if self.chosen == "human_wait" and state.timestep - self._wait_sent >= self.wait_every:
            if self.predicted and self._wait_sent < 0 and not self._hold_wait(state):
                return
            self._wait_sent = state.timestep
            message = wait_message(seat.index, self.wait_every, state.timestep)
            seat.send(message.text, kind="instruction", timestep=state.timestep, **message.intent)
            if self.predicted:
                memory.wait_watch = (state.timestep, None)

    def move(self, state: OvercookedState) -> int | None:
        """The move of a replayed game, or of a strategy that replaces play (stand aside, park, a
        delegate); None for the others."""
        if self._script is not None:
            move = self._scripted(state)
            if move is not None:
                return move
        if self._delegate is not None:
            assert self.seat is not None
            return self._delegate.act(state, self.seat.clock)
        if self.chosen == "stay":
            return ACTION_STAY
        return self._park_action(state) if self.chosen == "park" else None

    def _replay(self, scores: StrategyScores) -> None:
        """Replay the check's game of its pick (recorded only when that game is the one about to
        be played: known partner draws): its modules' counts become this robot's, as they were
        made for these moves."""
        seat = self.seat
        assert seat is not None and scores.rollout is not None
        self._script = scores.rollout
        for key, n in (scores.counters or {}).items():
            seat.stats.count(key, n)
        seat.stats.count("strategy_replayed")

    def _scripted(self, state: OvercookedState) -> int | None:
        """The replayed game's move at this state; on the first state that differs from that game
        the replay ends (counted) and the strategy plays live from there."""
        seat, script = self.seat, self._script
        assert seat is not None and script is not None
        i = state.timestep - script.states[0].timestep
        if 0 <= i < len(script.states) and script.states[i] == state:
            return script.actions[i][seat.index]
        self._script = None
        if i < len(script.states):
            seat.stats.count("strategy_replay_diverged")
        return None

    def switch(self, strategy: str, state: OvercookedState) -> None:
        """Play ``strategy`` from now: a live switch of the whole-game strategy (the mode switch's
        adaptation, :mod:`monta.mode_switch`); ``park`` parks on a cell picked from ``state``."""
        self._script = None  # a replayed check game no longer describes what follows
        self._adopt(strategy, state)
        self.memory.drop_plan()

    def _pick(self, state: OvercookedState) -> StrategyScores:
        seat = self.seat
        assert seat is not None
        return self.source.pick(seat.layout, state, seat.index, self.memory.shown_listening)

    def _adopt(self, strategy: str, decided: OvercookedState) -> None:
        """Play ``strategy`` from now; ``park`` parks on the cell of the state it was decided for,
        as the strategy check played it forward."""
        seat = self.seat
        assert seat is not None
        self.chosen = strategy
        seat.stats.count(f"strategy_{strategy}")
        if strategy == "park":
            self._park = park_cell(seat.layout, decided, seat.index)
        build = getattr(self.source, "delegates", {}).get(strategy)
        self._delegate = None if build is None else build()
        if self._delegate is not None:
            self._delegate.reset(seat.layout, seat.index, getattr(self.source, "seed", 0))

    def _park_action(self, state: OvercookedState) -> int:
        """This tick's move under ``park``; a predicted park may first have to clear the way."""
        seat = self.seat
        assert seat is not None and self._park is not None
        blocked = (lambda: self._clear_way(state)) if self.predicted or self.park_yield else None
        return park_action(seat.layout, state, seat.index, self._park, blocked, self.park_hands)

    def _clear_way(self, state: OvercookedState) -> int | None:
        """With the park cell out of reach around the partner: a step off the partner's greedy
        route when the robot stands on it; None otherwise."""
        seat = self.seat
        assert seat is not None
        action = step_aside(seat.layout, state, seat.index, seat.old_dynamics)
        if action is not None:
            seat.stats.count("park_cleared_way")
        return action

    def _hold_wait(self, state: OvercookedState) -> bool:
        """Whether a predicted ``human_wait`` may start now: the partner, frozen where it will
        hear the request (:func:`~monta.features.candidate_rows.when_heard`), must leave the robot able
        to deliver alone. Until then the robot plays adaptively; after :data:`STRATEGY_STALL`
        ticks of holding, the prediction is dropped."""
        seat = self.seat
        assert seat is not None
        if can_finish_alone(seat.layout, when_heard(seat.layout, state, seat.old_dynamics), seat.index):
            if self._wait_held is not None:  # adaptive play stops here
                self.memory.drop_plan()
            self._wait_held = None
            return True
        if self._wait_held is None:
            self._wait_held = state.timestep
            seat.stats.count("strategy_wait_held")
        elif state.timestep - self._wait_held >= STRATEGY_STALL:
            self._wait_held, self.chosen = None, "adaptive"
            seat.stats.count("strategy_wait_dropped")
        return False

    def _check_prediction(self, state: OvercookedState) -> None:
        """Drop a prediction the game shows wrong (see the module docstring)."""
        seat, memory = self.seat, self.memory
        assert seat is not None
        memory.track_stall(state)
        if self.chosen == "human_wait":
            watch_listener(memory, seat, state)
            if not memory.listens:
                self._adopt(self.source.pick(seat.layout, state, seat.index, False).best, state)
        if not self.adaptive and memory.stalled >= STRATEGY_STALL:
            if self.chosen == "human_wait":  # the partner still waits: let it go
                seat.send(RESUME_WORDS, kind="instruction", timestep=state.timestep, **wait_intent(0))
            self.chosen = "adaptive"
            seat.stats.count("strategy_stalled")


__all__ = ["RESUME_WORDS", "STRATEGY_STALL", "StrategyPlay", "StrategySource"]
