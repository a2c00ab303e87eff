"""The one rollout loop: players act on a state, their messages are delivered, the rules step.

Every game the project plays goes through :func:`rollout`: the harness's episodes
(:mod:`overcooked_pz.harness.runner`, with clocks, events and a per-step tally), the whole-game
strategy checks (:func:`best_strategy`, used by MonTA and by the joint planner), the
counterfactual simulation of a candidate adaptation
(:func:`~overcooked_pz.adaptation.labels.counterfactual.simulate`) and the tests. One tick is

1. each player's action, in seat order (``player.act(state, clock)``), checked to be an action;
2. ``deliver(players, tick)``: by default every outbox emptied into the partners' inboxes
   (:func:`~overcooked_pz.policy.exchange_messages`), as the runner does; None: no messages;
3. :func:`~overcooked_pz.rules.step`, then ``on_step(state, actions, new_state, info)`` and each
   clock's ``advance()``.

:func:`best_strategy` plays named strategies forward (several seeds each) and keeps the best mean
score, ties to the earlier strategy: the whole-game check both MonTA-oracle
(:mod:`monta.strategy.simulate`) and the joint planner (:mod:`baselines.joint`) run.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.layout import Layout
from overcooked_pz.policy import exchange_messages
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState


class Player(Protocol):
    """Anything that acts (a :class:`~overcooked_pz.policy.Policy`, or a simulation's stand-in)."""

    def act(self, state: OvercookedState, clock: Any = None) -> int: ...


@dataclass(frozen=True)
class Rollout:
    """A game played forward: the team's score, the final state, and (``record``) the states met
    and the joint actions taken at them."""

    score: float
    final: OvercookedState
    states: tuple[OvercookedState, ...] = ()
    actions: tuple[tuple[int, ...], ...] = ()


def exchange(players: Sequence[Any], tick: int) -> None:
    """The default delivery: every outbox into the partners' inboxes."""
    exchange_messages(players)


def checked_action(action: Any, index: int, name: str) -> int:
    """``action`` as an int, or a RuntimeError naming the player (a policy bug, not bad input)."""
    if isinstance(action, bool) or not hasattr(action, "__index__") or not 0 <= int(action) < NUM_ACTIONS:
        raise RuntimeError(
            f"player {index} ({name}) returned action {action!r}; expected an integer 0..{NUM_ACTIONS - 1}"
        )
    return int(action)


def rollout(
    layout: Layout,
    state: OvercookedState,
    players: Sequence[Player],
    horizon: int,
    *,
    old_dynamics: bool = False,
    clocks: Sequence[Any] | None = None,
    deliver: Callable[[Sequence[Any], int], None] | None = exchange,
    before: Callable[[OvercookedState], None] | None = None,
    on_step: Callable[[OvercookedState, list[int], OvercookedState, Any], None] | None = None,
    with_events: bool = False,
    record: bool = False,
) -> Rollout:
    """Play ``horizon`` ticks from ``state`` (see the module docstring). ``before(state)`` runs at
    the start of each tick (a scripted message, say); ``clocks``: one per player, handed to
    ``act`` and advanced after each step (None: players act without a clock)."""
    s, score = state, 0.0
    states: list[OvercookedState] = []
    actions: list[tuple[int, ...]] = []
    for tick in range(horizon):
        if before is not None:
            before(s)
        if clocks is None:
            joint = [checked_action(p.act(s, None), i, _name(p)) for i, p in enumerate(players)]
        else:
            joint = [checked_action(p.act(s, c), i, _name(p)) for i, (p, c) in enumerate(zip(players, clocks))]
        if deliver is not None:
            deliver(players, tick)
        new, info = step(layout, s, joint, old_dynamics=old_dynamics, with_events=with_events)
        score += sum(info.sparse_by_agent)
        if on_step is not None:
            on_step(s, joint, new, info)
        for clock in clocks or ():
            clock.advance()
        if record:
            states.append(s)
            actions.append(tuple(joint))
        s = new
    return Rollout(score, s, tuple(states), tuple(actions))


def _name(player: Any) -> str:
    return str(getattr(player, "name", type(player).__name__))


@dataclass(frozen=True)
class Team:
    """One seed of one strategy: the players in seat order and an optional per-tick script."""

    players: Sequence[Player]
    before: Callable[[OvercookedState], None] | None = None
    robot: Any = None
    """The checked player (a policy with ``stats``), when its counters should be kept."""


@dataclass(frozen=True)
class StrategyScores:
    """A whole-game check's outcome: the chosen strategy, each strategy's mean score, and the
    chosen strategy's rollout (its last seed's; recorded when the check was asked to)."""

    best: Any
    scores: Mapping[Any, float]
    rollout: Rollout | None = None
    counters: Mapping[str, int] | None = None
    """The chosen strategy's robot's counters in that rollout (when the check keeps them)."""


def best_strategy(
    layout: Layout,
    state: OvercookedState,
    strategies: Sequence[Any],
    team: Callable[[Any, int], Team],
    horizon: int,
    *,
    seeds: int = 1,
    old_dynamics: bool = False,
    deliver: Callable[[Sequence[Any], int], None] | None = exchange,
    record: bool = False,
) -> StrategyScores:
    """Each strategy played ``horizon`` ticks from ``state`` once per seed (``team(strategy, k)``
    builds its players), scored by the mean; the best wins, ties to the earlier strategy."""
    scores: dict[Any, float] = {}
    played: dict[Any, Rollout] = {}
    teams: dict[Any, Team] = {}
    for strategy in strategies:
        total = 0.0
        for k in range(seeds):
            seat = teams[strategy] = team(strategy, k)
            game = rollout(
                layout,
                state,
                seat.players,
                horizon,
                old_dynamics=old_dynamics,
                deliver=deliver,
                before=seat.before,
                record=record,
            )
            total += game.score
            played[strategy] = game
        scores[strategy] = total / seeds
    order = {s: i for i, s in enumerate(strategies)}
    best = max(scores, key=lambda s: (scores[s], -order[s]))
    robot = teams[best].robot
    counters = None if robot is None else dict(robot.stats.counters)
    return StrategyScores(best, scores, played[best], counters)


__all__ = ["Player", "Rollout", "StrategyScores", "Team", "best_strategy", "checked_action", "exchange", "rollout"]
