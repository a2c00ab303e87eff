"""MonTA-oracle's strategy check: before its first move, play whole games forward and keep the best.

Why: the counterfactual decisions (:mod:`monta.counterfactual_play`) look ``horizon`` ticks ahead
(100 by default), and a string of adaptations that each win over 100 ticks can lose over a game
(measured on monta_01 with a greedy partner, seeds 0-2: 140/160/140 against 184 for two greedy
players). An upper bound must never fall below a trivial strategy, so MonTA-oracle, whose modules
know the partner's model, also checks the strategies the trivial teams play:

* ``adaptive``: MonTA-oracle itself (counterfactual decisions, the check off);
* ``greedy``: the robot works greedily and never adapts (the GA+GA team);
* ``stay``: the robot stands aside all game (stay+GA);
* ``park``: the robot walks out of the partner's work routes and stands there all game
  (park+GA; :func:`~overcooked_pz.tasks.park_cell`: on monta_27 the start cell is the
  partner's chokepoint, so standing there scores 0 and parking 180);
* ``human_wait``: the robot works greedily and asks the human to wait all game (GA+stay), only
  with a partner model that follows instructions.

Each strategy plays ``horizon`` ticks through :func:`overcooked_pz.rules.step` against the partner
model, once per partner seed (``seeds`` of them, drawn from the robot's own seed: the robot knows
the partner's policy, not its random draws), and the robot plays the one with the best mean
score (ties keep the earlier strategy in :data:`STRATEGIES` order, so adaptive play wins a tie).
The same check the centralized joint planner does (:mod:`baselines.joint`), seen from one seat.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Message, Policy, exchange_messages
from overcooked_pz.rules import step
from overcooked_pz.scenarios.counterfactual import WAIT_WORDS, PartnerModel, wait_intent
from overcooked_pz.state import OvercookedState

STRATEGIES = ("adaptive", "greedy", "stay", "park", "human_wait")
"""The strategies the check compares, in tie-break order (adaptive play first)."""


@dataclass(frozen=True)
class StrategyCheckConfig:
    """``horizon``: ticks each strategy is played forward (a game's length); ``seeds``: partner
    seeds each strategy is played with (the score is their mean)."""

    horizon: int = 400
    seeds: int = 3

    @classmethod
    def parse(cls, spec: Any, where: str = "monta.strategy_check") -> StrategyCheckConfig | None:
        """``False``/None: off; ``True``: the defaults; or ``{horizon: 400, seeds: 3}``."""
        if spec is False or spec is None:
            return None
        if spec is True:
            return cls()
        if not isinstance(spec, Mapping):
            raise UserError(f"{where}: expected true, false or {{horizon: 400, seeds: 3}}, got {spec!r}")
        unknown = set(spec) - {"horizon", "seeds"}
        if unknown:
            raise UserError(f"{where}: unknown field(s) {', '.join(sorted(unknown))} (known: horizon, seeds)")
        values = {}
        for key, default in (("horizon", cls.horizon), ("seeds", cls.seeds)):
            value = spec.get(key, default)
            if not isinstance(value, int) or isinstance(value, bool) or value < 1:
                raise UserError(f"{where}.{key}: expected a whole number >= 1, got {value!r}")
            values[key] = value
        return cls(**values)


@dataclass(frozen=True)
class StrategyScores:
    """The check's outcome: the chosen strategy and each strategy's mean score."""

    best: str
    scores: Mapping[str, float]


def wait_message(robot: int, ticks: int, timestep: int) -> Message:
    """The request the ``human_wait`` strategy sends (and renews every ``ticks`` ticks)."""
    return Message(robot, WAIT_WORDS, "instruction", wait_intent(ticks), timestep)


def strategies_for(partner: PartnerModel) -> tuple[str, ...]:
    """The strategies worth checking against ``partner`` (asking to wait needs a listener)."""
    return tuple(s for s in STRATEGIES if s != "human_wait" or partner.follows_instructions)


def play_forward(
    layout: Layout,
    state: OvercookedState,
    robot: Policy,
    partner: Policy,
    robot_index: int,
    horizon: int,
    old_dynamics: bool,
    wait_every: int | None = None,
) -> float:
    """The team's score over ``horizon`` ticks from ``state``, messages delivered each tick as the
    runner does; ``wait_every``: the robot asks the partner to wait that often (``human_wait``)."""
    human = 1 - robot_index
    players = [robot, partner] if robot_index == 0 else [partner, robot]
    score, s = 0.0, state
    start = state.timestep
    for _ in range(horizon):
        if wait_every is not None and (s.timestep - start) % wait_every == 0:
            partner.receive(wait_message(robot_index, wait_every, s.timestep))
        actions = [0, 0]
        actions[robot_index], actions[human] = robot.act(s, None), partner.act(s, None)
        exchange_messages(players)
        s, info = step(layout, s, actions, old_dynamics=old_dynamics, with_events=False)
        score += sum(info.sparse_by_agent)
    return score


def check_strategies(
    layout: Layout,
    state: OvercookedState,
    robot_index: int,
    partner: PartnerModel,
    config: StrategyCheckConfig,
    adaptive: Callable[[], Policy],
    robot_seed: int,
    old_dynamics: bool = False,
) -> StrategyScores:
    """Play every strategy of :func:`strategies_for` forward (see the module docstring).
    ``adaptive`` builds a fresh adaptive robot (MonTA-oracle with the check off)."""
    scores: dict[str, float] = {}
    for name in strategies_for(partner):
        total = 0.0
        for k in range(config.seeds):
            if name == "adaptive":
                robot = adaptive()
            elif name in ("stay", "park"):
                robot = make_policy(name)
            else:
                robot = make_policy("greedy", old_dynamics=old_dynamics)
            robot.reset(layout, robot_index, robot_seed)
            human = make_policy(partner.name, **dict(partner.params))
            human.reset(layout, 1 - robot_index, 7919 * (robot_seed + 1) + k)
            every = config.horizon if name == "human_wait" else None
            total += play_forward(layout, state, robot, human, robot_index, config.horizon, old_dynamics, every)
        scores[name] = total / config.seeds
    best = max(scores, key=lambda n: (scores[n], -STRATEGIES.index(n)))
    return StrategyScores(best, scores)


__all__ = [
    "STRATEGIES",
    "StrategyCheckConfig",
    "StrategyScores",
    "check_strategies",
    "play_forward",
    "strategies_for",
    "wait_message",
]
