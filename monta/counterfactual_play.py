"""MonTA-oracle's counterfactual play: decide by simulating candidates, play the best one.

A mixin of :class:`monta.agent.MonTA`. Every ``decide_every`` ticks, when there is trouble (the
first tick, an adaptation under way, a live situation of
:func:`~overcooked_pz.scenarios.live.live_situations`, an idle agent),
:func:`~overcooked_pz.scenarios.counterfactual.counterfactual_label` is asked through the clock
(as the monitor) and its best candidate is played by the same
:class:`~overcooked_pz.scenarios.counterfactual.CandidateController` the simulation used; a human
candidate is sent as an instruction the instructable partner follows (a wait is renewed before it
runs out). Before all that, on the first tick, the strategy check (:mod:`monta.strategy_check`)
may choose a trivial strategy for the whole game instead.

With a learned chooser (``chooser: {kind: learned, path: DIR}``, :mod:`monta.chooser`) the same
loop runs without simulating: the chooser scores the candidates the simulation would try and the
robot plays its pick; its strategy model predicts the strategy check's answer instead of playing
games forward (dropped when the game shows it wrong, :meth:`CounterfactualPlay._check_prediction`),
the learned monitor's "adapt" also calls for a decision, and the human is asked to wait only until
it shows it does not listen (it moves within :data:`LISTEN_TICKS` ticks of a request). A predicted
wait for the whole game starts only once the partner would hear it somewhere that leaves the robot
able to deliver alone (:meth:`CounterfactualPlay._hold_wait`): under a real-time clock the
prediction lands a tick late, when the partner may already stand in the robot's one corridor.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from typing import Any

from baselines.joint import task_signature
from baselines.simple import park_action
from monta.chooser import ChooserDecision, LearnedChooser, check_chooser_spec
from monta.chooser_features import Context, can_finish_alone, when_heard
from monta.strategy_check import StrategyCheckConfig, check_strategies, wait_message
from overcooked_pz.constants import ACTION_STAY, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import plan_to_cell
from overcooked_pz.policy import Message
from overcooked_pz.scenarios.counterfactual import (
    Candidate,
    CandidateController,
    CounterfactualConfig,
    PartnerModel,
    candidates,
    counterfactual_label,
    greedy_route,
    pocket_cells,
    preferred_first,
    wait_intent,
)
from overcooked_pz.scenarios.live import live_situations
from overcooked_pz.scenarios.modules import MonitorDecision
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import greedy_subtask, park_cell

LIVE_HORIZON = 100
"""MonTA-oracle's default simulation horizon: 40 ticks (the labels' default) is too short to see a
delivery in the tight kitchens, so the robot flips back to greedy work that deadlocks later
(measured on monta_19 with a greedy partner, seeds 0-2: 0/40/80 at 40 ticks, 100/100/100 at 100)."""


LISTEN_TICKS = 4
"""Ticks after a request to wait in which a partner that moves shows it does not listen."""
RESUME_WORDS = "Thanks, you can carry on now."
STRATEGY_STALL = 40
"""Ticks without progress after which a predicted whole-game strategy gives way to adaptive play."""


class CounterfactualPlay:
    """The counterfactual decisions of :class:`monta.agent.MonTA` (see the module docstring).
    MonTA provides ``_think`` (ask through the clock), ``_result`` (a landed thought's value) and
    ``send`` (a message to the partner); it comes first in MonTA's bases, so it declares none."""

    layout: Layout | None
    index: int
    stats: Any
    old_dynamics: bool
    decide_every: int
    counterfactual: CounterfactualConfig | None
    strategy_check: StrategyCheckConfig | None
    _seed: int
    _adaptive_copy: Callable[[], Any]
    _chooser: LearnedChooser | None
    _strategy_source: LearnedChooser | None
    _monitor_thought: Any
    _last_monitor: int
    _monitor_due: Callable[[OvercookedState], bool]
    situation: Callable[[OvercookedState], Any]
    modules: Callable[[], dict[str, Any]]

    @property
    def _predictor(self) -> LearnedChooser | None:
        """What predicts the whole-game strategy instead of playing it forward: the chooser, or
        a strategy model alone (``strategy_model``, beside the adapters); None for MonTA-oracle."""
        return self._chooser if self._chooser is not None else self._strategy_source

    def _init_counterfactual(self) -> None:
        self.strategy: str | None = None
        self._strategy_thought: Any = None
        self._strategy_asked: OvercookedState | None = None
        self._park: Pos | None = None
        self._wait_sent = -(10**9)
        self._plan: CandidateController | None = None
        self._pending: Message | None = None
        self._pending_candidate: Candidate | None = None
        self._cf_thought: Any = None
        self._cf_last = -(10**9)
        self._signature: Any = None
        self._progress_tick = 0
        self._timestep = 0
        self._listens = True
        self._wait_watch: tuple[int, Any] | None = None
        self._wait_held: int | None = None
        self.alarm = False

    def _strategy_step(self, state: OvercookedState) -> None:
        """The strategy check (:mod:`monta.strategy_check`), asked on the first tick through the
        clock as module ``strategy_check`` (under a real-time clock its wall time costs ticks;
        the robot plays adaptively meanwhile); under ``human_wait`` the request is renewed."""
        if self.strategy_check is None:
            return
        if self.strategy is None and self._strategy_thought is None:
            self._strategy_asked = state
            self._strategy_thought = self._think("strategy_check", self._check_strategies, state)
        thought = self._strategy_thought
        if thought is not None and thought.ready:
            self._strategy_thought = None
            scores = self._result(thought, "strategy_check", state)
            self._adopt_strategy("adaptive" if scores is None else scores.best, self._strategy_asked or state)
            if self.strategy != "adaptive":
                self._plan, self._pending, self._pending_candidate = None, None, None
        if self._predictor is not None and not self.adaptive:
            self._check_prediction(state)
            if self.adaptive:
                return
        if self.strategy == "human_wait" and state.timestep - self._wait_sent >= self.strategy_check.horizon:
            if self._predictor is not None and self._wait_sent < 0 and not self._hold_wait(state):
                return
            self._wait_sent = state.timestep
            message = wait_message(self.index, self.strategy_check.horizon, state.timestep)
            self.send(message.text, kind="instruction", timestep=state.timestep, **message.intent)
            if self._predictor is not None:
                self._wait_watch = (state.timestep, None)

    def _adopt_strategy(self, strategy: str, decided: OvercookedState) -> None:
        """Play ``strategy`` from now; ``park`` parks on the cell of the state it was decided for,
        as the strategy check played it forward."""
        assert self.layout is not None
        self.strategy = strategy
        self.stats.count(f"strategy_{strategy}")
        if strategy == "park":
            self._park = park_cell(self.layout, decided, self.index)

    def whole_game_action(self, state: OvercookedState) -> int | None:
        """The move of a whole-game strategy that replaces play (stand aside, park); None for the
        others (adaptive play, or greedy work with or without asking the human to wait)."""
        if self.strategy == "stay":
            return ACTION_STAY
        return self.park_action(state) if self.strategy == "park" else None

    def park_action(self, state: OvercookedState) -> int:
        """This tick's move under the ``park`` strategy. A predicted park starts a tick late
        (every real-time decision costs one), when the robot may already stand in the partner's
        way with no route around it: it then first steps to the nearest cell off the partner's
        greedy route (:meth:`_clear_way`), else the two wait on each other until the stall drops
        the strategy."""
        assert self.layout is not None and self._park is not None
        blocked = (lambda: self._clear_way(state)) if self._predictor is not None else None
        return park_action(self.layout, state, self.index, self._park, blocked)

    def _clear_way(self, state: OvercookedState) -> int | None:
        """With the park cell out of reach around the partner: a step off the partner's greedy
        route when the robot stands on it; None otherwise."""
        assert self.layout is not None
        me = state.players[self.index]
        partner = state.players[1 - self.index].position
        route = greedy_route(self.layout, state, 1 - self.index, self.old_dynamics)
        if me.position not in route:
            return None
        pockets = pocket_cells(self.layout, state, self.index, route, 1)
        plan = plan_to_cell(self.layout, me.position, me.orientation, pockets[0], (partner,)) if pockets else None
        if plan is None or not plan.actions:
            return None
        self.stats.count("park_cleared_way")
        return plan.actions[0]

    def _hold_wait(self, state: OvercookedState) -> bool:
        """Whether a predicted ``human_wait`` may start now: the partner, frozen where it will
        hear the request (:func:`~monta.chooser_features.when_heard`), must leave the robot able
        to deliver alone. Until then the robot plays adaptively; after :data:`STRATEGY_STALL`
        ticks of holding, the prediction is dropped."""
        assert self.layout is not None
        if can_finish_alone(self.layout, when_heard(self.layout, state, self.old_dynamics), self.index):
            if self._wait_held is not None:  # adaptive play stops here
                self._plan, self._pending, self._pending_candidate = None, None, None
            self._wait_held = None
            return True
        if self._wait_held is None:
            self._wait_held = state.timestep
            self.stats.count("strategy_wait_held")
        elif state.timestep - self._wait_held >= STRATEGY_STALL:
            self._wait_held, self.strategy = None, "adaptive"
            self.stats.count("strategy_wait_dropped")
        return False

    def _check_prediction(self, state: OvercookedState) -> None:
        """A predicted (not played-forward) strategy is dropped when the game shows it wrong: a
        partner asked to wait walks on (the prediction is made again for a partner that does not
        listen), or the kitchen makes no progress for :data:`STRATEGY_STALL` ticks (adaptive play)."""
        assert self.layout is not None and self._predictor is not None
        self._track_stall(state)
        if self.strategy == "human_wait":
            self._watch_listener(state)
            if not self._listens:
                self._adopt_strategy(self._predictor.pick_strategy(self.layout, state, self.index, False).best, state)
        if not self.adaptive and self.stalled >= STRATEGY_STALL:
            if self.strategy == "human_wait":  # the partner still waits: let it go
                self.send(RESUME_WORDS, kind="instruction", timestep=state.timestep, **wait_intent(0))
            self.strategy = "adaptive"
            self.stats.count("strategy_stalled")

    @property
    def adaptive(self) -> bool:
        """Whether the robot plays adaptively now (the check chose it, is still running, or is off,
        or a predicted wait is held back, :meth:`_hold_wait`)."""
        return self.strategy in (None, "adaptive") or self._wait_held is not None

    def _check_strategies(self, state: OvercookedState) -> Any:
        assert self.layout is not None and self.strategy_check is not None
        if self._predictor is not None:  # the learned strategy model predicts, nothing is played forward
            return self._predictor.pick_strategy(self.layout, state, self.index, self._listens)
        assert self.counterfactual is not None
        return check_strategies(
            self.layout,
            state,
            self.index,
            self.counterfactual.partner,
            self.strategy_check,
            self._adaptive_copy,
            self._seed,
            self.old_dynamics,
        )

    def _counterfactual_step(self, state: OvercookedState) -> None:
        """Every ``decide_every`` ticks, when there is trouble (:meth:`_in_trouble`), ask the
        counterfactual oracle (through the clock, as the monitor) and switch to its best candidate
        when it lands."""
        assert self.layout is not None and self.counterfactual is not None
        if self._pending is not None and state.timestep - self._pending.timestep > self.counterfactual.horizon:
            self._pending = None
        self._track_stall(state)
        self._watch_listener(state)
        due = state.timestep - self._cf_last >= self.decide_every
        if self._cf_thought is None and due and self._in_trouble(state):
            self._cf_last = state.timestep
            self._cf_thought = self._ask(state)
        thought = self._cf_thought
        if thought is None or not thought.ready:
            return
        self._cf_thought = None
        label = self._result(thought, self._decider, state)
        if label is not None:
            self.stats.count("counterfactual_decisions")
            self._landed(state, label)

    @property
    def _decider(self) -> str:
        """The module the decisions are timed under: the simulation stands in for the monitor."""
        return "monitor" if self._chooser is None else "chooser"

    def _ask(self, state: OvercookedState) -> Any:
        """Start a decision through the clock: the simulation of every candidate, or with a learned
        chooser its scores (:meth:`_choose`)."""
        if self._chooser is not None:
            return self._think("chooser", self._choose, state)
        return self._think(
            "monitor",
            counterfactual_label,
            self.layout,
            state,
            self.index,
            self.counterfactual,
            pending=self._pending,
            prefer=self._incumbent(),
            seed=state.timestep,
        )

    def _choose(self, state: OvercookedState) -> ChooserDecision:
        """The learned chooser's pick among the candidates the simulation would try (asking the
        human only while the partner seems to listen)."""
        assert self.layout is not None and self.counterfactual is not None and self._chooser is not None
        config = self.counterfactual if self._listens else replace(self.counterfactual, partner=PartnerModel())
        incumbent = self._incumbent()
        pool = preferred_first(candidates(self.layout, state, self.index, config), incumbent)
        context = Context(self.stalled, self._listens, incumbent)
        return self._chooser.choose(self.layout, state, self.index, pool, context)

    def _alarm_step(self, state: OvercookedState) -> None:
        """With the learned chooser: the monitor is asked every ``monitor_every`` ticks (MonTA's
        own cadence), and its latest verdict ("adapt" or not) is :attr:`alarm`, which calls for a
        chooser decision."""
        thought = self._monitor_thought
        if thought is None and self._monitor_due(state):
            situation = self.situation(state)
            if situation is not None:
                thought = self._monitor_thought = self._think("monitor", self.modules()["monitor"].assess, situation)
                self._last_monitor = state.timestep
        if thought is None or not thought.ready:
            return
        self._monitor_thought = None
        decision = self._result(thought, "monitor", state)
        if isinstance(decision, MonitorDecision):
            self.alarm = decision.adapt

    def _watch_listener(self, state: OvercookedState) -> None:
        """Whether the partner follows a request to wait: it must not move in the
        :data:`LISTEN_TICKS` ticks after it heard one; once it does, the chooser stops asking."""
        watch = self._wait_watch
        if watch is None:
            return
        tick, cell = watch
        here = state.players[1 - self.index].position
        if cell is None:
            self._wait_watch = (tick, here)
        elif here != cell:
            self._listens, self._wait_watch = False, None
            self.stats.count("partner_ignored_wait")
        elif state.timestep - tick > LISTEN_TICKS:
            self._wait_watch = None

    def _landed(self, state: OvercookedState, label: Any) -> None:
        """A decision arrived (anything with ``best``): play its best candidate."""
        self._adopt(state, label.best)

    @property
    def stalled(self) -> int:
        """Ticks since the task state last changed (:func:`~baselines.joint.task_signature`)."""
        return self._timestep - self._progress_tick

    def _track_stall(self, state: OvercookedState) -> None:
        self._timestep = state.timestep
        signature = task_signature(state)
        if signature != self._signature:
            self._signature, self._progress_tick = signature, state.timestep

    def _in_trouble(self, state: OvercookedState) -> bool:
        """Whether a decision is worth its simulations: the first tick, an adaptation under way,
        a live situation (:func:`~overcooked_pz.scenarios.live.live_situations`, the stall counted
        from the last change of the task state) or an idle agent."""
        assert self.layout is not None
        if self._cf_last < 0 or self._incumbent() is not None or self.alarm:
            return True
        goals = [greedy_subtask(self.layout, state, i, self.old_dynamics) for i in range(2)]
        return None in goals or bool(live_situations(self.layout, state, self.index, tuple(goals), self.stalled))

    def _incumbent(self) -> Candidate | None:
        """The adaptation under way (the robot's plan, else the human's pending request)."""
        if self._plan is not None and not self._plan.done:
            return self._plan.candidate
        return self._pending_candidate if self._pending is not None else None

    def _adopt(self, state: OvercookedState, best: Candidate) -> None:
        """Play ``best`` from now: a robot candidate through its controller, a human one by an
        instruction (a wait is renewed before it runs out)."""
        assert self.counterfactual is not None
        current = None if self._plan is None or self._plan.done else self._plan.candidate
        if best.adapting != "robot":
            self._plan = None
        if best.adapting is None or best == current:
            return
        t = state.timestep
        if best.adapting == "human":
            pending = self._pending
            fresh = pending is not None and pending.intent == dict(best.intent)
            if fresh and t - pending.timestep < self.counterfactual.horizon - self.decide_every:
                return
            self._pending = self.send(best.instruction, kind="instruction", timestep=t, **dict(best.intent))
            self._pending_candidate = best
            if self._chooser is not None and best.kind == "human_wait" and self._listens:
                self._wait_watch = (t, None)
        else:
            self._plan = CandidateController(best, t)
            self.send(best.instruction, kind="notice", timestep=t, **dict(best.intent))
        self.stats.count("adaptations")
        self.stats.count("subtask_adaptations" if best.kind == "robot_subtask" else "path_adaptations")

    def _planned_action(self, state: OvercookedState) -> int | None:
        """The adopted robot candidate's action, None when the robot works greedily."""
        if self._plan is None:
            return None
        assert self.layout is not None
        return self._plan.action(self.layout, state, self.index)


def counterfactual_config(spec: Any, oracle_monitor: bool, old_dynamics: bool) -> CounterfactualConfig | None:
    """The counterfactual oracle's settings: ``auto`` means on with the oracle monitor only."""
    if spec is False or spec is None or (spec == "auto" and not oracle_monitor):
        return None
    if spec is True or spec == "auto":
        spec = {}
    if not isinstance(spec, Mapping):
        raise UserError(f"monta.counterfactual: expected auto, true, false or a mapping, got {spec!r}")
    if not oracle_monitor:
        raise UserError("monta.counterfactual: needs the oracle monitor (it is the planning-tool upper bound)")
    spec = {"horizon": LIVE_HORIZON, "partner": "instructable", "old_dynamics": old_dynamics, **spec}
    return CounterfactualConfig.parse(spec, "monta.counterfactual")


def chooser_config(
    chooser: Any, counterfactual: Any, strategy_check: Any, old_dynamics: bool
) -> CounterfactualConfig | None:
    """With a learned chooser (``{kind: learned, path: DIR}``, loaded or built when the episode
    starts): the candidate list's settings (the simulation's own, :data:`LIVE_HORIZON` for a wait,
    the human candidates while the partner listens); it replaces the simulation, so neither it nor
    the strategy check may be asked for. Without one: None."""
    if chooser is None:
        return None
    check_chooser_spec(chooser)
    for name, spec in (("counterfactual", counterfactual), ("strategy_check", strategy_check)):
        if spec not in ("auto", False, None):
            raise UserError(f"monta.{name}: the learned chooser replaces the simulation; leave {name} out")
    spec = {"horizon": LIVE_HORIZON, "partner": "instructable", "old_dynamics": old_dynamics}
    return CounterfactualConfig.parse(spec, "monta.chooser")


def strategy_check_config(spec: Any, counterfactual: CounterfactualConfig | None) -> StrategyCheckConfig | None:
    """The strategy check's settings: ``auto`` means on with the counterfactual decisions only."""
    if spec == "auto":
        return StrategyCheckConfig() if counterfactual is not None else None
    check = StrategyCheckConfig.parse(spec)
    if check is not None and counterfactual is None:
        raise UserError("monta.strategy_check: needs the counterfactual decisions (the oracle monitor)")
    return check


__all__ = ["LIVE_HORIZON", "CounterfactualPlay", "chooser_config", "counterfactual_config", "strategy_check_config"]
