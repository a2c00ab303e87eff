"""``strategy: simulate``: MonTA-oracle's strategy check, whole games played forward before the first move.

Why: the counterfactual decisions (:mod:`monta.decide.simulate`) look ``horizon`` ticks ahead
(100 by default), and a string of adaptations that each win over 100 ticks can lose over a game
(measured on monta_01 with a greedy partner, seeds 0-2: 140/160/140 against 184 for two greedy
players). An upper bound must never fall below a trivial strategy, so MonTA-oracle, whose modules
know the partner's model, also checks the strategies the trivial teams play:

* ``adaptive``: this MonTA itself, with the strategy off;
* ``greedy``: the robot works greedily and never adapts (the GA+GA team);
* ``stay``: the robot stands aside all game (stay+GA);
* ``park``: the robot walks out of the partner's work routes and stands there all game
  (park+GA; :func:`~overcooked_pz.tasks.park_cell`: on monta_27 the start cell is the
  partner's chokepoint, so standing there scores 0 and parking 180);
* ``human_wait``: the robot works greedily and asks the human to wait all game (GA+stay), only
  with a partner model that follows instructions;
* ``plan_oracle`` and ``joint`` (MonTA-oracle's own check only, :data:`ORACLE_STRATEGIES`): the
  robot plays what MonTA-plan-oracle (the same oracle modules, no simulation) or the joint planner
  (:class:`~baselines.joint.JointPlanner`, its joint assignment for this seat) would play all game,
  so the ceiling is never below the plan-oracle nor below the joint planner's moves for its seat.

Each strategy plays ``horizon`` ticks (:func:`overcooked_pz.rollout.best_strategy`, the check the
joint planner runs too) against the partner model, once per partner seed, and the robot plays the
one with the best mean score (ties keep the earlier strategy in :data:`STRATEGIES` order, so
adaptive play wins a tie). Asked through the clock as module ``strategy_check``. Whose seeds:

* ``partner_draws: unknown`` (the default): ``seeds`` of them, drawn from the robot's own seed;
  the robot knows the partner's policy, not its random draws, so on a given seed a strategy the
  check ranked second can still score more (ceiling_low_004: adaptive play 186.7 over 3 check
  seeds, 180 on the evaluated ones, where the plan-oracle scored 200);
* ``partner_draws: known``: one game, the partner seeded as the runner seeds it
  (:func:`~overcooked_pz.harness.runner.teammate_seed`). Under a paused clock the game the check
  plays for the chosen strategy is then the game the robot plays, so the robot scores the best of
  its strategies on every seed: at least each trivial team's, the plan-oracle's and the joint
  planner's moves for its seat. This is the ceiling (a clairvoyant partner model), and it costs
  one game a strategy instead of ``seeds``; the robot then replays the check's game of its pick
  move for move (:class:`~monta.strategy.play.StrategyPlay`) instead of computing it again, and
  plays live from the first tick the kitchen differs from that game (a real-time clock, say).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from overcooked_pz.adaptation.candidates import WAIT_WORDS, PartnerModel, wait_intent
from overcooked_pz.harness.runner import teammate_seed
from overcooked_pz.layout import Layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Message, Policy
from overcooked_pz.rollout import Rollout, StrategyScores, Team, best_strategy, rollout
from overcooked_pz.state import OvercookedState

STRATEGIES = ("adaptive", "greedy", "stay", "park", "human_wait")
"""The strategies the check compares, in tie-break order (adaptive play first); the learned
strategy models are trained on these."""

ORACLE_STRATEGIES = ("plan_oracle", "joint")
"""Whole-game delegates MonTA-oracle's check compares too (after :data:`STRATEGIES` in tie-break
order): the robot hands every move to that player (see the module docstring)."""

Delegates = Mapping[str, Callable[[], Policy]]
"""Builders of a fresh robot player per delegate strategy (``plan_oracle``, ``joint``)."""


PARTNER_DRAWS = ("unknown", "known")
"""Whether the check knows the partner's random draws (see the module docstring)."""


@dataclass(frozen=True)
class StrategyCheckConfig:
    """``horizon``: ticks each strategy is played forward (a game's length); ``seeds``: partner
    seeds each strategy is played with (the score is their mean); ``partner_draws``: ``known``
    plays the partner once with its real seed instead (``seeds`` is then not used)."""

    horizon: int = 400
    seeds: int = 3
    partner_draws: str = "unknown"

    @property
    def replays(self) -> bool:
        """Whether the robot replays the game the check played for its pick (known draws: that
        game is the one the robot is about to play, so playing it again would only cost time)."""
        return self.partner_draws == "known"

    @property
    def games(self) -> int:
        """Games each strategy is played."""
        return 1 if self.partner_draws == "known" else self.seeds

    def partner_seed(self, robot_seed: int, robot_index: int, k: int) -> int:
        """The partner's seed in the check's ``k``-th game of a strategy."""
        if self.partner_draws == "known":
            return teammate_seed(robot_seed, robot_index)
        return 7919 * (robot_seed + 1) + k


def wait_message(robot: int, ticks: int, timestep: int) -> Message:
    """The request the ``human_wait`` strategy sends (and renews every ``ticks`` ticks)."""
    return Message(robot, WAIT_WORDS, "instruction", wait_intent(ticks), timestep)


def strategies_for(partner: PartnerModel) -> tuple[str, ...]:
    """The strategies worth checking against ``partner`` (asking to wait needs a listener)."""
    return tuple(s for s in STRATEGIES if s != "human_wait" or partner.follows_instructions)


def _asks_to_wait(partner: Policy, robot_index: int, every: int, start: int) -> Callable[[OvercookedState], None]:
    def before(s: OvercookedState) -> None:
        if (s.timestep - start) % every == 0:
            partner.receive(wait_message(robot_index, every, s.timestep))

    return before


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
    before = None if wait_every is None else _asks_to_wait(partner, robot_index, wait_every, state.timestep)
    return forward_game(layout, state, robot, partner, robot_index, horizon, old_dynamics, before).score


def forward_game(
    layout: Layout,
    state: OvercookedState,
    robot: Policy,
    partner: Policy,
    robot_index: int,
    horizon: int,
    old_dynamics: bool,
    before: Callable[[OvercookedState], None] | None = None,
) -> Rollout:
    """:func:`play_forward`'s game itself (its final state too, for a shaped value);
    ``before(state)`` runs at the start of each tick (a forward robot's commitment expiring, say)."""
    players = [robot, partner] if robot_index == 0 else [partner, robot]
    return rollout(layout, state, players, horizon, old_dynamics=old_dynamics, before=before)


def check_strategies(
    layout: Layout,
    state: OvercookedState,
    robot_index: int,
    partner: PartnerModel,
    config: StrategyCheckConfig,
    adaptive: Callable[[], Policy],
    robot_seed: int,
    old_dynamics: bool = False,
    delegates: Delegates | None = None,
) -> StrategyScores:
    """Play every strategy of :func:`strategies_for` forward, then each of ``delegates`` (see the
    module docstring). ``adaptive`` builds a fresh adaptive robot (this MonTA with the strategy off)."""
    delegates = delegates or {}

    def team(name: str, k: int) -> Team:
        if name in delegates:
            robot = delegates[name]()
        elif name == "adaptive":
            robot = adaptive()
        elif name in ("stay", "park"):
            robot = make_policy(name)
        else:
            robot = make_policy("greedy", old_dynamics=old_dynamics)
        robot.reset(layout, robot_index, robot_seed)
        human = make_policy(partner.name, **dict(partner.params))
        human.reset(layout, 1 - robot_index, config.partner_seed(robot_seed, robot_index, k))
        players = [robot, human] if robot_index == 0 else [human, robot]
        before = _asks_to_wait(human, robot_index, config.horizon, state.timestep) if name == "human_wait" else None
        return Team(players, before, robot)

    names = strategies_for(partner) + tuple(delegates)
    return best_strategy(
        layout, state, names, team, config.horizon, seeds=config.games, old_dynamics=old_dynamics, record=config.replays
    )


class SimulatedStrategy:
    """Checks by playing forward (see the module docstring): ``adaptive`` builds this MonTA with
    the strategy off; ``delegates`` the whole-game players of :data:`ORACLE_STRATEGIES` (the
    strategy part plays the one picked, seeded with ``seed``, the robot's own, as the check did).
    ``listens`` is not used: the oracle knows its partner model."""

    module = "strategy_check"
    predicted = False

    def __init__(
        self,
        partner: PartnerModel,
        config: StrategyCheckConfig,
        adaptive: Callable[[], Policy],
        old_dynamics: bool,
        delegates: Delegates | None = None,
    ) -> None:
        self.partner = partner
        self.config = config
        self.adaptive = adaptive
        self.old_dynamics = old_dynamics
        self.delegates: Delegates = dict(delegates or {})
        self.seed = 0

    def pick(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores:
        return check_strategies(
            layout, state, robot, self.partner, self.config, self.adaptive, self.seed, self.old_dynamics, self.delegates
        )


__all__ = [
    "ORACLE_STRATEGIES",
    "PARTNER_DRAWS",
    "STRATEGIES",
    "Delegates",
    "SimulatedStrategy",
    "StrategyCheckConfig",
    "StrategyScores",
    "check_strategies",
    "forward_game",
    "play_forward",
    "strategies_for",
    "wait_message",
]
