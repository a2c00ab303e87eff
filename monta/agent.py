"""MonTA: Monitor-then-Adapt, a robot built from named parts.

| part | what it does | latency logged as |
|---|---|---|
| strategy (:mod:`monta.strategy`) | on the first tick, picks how to play the whole game | ``strategy_check`` / ``strategy_model`` |
| monitor (:mod:`monta.monitoring`) | asks the fast module every ``monitor_every`` ticks whether to adapt | ``monitor`` |
| decide (:mod:`monta.decide`) | decides an adaptation: adapters, simulation or learned chooser | ``subtask_adapter``, ``path_adapter`` / ``simulate`` / ``chooser`` |
| mode switch (:mod:`monta.mode_switch`) | with ``strategy: modes``, switches live between working and parking | ``monitor``, ``mode_model`` |
| mode check (:mod:`monta.mode_check`) | with ``switch_check``, infers the partner and plays both modes forward before a switch | ``mode_check`` |
| subtask check (:mod:`monta.subtask_check`) | with ``subtask_check``, plays the robot's next subtask candidates forward against that partner and commits to one that wins | ``subtask_check`` |
| fallback (:mod:`monta.fallback`) | hands items over a counter when nobody can give way | - |
| executor (:mod:`monta.execute`) | carries out what was decided with the greedy agent's motion | - |

Every part thinks through the game clock (:meth:`monta.memory.Seat.think`): under a real-time
clock a slow part costs ticks, and the robot keeps executing its plan while it thinks. The parts
share the episode's :class:`~monta.memory.Memory` (the commitments under way), never each other.
One :class:`~monta.config.MonTAConfig` says which parts and how; docs/monta.md explains each
setting and its cost.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from baselines.joint import JointPlanner
from monta.config import MonTAConfig, mode_model_path, translate_params
from monta.decide.adapters import AdapterDecider
from monta.decide.learned import LearnedDecider
from monta.decide.simulate import LIVE_HORIZON, SimulateDecider
from monta.execute import Executor
from monta.fallback import Fallback, give_way_cell, handoff_counter, partner_intent
from monta.features.modes import PLAYED
from monta.goals import Goals
from monta.memory import Detour, Handoff, Memory, Override, Seat
from monta.mode_check import CheckConfig
from monta.mode_switch import ModeSwitch
from monta.modules import make
from monta.monitoring import Monitor
from monta.partner_inference import DEFAULT_LIBRARY
from monta.strategy.learned import LearnedStrategy
from monta.strategy.modes import ForwardFirst, ModeStrategy, WorkFirst
from monta.strategy.play import StrategyPlay
from monta.strategy.simulate import SimulatedStrategy, StrategyCheckConfig
from monta.subtask_check import SubtaskCheck
from monta.training.chooser import LearnedChooser, check_chooser_spec, make_chooser
from monta.training.modes import ModeModel, load_mode_model
from overcooked_pz.adaptation.candidates import CounterfactualConfig
from overcooked_pz.layout import Layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState

COUNTERS = (
    "adaptations",
    "subtask_adaptations",
    "path_adaptations",
    "instructions_sent",
    "notices_sent",
    "handoffs",
    "counterfactual_decisions",
)
"""Counted in every episode's record, zero or not."""


def _off(spec: Any) -> bool:
    """Whether a module spec is ``never`` (a string or ``{kind: never}``)."""
    kind = spec.get("kind") if isinstance(spec, Mapping) else spec
    return isinstance(kind, str) and kind == "never"


class MonTA(Policy):
    """Monitor-then-Adapt (see the module docstring); keywords: :class:`~monta.config.MonTAConfig`'s
    fields (``monitor`` may be given first), or ``config=`` a built one (or its fields as a mapping)."""

    name = "monta"

    @staticmethod
    def module_params(params: Mapping[str, Any]) -> dict[str, Any]:
        """The params with the modules MonTA fills in when none is given (the default trio, the
        shipped default monitor), for the guards that check what a learned module saw."""
        return translate_params(params)

    def __init__(
        self,
        monitor: Any = None,
        subtask_adapter: Any = None,
        path_adapter: Any = None,
        *,
        config: MonTAConfig | Mapping[str, Any] | None = None,
        decide: str | None = None,
        strategy: str | None = None,
        allow_oracle: bool = False,
        partner: Any = None,
        monitor_every: int = 1,
        cooldown: int = 4,
        max_wait: int = 12,
        adapt_timeout: int = 30,
        handoff: bool = True,
        patience: int = 3,
        horizon: int = LIVE_HORIZON,
        margin: float = 10.0,
        decide_every: int = 16,
        chooser: Any = None,
        strategy_horizon: int = 400,
        strategy_seeds: int = 3,
        strategy_partner_draws: str | None = None,
        strategy_model: Any = None,
        counterfactual: Any = "auto",
        strategy_check: Any = "auto",
        human_model: str | None = None,
        auto_unstuck: bool = True,
        boltzmann_rationality: float | None = None,
        noise: float = 0.0,
        block_partner: str = "always",
        handoffs: bool = True,
        old_dynamics: bool = False,
        mode_model: Any = None,
        mode_switch: bool | None = None,
        switch_every: int | None = None,
        switch_cooldown: int | None = None,
        max_switches: int | None = None,
        switch_from: int | None = None,
        switch_check: str | None = None,
        check_horizon: int | None = None,
        check_draws: int | None = None,
        check_margin: float | None = None,
        check_window: int | None = None,
        partner_library: list[str] | None = None,
        check_partner: str | None = None,
        first_pick: str | None = None,
        check_state: str | None = None,
        park_hands: str | None = None,
        park_yield: bool | None = None,
        trigger_idle: int | None = None,
        check_alone: bool | None = None,
        check_greedy_draws: int | None = None,
        still_partner_items: int | None = None,
        check_modes: list[str] | None = None,
        subtask_check: bool | None = None,
        subtask_candidates: int | None = None,
        subtask_horizon: int | None = None,
        subtask_draws: int | None = None,
        subtask_margin: float | None = None,
        subtask_shaping: float | None = None,
        subtask_commit: int | None = None,
        subtask_every: int | None = None,
        subtask_beside: list[str] | None = None,
        subtask_confirm: int | None = None,
        subtask_stall: int | None = None,
    ) -> None:
        super().__init__()
        if isinstance(config, Mapping):
            config = MonTAConfig.from_params(config)
        if config is None:
            given = {k: v for k, v in locals().items() if k not in ("self", "config", "__class__")}
            given = {
                k: v for k, v in given.items() if v is not None or k in ("monitor", "subtask_adapter", "path_adapter")
            }
            config = MonTAConfig.from_params(given)
        self.config = config
        self.memory = Memory()
        self.executor = Executor(self.memory, **config.greedy())
        self.goals = Goals(self.executor, self.memory, config.partner_model.follows_instructions)
        self.monitor: Monitor | None = None
        self.decide = self._decide_part(config)
        self.strategy: StrategyPlay | None = None
        self.fallback = (
            Fallback(
                self.goals,
                self.memory,
                patience=config.patience,
                adapt_timeout=config.adapt_timeout,
                cooldown=config.cooldown,
            )
            if config.handoff and config.decide == "adapters"
            else None
        )
        for spec, where in ((config.chooser, "monta.chooser"), (config.strategy_model, "monta.strategy_model")):
            if spec is not None:
                check_chooser_spec(spec, where)
        self._modules: dict[str, Any] | None = None
        self.mode_model: ModeModel | None = None
        path = mode_model_path(config.mode_model) if config.strategy == "modes" else None
        if path is not None:
            self.mode_model = load_mode_model(path)
        self.switch = (
            ModeSwitch(self.mode_model, config.switch_every, config.switch_cooldown, config.max_switches,
                       config.mode_check(), self._work_player, config.switch_from, config.trigger_idle,
                       config.check_alone)
            if self.mode_model is not None and config.mode_switch
            else None
        )
        subtask_config = config.subtask_check_config()
        self.subtasks = (
            SubtaskCheck(subtask_config, self._subtask_robot, config.handoffs, config.switch_from)
            if subtask_config is not None and self.switch is not None
            else None
        )

    # -------------------------------------------------------------- the parts

    def _candidates(self, config: MonTAConfig) -> CounterfactualConfig:
        return CounterfactualConfig(config.horizon, config.partner_model, config.old_dynamics, config.margin)

    def _decide_part(self, config: MonTAConfig) -> AdapterDecider | SimulateDecider | LearnedDecider:
        if config.decide == "simulate":
            return SimulateDecider(self._candidates(config), self.memory, config.decide_every)
        self.monitor = Monitor(None, config.monitor_every)
        if config.decide == "learned":
            return LearnedDecider(self._candidates(config), self.memory, config.decide_every, self.monitor, self.goals)
        return AdapterDecider(
            self.monitor,
            {},
            self.goals,
            self.memory,
            cooldown=config.cooldown,
            max_wait=config.max_wait,
            adapt_timeout=config.adapt_timeout,
        )

    def modules(self) -> dict[str, Any]:
        """The modules this MonTA asks, built on first use (model loads are cached per process):
        the monitor with ``decide: adapters`` or ``learned``, the adapters with ``adapters``."""
        if self._modules is None:
            roles = {"adapters": ("monitor", "subtask_adapter", "path_adapter"), "learned": ("monitor",)}
            used = roles.get(self.config.decide, ())
            self._modules = {role: make(role, getattr(self.config, role)) for role in used}
        return self._modules

    def _strategy_part(self, seed: int) -> StrategyPlay | None:
        """The episode's strategy part: None when off, or when the learned source holds no
        strategy model (then the robot always plays adaptively)."""
        config = self.config
        if config.strategy == "simulate":
            check = StrategyCheckConfig(config.strategy_horizon, config.strategy_seeds, config.strategy_partner_draws)
            delegates = {"plan_oracle": self._plan_oracle_copy, "joint": self._joint_seat}
            source: Any = SimulatedStrategy(
                config.partner_model, check, self._adaptive_copy, config.old_dynamics, delegates
            )
            source.seed = seed
            return StrategyPlay(source, self.memory, config.strategy_horizon, config.park_hands, config.park_yield)
        if config.strategy == "modes":
            assert self.mode_model is not None
            source = self._first_pick(seed)
            return StrategyPlay(source, self.memory, config.strategy_horizon, config.park_hands, config.park_yield)
        if config.strategy == "learned":
            model = self._strategy_source()
            if model is None or model.strategy is None:
                return None
            return StrategyPlay(LearnedStrategy(model), self.memory, config.strategy_horizon, config.park_hands, config.park_yield)
        return None

    def _first_pick(self, seed: int) -> ModeStrategy | WorkFirst | ForwardFirst:
        """``first_pick``: the mode model's pick, work, or forward games at tick 0 over the library."""
        config = self.config
        if config.first_pick == "work":
            return WorkFirst()
        if config.first_pick == "forward":
            check = config.mode_check() or CheckConfig(library=tuple(config.partner_library or DEFAULT_LIBRARY))
            forward = ForwardFirst(check, self._work_player, config.old_dynamics)
            forward.seed = seed
            return forward
        assert self.mode_model is not None
        return ModeStrategy(self.mode_model)

    def _strategy_source(self) -> LearnedChooser | None:
        if self.config.strategy_model is not None:
            return make_chooser(self.config.strategy_model, "monta.strategy_model", player=MonTA)
        if isinstance(self.decide, LearnedDecider):
            return self.decide.chooser
        return make_chooser(self.config.chooser, player=MonTA)

    def _adaptive_copy(self) -> MonTA:
        """A fresh MonTA with the same settings and the strategy off (the check's ``adaptive``)."""
        return type(self)(config=self.config.model_copy(update={"strategy": "none"}))

    def _plan_oracle_copy(self) -> MonTA:
        """MonTA-plan-oracle beside this MonTA-oracle: the same modules in the monitor-and-adapters
        architecture, no simulation, no strategy, and the partner model MonTA-plan-oracle's team
        has (the default: this oracle's ``partner`` is its simulations' model), so the check plays
        exactly what that team plays (the check's ``plan_oracle``)."""
        default_partner = MonTAConfig.model_fields["partner"].default
        update = {"strategy": "none", "decide": "adapters", "partner": default_partner}
        return type(self)(config=self.config.model_copy(update=update))

    def _work_player(self, solo: bool = False) -> Policy:
        """The robot a forward game plays for ``work`` (``solo``: for ``solo``): the executor's
        greedy play, as a policy."""
        return make_policy("greedy", **self.config.greedy(), solo=solo)

    def _subtask_robot(self, memory: Memory) -> Policy:
        """The robot a subtask check's forward game plays: the executor's greedy play (solo while the
        robot plays solo) carrying out the commitment ``memory`` holds."""
        return Executor(memory, **self.config.greedy(), solo=self.executor.solo)

    def _joint_seat(self) -> Policy:
        """The joint planner's player for this seat, its own rollout check off (the strategy check
        compares the trivial strategies already): the check's ``joint``."""
        return JointPlanner(old_dynamics=self.config.old_dynamics, check_horizon=0)

    # -------------------------------------------------------------- episode

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        self.executor.reset(layout, index, seed)
        self.executor.stats = self.stats
        self.stats.counters.setdefault("stuck_steps", 0)
        self.memory.clear()
        self.seat = Seat(layout, index, self.stats, self.send, self.config.old_dynamics)
        modules = self.modules()
        if self.monitor is not None:  # a ``never`` monitor is not asked: it makes (and counts) no calls
            self.monitor.module = None if _off(self.config.monitor) else modules["monitor"]
            self.monitor.reset(self.seat)
        if isinstance(self.decide, AdapterDecider):
            self.decide.adapters = {
                r: modules[r] for r in ("subtask_adapter", "path_adapter") if modules[r] is not None
            }
        if isinstance(self.decide, LearnedDecider):
            self.decide.chooser = make_chooser(self.config.chooser, player=MonTA)
        self.decide.reset(self.seat)
        self.strategy = self._strategy_part(0 if seed is None else seed)
        if self.strategy is not None:
            self.strategy.reset(self.seat)
        if self.switch is not None:
            self.switch.reset(self.seat, 0 if seed is None else seed)
        if self.subtasks is not None and self.switch is not None:
            self.subtasks.reset(self.seat, self.memory, 0 if seed is None else seed, *self.switch.partners)
        if self.fallback is not None:
            self.fallback.reset(self.seat)
        for key in COUNTERS:
            self.stats.counters.setdefault(key, 0)

    # -------------------------------------------------------------- a tick

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        """One tick. The whole-game strategy is asked on the first tick; standing aside or parking
        replaces play, and greedy work (with or without asking the human to wait) skips the
        adaptations; the mode switch may then change the strategy in play (work or park). Otherwise the decide part hears the monitor and decides an adaptation (or
        collects one decided on an earlier tick), the fallback hands an item over when nobody can
        give way, and the executor carries out whatever is committed."""
        self.seat.clock = clock
        self.executor.watch(state)
        if self.strategy is not None:
            self.strategy.step(state)
            if self.switch is not None:
                self.switch.step(state, self.strategy)
            if self.subtasks is not None:
                self.subtasks.step(state, self.strategy.chosen in (PLAYED["work"], PLAYED["solo"]))
            move = self.strategy.move(state)
            if move is not None:
                return move
            self.executor.solo = self.strategy.chosen == PLAYED["solo"]
            if not self.strategy.adaptive:
                return self.executor.act(state, clock)
        self.decide.step(state)
        if self.fallback is not None:
            self.fallback.step(state)
        return self.executor.act(state, clock)

    @property
    def human(self) -> int:
        return 1 - self.index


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
