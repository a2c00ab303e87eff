"""MonTA: Monitor-then-Adapt. A greedy robot that watches for trouble every tick and adapts.

Every tick the robot builds a :class:`~overcooked_pz.scenarios.frame.Situation` (its own goal,
the human's inferred goal: what a greedy partner would do next, or the subtask it was asked to
do) and hands it to the fast **monitor** through ``clock.think`` (so under a real-time clock the
monitor's own latency costs ticks too, and its answer is about a slightly old state). Only when
the monitor says "adapt" is the matching slow **adapter** asked, also through ``clock.think``;
while it thinks the robot keeps executing its greedy plan. Its proposal is then carried out:

* a new robot subtask: executed greedily by BFS until done (a notice "I will ..." is sent);
* a new human subtask: an instruction ("Please drop the onion onto the counter at (x, y)") with
  the intent :class:`~baselines.instructable.InstructableGreedy` follows;
* the robot gives way: it walks to the temporary cell, waits until the monitor, shown its
  committed route from there, sees no collision (or ``max_wait`` ticks), then resumes;
* the human gives way: "Could you adapt to location [x, y]?" with ``{"action": "adapt_to"}``.

With the oracle monitor (MonTA-oracle, the upper bound) the decision is counterfactual by default
(``counterfactual``, :mod:`monta.counterfactual_play`): every ``decide_every`` ticks when there
is trouble, whatever the robot is doing (idle, waiting, mid-adaptation), :func:`~overcooked_pz.scenarios.counterfactual.counterfactual_label` simulates
each candidate (keep working greedily, stay, park on a pocket cell, give way, change subtask,
ask the human to wait or to give way) with the partner model and the robot plays the best one
through the same :class:`~overcooked_pz.scenarios.counterfactual.CandidateController`, so it
does at least as well as the trivial strategies over the simulated horizon. Before its first
move its strategy check (``strategy_check``, :mod:`monta.strategy_check`) plays whole games
forward with the partner model: this adaptive play, never adapting, standing aside all game, and
(with a partner that listens) asking the human to wait all game; it keeps the best, so the upper
bound holds over a game, not only over the horizon.

With a learned chooser (``chooser: {kind: learned, path: DIR}``, :mod:`monta.chooser`, trained by
``overcooked-pz train-chooser`` on other kitchens) the same decision loop runs without simulating:
the chooser scores the candidates from the planner's signals of the moment, its strategy model
predicts the whole-game strategy from the start instead of playing it forward, and the monitor's
"adapt" also calls for a decision.

An adaptation is over when the monitor says no adaptation is needed (or its timeout passes);
``cooldown`` ticks later the next one may start. A model that fails or answers out of format
is counted in ``stats.failures`` and the robot simply keeps its greedy plan.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from baselines.greedy import GreedyAgent
from monta.chooser import check_chooser_spec, make_chooser
from monta.counterfactual_play import (
    LIVE_HORIZON,
    CounterfactualPlay,
    chooser_config,
    counterfactual_config,
    strategy_check_config,
)
from monta.handoff import Detour, Handoff, HandoffFallback, Override, give_way_cell, handoff_counter, partner_intent
from monta.modules import make
from monta.strategy_check import StrategyCheckConfig
from overcooked_pz.constants import ACTION_STAY, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.planning import plan_to_cell
from overcooked_pz.policy import partner_index
from overcooked_pz.scenarios.frame import Situation
from overcooked_pz.scenarios.live import standin_goal
from overcooked_pz.scenarios.modules import MonitorDecision, PathProposal, SubtaskProposal
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import (
    Subtask,
    greedy_plan,
    greedy_subtask,
    subtask_done,
    valid_subtasks,
)

ORACLE_KINDS = ("oracle",)
HUMAN_MODELS = ("greedy", "instructed")


def _is_oracle(spec: Any) -> bool:
    kind = spec.get("kind") if isinstance(spec, Mapping) else spec
    return isinstance(kind, str) and kind in ORACLE_KINDS


class MonTA(CounterfactualPlay, HandoffFallback):
    """Monitor-then-Adapt (see the module docstring).

    ``monitor``, ``subtask_adapter``, ``path_adapter``: module config entries (e.g. ``{kind:
    embedding, path: DIR}``, ``{kind: llm, backend: {kind: local, model: smollm2-135m}}``) or
    built objects; None disables that adaptation. ``allow_oracle`` must be True to use the
    planning-tool oracles (MonTA-oracle, the upper bound). ``cooldown``: ticks between the end of
    one adaptation and the next adapter call. ``max_wait``: ticks the robot waits at a temporary
    cell at most. ``adapt_timeout``: ticks an adaptation may last before it counts as over.
    ``human_model``: ``greedy`` (the partner's next greedy subtask) or ``instructed`` (that, or the
    subtask it was last asked to do while the request is fresh). ``monitor_every``: ticks between
    monitor calls. ``handoff``: when the robot has been blocked ``patience`` ticks and nobody can
    give way (a one-wide corridor), pass the item over a counter both reach, a planning-tool
    fallback counted in ``handoffs`` ("I will drop the onion onto the counter at (x, y)" then
    "Please pick up the item from the counter at (x, y)", or "Please drop ..." to the human; an
    empty-handed human is asked to adapt to a location; an idle robot on the human's path steps
    off it, counted in ``make_way``). ``counterfactual``: ``auto`` (on with the oracle monitor),
    False, or ``{horizon: 40, partner: {name: instructable, params: {...}}}`` (the
    :class:`~overcooked_pz.scenarios.counterfactual.CounterfactualConfig`; the horizon defaults to
    :data:`LIVE_HORIZON`, the partner model to ``instructable``, name ``greedy`` for a partner
    that ignores instructions);
    ``decide_every``: ticks between counterfactual decisions. ``strategy_check``: ``auto`` (on
    with the counterfactual decisions), False, or ``{horizon: 400, seeds: 3}`` (the
    :class:`~monta.strategy_check.StrategyCheckConfig`). ``chooser``: ``{kind: learned, path:
    DIR}`` (:mod:`monta.chooser`) picks among the same candidates without simulating, for any
    monitor (whose "adapt" then also calls for a decision). ``strategy_model``: the same kind of
    entry, whose strategy model alone predicts the whole-game strategy on the first tick for the
    monitor-and-adapters path (adaptive play is then the adapters'; a chooser has its own, the
    oracle plays the strategies forward). Other keywords go to :class:`~baselines.greedy.GreedyAgent`.
    """

    name = "monta"

    def __init__(
        self,
        monitor: Any = None,
        subtask_adapter: Any = None,
        path_adapter: Any = None,
        *,
        allow_oracle: bool = False,
        cooldown: int = 4,
        max_wait: int = 12,
        adapt_timeout: int = 30,
        human_model: str = "instructed",
        monitor_every: int = 1,
        handoff: bool = True,
        patience: int = 3,
        counterfactual: Any = "auto",
        decide_every: int = 16,
        strategy_check: Any = "auto",
        chooser: Any = None,
        strategy_model: Any = None,
        **greedy: Any,
    ) -> None:
        given = dict(locals())  # every argument, so _adaptive_copy rebuilds this MonTA without a list to keep
        super().__init__(**greedy)
        skip = ("self", "greedy", "strategy_check", "__class__")
        self._arguments = {**{k: v for k, v in given.items() if k not in skip}, **greedy}
        specs = {"monitor": monitor, "subtask_adapter": subtask_adapter, "path_adapter": path_adapter}
        if monitor is None:
            raise UserError("monta: monitor is required (e.g. {kind: embedding, path: DIR} or oracle)")
        if not allow_oracle and any(_is_oracle(s) for s in specs.values()):
            raise UserError("monta: oracle modules need allow_oracle: true (MonTA-oracle is the upper bound)")
        if human_model not in HUMAN_MODELS:
            raise UserError(f"monta.human_model: expected one of {', '.join(HUMAN_MODELS)}, got {human_model!r}")
        if min(cooldown, max_wait, adapt_timeout, monitor_every - 1) < 0:
            raise UserError("monta: cooldown, max_wait, adapt_timeout must be >= 0 and monitor_every >= 1")
        self.specs = specs
        self.cooldown = cooldown
        self.max_wait = max_wait
        self.adapt_timeout = adapt_timeout
        self.human_model = human_model
        self.monitor_every = monitor_every
        self.handoff = handoff
        self.patience = patience
        if decide_every < 1:
            raise UserError(f"monta.decide_every: expected a whole number >= 1, got {decide_every!r}")
        self.decide_every = decide_every
        self._chooser_spec = chooser
        self._chooser = None  # loaded (or built) when an episode starts, as the modules are
        self._strategy_spec = strategy_model
        self._strategy_source = None
        candidates = chooser_config(chooser, counterfactual, strategy_check, self.old_dynamics)
        if candidates is not None:
            self.counterfactual, self.strategy_check = candidates, None
        else:
            self.counterfactual = counterfactual_config(counterfactual, _is_oracle(monitor), self.old_dynamics)
            self.strategy_check = strategy_check_config(strategy_check, self.counterfactual)
        if strategy_model is not None:
            check_chooser_spec(strategy_model, "monta.strategy_model")
            if self.counterfactual is not None:
                raise UserError(
                    "monta.strategy_model: only for the monitor-and-adapters path (a chooser has its own, "
                    "MonTA-oracle plays the strategies forward)"
                )
        self._modules: dict[str, Any] | None = None
        self._init_monta()

    # -------------------------------------------------------------- setup

    def modules(self) -> dict[str, Any]:
        """The three modules, built on first use (model loads are cached per process)."""
        if self._modules is None:
            self._modules = {role: make(role, spec) for role, spec in self.specs.items()}
        return self._modules

    def _init_monta(self) -> None:
        self.decision: MonitorDecision | None = None
        self._monitor_thought: Any = None
        self._adapter_thought: Any = None
        self._adapter_role: str | None = None
        self._robot_override: Override | None = None
        self._human_override: Override | None = None
        self._detour: Detour | None = None
        self._adapting_since: int | None = None
        self._next_adapt = 0
        self._prev: OvercookedState | None = None
        self._last_monitor = -(10**9)
        self._clock: Any = None
        self._handoff: Handoff | None = None
        self._blocked_ticks = 0
        self._init_counterfactual()

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self._seed = 0 if seed is None else seed
        self._init_monta()
        self.modules()
        if self._chooser_spec is not None:
            self._chooser = make_chooser(self._chooser_spec, player=MonTA)
            self.strategy_check = None if self._chooser.strategy is None else StrategyCheckConfig()
        if self._strategy_spec is not None:
            self._strategy_source = make_chooser(self._strategy_spec, "monta.strategy_model", player=MonTA)
            self.strategy_check = None if self._strategy_source.strategy is None else StrategyCheckConfig()
        for key in (
            "adaptations",
            "subtask_adaptations",
            "path_adaptations",
            "instructions_sent",
            "notices_sent",
            "handoffs",
            "counterfactual_decisions",
        ):
            self.stats.counters.setdefault(key, 0)

    def _adaptive_copy(self) -> MonTA:
        """A fresh MonTA with the same settings and the strategy check off (the check's
        ``adaptive`` strategy)."""
        return type(self)(**self._arguments, strategy_check=False)

    @property
    def human(self) -> int:
        return partner_index(self.index)

    # -------------------------------------------------------------- act

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        self._clock = clock
        if self.counterfactual is not None:
            self._strategy_step(state)
            if (action := self.whole_game_action(state)) is not None:
                return action
            if self.adaptive:
                if self._chooser is not None:
                    self._alarm_step(state)
                self._counterfactual_step(state)
            return GreedyAgent.act(self, state, clock)
        if self.strategy_check is not None:  # a predicted whole-game strategy (strategy_model)
            self._strategy_step(state)
            if (action := self.whole_game_action(state)) is not None:
                return action
            if not self.adaptive:  # never adapt, or work while the human is asked to wait
                return GreedyAgent.act(self, state, clock)
        self._track_progress(state)
        self._end_stale(state)
        situation = self.situation(state)
        self._collect_monitor(state, situation)  # a decision asked for on an earlier tick
        if situation is not None and self._monitor_thought is None and self._monitor_due(state):
            self._monitor_thought = self._think("monitor", self.modules()["monitor"].assess, situation)
            self._last_monitor = state.timestep
            self._collect_monitor(state, situation)  # lands now under the paused clock
        self._collect_adapter(state)
        if self.handoff:
            self._handoff_step(state)
        return super().act(state, clock)

    def _monitor_due(self, state: OvercookedState) -> bool:
        return state.timestep - self._last_monitor >= self.monitor_every

    def _think(self, module: str, fn: Any, *args: Any, **kwargs: Any) -> Any:
        if self._clock is None or not hasattr(self._clock, "think"):
            from overcooked_pz.clock import PausedClock

            self._clock = PausedClock(self.stats)
        return self._clock.think(module, fn, *args, **kwargs)

    def _result(self, thought: Any, module: str, state: OvercookedState) -> Any:
        """A landed thought's value, or None (a module that raised counts as a failure)."""
        try:
            return thought.result()
        except Exception as exc:  # a module must never end the episode
            self._fail(module, state, "", f"{type(exc).__name__}: {exc}")
            return None

    def _fail(self, module: str, state: OvercookedState, raw: str, reason: str) -> None:
        self.stats.count("failures")
        self.stats.failures.append({"module": module, "tick": state.timestep, "raw_text": raw[:500], "failure": reason})

    # -------------------------------------------------------------- goals and situations

    def robot_goal(self, state: OvercookedState) -> Subtask | None:
        """The robot's own goal: an adapted subtask while it lasts, else the greedy choice."""
        if self._robot_override is not None:
            return self._robot_override.subtask
        return self.choose_subtask(state)

    def human_goal(self, state: OvercookedState) -> Subtask | None:
        """The human's inferred goal (see ``human_model``)."""
        assert self.layout is not None
        if self.human_model == "instructed" and self._human_override is not None:
            return self._human_override.subtask
        return greedy_subtask(self.layout, state, self.human)

    def situation(self, state: OvercookedState) -> Situation | None:
        """What the modules see now. An agent without a goal (idle, waiting, holding something
        useless) is judged by its stand-in goal (:func:`~overcooked_pz.scenarios.live.standin_goal`),
        so the monitor is asked every tick; None only when an agent can do nothing at all."""
        assert self.layout is not None
        mine = self.robot_goal(state) or standin_goal(self.layout, state, self.index)
        theirs = self.human_goal(state) or standin_goal(self.layout, state, self.human)
        if mine is None or theirs is None:
            return None
        goals = (mine, theirs) if self.index == 0 else (theirs, mine)
        routes = self._routes(state, mine)
        return Situation(self.layout, state, goals, self.index, routes)

    def _routes(self, state: OvercookedState, goal: Subtask) -> dict[int, tuple[Pos, ...]] | None:
        """The robot's committed route while it gives way: to the temporary cell (or there), then on."""
        assert self.layout is not None
        if self._detour is None:
            return None
        me = state.players[self.index]
        first = plan_to_cell(self.layout, me.position, me.orientation, self._detour.cell)
        if first is None:
            return None
        plan = greedy_plan(
            self.layout, state.with_players(_moved(state, self.index, self._detour.cell)), self.index, goal
        )
        if plan is None:
            return None
        return {self.index: first.cells + plan.cells[1:]}

    # -------------------------------------------------------------- progress and timeouts

    def _track_progress(self, state: OvercookedState) -> None:
        assert self.layout is not None
        prev, self._prev = self._prev, state
        if prev is None:
            return
        for attr, agent in (("_robot_override", self.index), ("_human_override", self.human)):
            override: Override | None = getattr(self, attr)
            if override is not None and subtask_done(self.layout, prev, state, agent, override.subtask):
                setattr(self, attr, None)
                self.stats.count("adapted_subtasks_done")

    def _end_stale(self, state: OvercookedState) -> None:
        """Drop overrides that expired or stopped being valid, and adaptations that timed out."""
        assert self.layout is not None
        t = state.timestep
        for attr, agent in (("_robot_override", self.index), ("_human_override", self.human)):
            override: Override | None = getattr(self, attr)
            if override is None:
                continue
            if t > override.until or override.subtask not in valid_subtasks(self.layout, state, agent):
                setattr(self, attr, None)
        if self._detour is not None and self._detour.arrived is not None and t - self._detour.arrived > self.max_wait:
            self._detour = None
        if self._detour is not None and t - self._detour.tick > self.adapt_timeout:
            self._detour = None
        if self._adapting_since is not None and t - self._adapting_since > self.adapt_timeout:
            self._finish_adaptation(t)

    def _finish_adaptation(self, tick: int) -> None:
        self._adapting_since = None
        self._next_adapt = tick + self.cooldown

    # -------------------------------------------------------------- monitor

    def _collect_monitor(self, state: OvercookedState, situation: Situation | None) -> None:
        thought = self._monitor_thought
        if thought is None or not thought.ready:
            return
        self._monitor_thought = None
        decision = self._result(thought, "monitor", state)
        if not isinstance(decision, MonitorDecision):
            return
        if decision.failure:
            self._fail("monitor", state, decision.raw_text, decision.failure)
        self.decision = decision
        if not decision.adapt:
            if self._detour is not None and self._detour.arrived is not None:
                self._detour = None  # the way is clear: resume
            if self._adapting_since is not None and self._detour is None:
                self._finish_adaptation(state.timestep)
            return
        self._maybe_adapt(state, decision, situation)

    def _maybe_adapt(self, state: OvercookedState, decision: MonitorDecision, situation: Situation | None) -> None:
        busy = self._adapter_thought is not None or self._adapting_since is not None or self._detour is not None
        if busy or situation is None or state.timestep < self._next_adapt:
            return
        role = "subtask_adapter" if decision.kind == "subtask" else "path_adapter"
        adapter = self.modules().get(role)
        if adapter is None:
            return
        self._adapter_role = role
        self._adapter_thought = self._think(role, adapter.propose, situation)

    # -------------------------------------------------------------- adapters

    def _collect_adapter(self, state: OvercookedState) -> None:
        thought, role = self._adapter_thought, self._adapter_role
        if thought is None or role is None or not thought.ready:
            return
        self._adapter_thought = self._adapter_role = None
        proposal = self._result(thought, role, state)
        if proposal is None:
            return
        if getattr(proposal, "failure", None):
            self._fail(role, state, proposal.raw_text, proposal.failure)
            self._next_adapt = state.timestep + self.cooldown
            return
        applied = (
            self._apply_subtask(state, proposal)
            if isinstance(proposal, SubtaskProposal)
            else self._apply_path(state, proposal)
        )
        if applied:
            self.stats.count("adaptations")
            self.stats.count("subtask_adaptations" if role == "subtask_adapter" else "path_adaptations")
            self._adapting_since = state.timestep
        else:
            self._next_adapt = state.timestep + self.cooldown

    def _apply_subtask(self, state: OvercookedState, proposal: SubtaskProposal) -> bool:
        """Carry out a subtask proposal if it still fits the (possibly newer) state."""
        assert self.layout is not None
        until = state.timestep + self.adapt_timeout
        human = proposal.human_subtask
        if human is not None:
            if human not in valid_subtasks(self.layout, state, self.human):
                self.stats.count("stale_proposals")
                return False
            held = state.players[self.human].held
            self.send(
                proposal.instruction,
                kind="instruction",
                timestep=state.timestep,
                **partner_intent(human, None if held is None else held.name),
            )
            self._human_override = Override(human, until)
            return True
        robot = proposal.robot_subtask
        if robot is None or robot not in valid_subtasks(self.layout, state, self.index):
            self.stats.count("stale_proposals")
            return False
        self._robot_override = Override(robot, until)
        self.send(proposal.instruction, kind="notice", timestep=state.timestep, **dict(proposal.intent))
        return True

    def _apply_path(self, state: OvercookedState, proposal: PathProposal) -> bool:
        assert self.layout is not None
        cell = proposal.temp_cell
        if proposal.adapting_agent is None or cell is None or cell not in self.layout.floor:
            return False
        intent = dict(proposal.intent) or {"action": "adapt_to", "cell": list(cell)}
        intent.setdefault("action", "adapt_to")
        if proposal.adapting_agent == "human":
            self.send(proposal.instruction, kind="instruction", timestep=state.timestep, **intent)
            return True
        me = state.players[self.index]
        if plan_to_cell(self.layout, me.position, me.orientation, cell) is None:
            return False
        self._detour = Detour(cell, state.timestep)
        self.send(proposal.instruction, kind="notice", timestep=state.timestep, **intent)
        return True

    # -------------------------------------------------------------- motion

    def _act(self, state: OvercookedState) -> int:
        action = self._planned_action(state)
        if action is not None:
            return action
        detour = self._detour
        if detour is not None:
            me = state.players[self.index].position
            if me != detour.cell:
                return self.action_to_cell(state, detour.cell)
            if detour.arrived is None:
                self._detour = Detour(detour.cell, detour.tick, state.timestep)
            self.stats.count("wait_steps")
            return ACTION_STAY
        if self._robot_override is not None:
            self.subtask = self._robot_override.subtask
            assert self.subtask.target is not None
            return self.action_towards(state, self.subtask.target)
        return super()._act(state)


def _moved(state: OvercookedState, agent: int, cell: Pos) -> tuple[Any, ...]:
    """The players with ``agent`` standing on ``cell`` (its route from there is planned)."""
    from dataclasses import replace

    return tuple(replace(p, position=cell) if i == agent else p for i, p in enumerate(state.players))


__all__ = [
    "LIVE_HORIZON",
    "Detour",
    "Handoff",
    "MonTA",
    "Override",
    "give_way_cell",
    "handoff_counter",
    "partner_intent",
]
