"""Human-likeness of a partner: how close a policy's choices are to what people did in the 2019
games (:mod:`overcooked_pz.human_data`), tick by tick from the recorded states.

For every recorded tick the policy (reset at the game's start for the person's seat, then fed the
recorded states in order) is asked for its action in the state the person acted in, and compared
with the person's action. What is compared is the policy's *distribution* over the six actions:

- a policy that sets ``last_probs`` (six probabilities) in :meth:`~overcooked_pz.policy.Policy.act`
  (``random``, ``humanlike``), or has ``probabilities(state)`` giving the distribution its next
  act draws from without acting (the BC models, :mod:`baselines.bc`), is scored on it;
- any other policy is taken as deterministic: its action gets ``1 - epsilon`` plus ``epsilon / 6``
  spread over all six (:data:`EPSILON`, stated in every table), so one miss is not ``-inf``.

Metrics, each per (game, seat) and then averaged over those units with a seeded bootstrap 95%
interval (:func:`overcooked_pz.harness.intervals.bootstrap_interval`; ticks within a game are not
independent, so the unit is the game seat): ``ll`` (mean log-likelihood of the person's action,
nats a tick), ``accuracy`` (probability of the person's action: the expected accuracy of a draw; unsmoothed),
``move_accuracy`` (the same on ticks where the person moved), ``stay`` (probability of staying),
``noop_interact`` (of the interact probability, the share where interacting changes nothing),
``blocked`` (of the move probability, the share that walks into the partner's cell), and
``score400`` (the policy paired with itself, or a named pair, played from each game's start state
for 400 ticks under the 2019 rules, one seed a game; unit: the game), beside the people's own
``stay``/``noop_interact``/``blocked`` and their first 400 ticks' score.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.clock import ClockSpec, make_clock
from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, DIRECTIONS, NUM_ACTIONS
from overcooked_pz.errors import UserError
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.human_data import HumanGame
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Policy, exchange_messages
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState

log = logging.getLogger(__name__)

EPSILON = 0.05
"""Smoothing of deterministic policies: the chosen action ``1 - EPSILON + EPSILON/6``, others ``EPSILON/6``."""
SCORE_TICKS = 400
"""The published horizon: pairs are played, and people's games cut, to this many ticks."""
METRICS = ("ll", "accuracy", "move_accuracy", "stay", "noop_interact", "blocked", "score400")
MOVES = tuple(range(len(DIRECTIONS)))
"""Action indices 0..3 are the moves (N, S, E, W)."""

PolicyFactory = Callable[[], Policy]


@dataclass(frozen=True)
class Estimate:
    """A mean over units with its 95% bootstrap interval and the number of units."""

    mean: float
    lo: float
    hi: float
    n: int

    @classmethod
    def of(cls, values: Sequence[float], seed: int = 0) -> Estimate | None:
        xs = [v for v in values if not math.isnan(v)]
        if not xs:
            return None
        lo, hi = bootstrap_interval(xs, seed=seed)
        return cls(sum(xs) / len(xs), lo, hi, len(xs))

    def text(self, digits: int = 3) -> str:
        return f"{self.mean:.{digits}f} [{self.lo:.{digits}f}, {self.hi:.{digits}f}] ({self.n})"


@dataclass(frozen=True)
class LikenessRow:
    """One row of the table: a partner (or a trivial predictor, or the people) on one layout."""

    label: str
    layout: str
    split: str
    metrics: dict[str, Estimate | None]
    ticks: int = 0
    note: str = ""


# ----------------------------------------------------------------------------- facts of a tick
@dataclass(frozen=True)
class TickFacts:
    """What an action would do in a recorded state, per seat: whether interacting changes nothing,
    and which moves walk into the partner's cell (computed once per game, shared by all rows)."""

    noop_interact: tuple[bool, ...]
    blocked: tuple[tuple[bool, ...], ...]


def state_facts(layout: Layout, state: OvercookedState) -> TickFacts:
    """:class:`TickFacts` of one state (2019 rules): interacting is a no-op when it changes neither
    the objects nor what the player holds; a move is blocked when it walks into another player."""
    n = len(state.players)
    idle, _ = step(layout, state, [ACTION_STAY] * n, old_dynamics=True, with_events=False)
    noop, blocked = [], []
    for seat, me in enumerate(state.players):
        joint = [ACTION_STAY] * n
        joint[seat] = ACTION_INTERACT
        after, _ = step(layout, state, joint, old_dynamics=True, with_events=False)
        noop.append(after.objects == idle.objects and after.players[seat].held == me.held)
        others = {p.position for i, p in enumerate(state.players) if i != seat}
        blocked.append(tuple(layout.moves[(me.position, d)] in others for d in DIRECTIONS))
    return TickFacts(tuple(noop), tuple(blocked))


def tick_facts(game: HumanGame) -> list[TickFacts]:
    """:func:`state_facts` of every recorded tick of ``game``."""
    return [state_facts(game.kitchen, state) for state in game.states[: game.ticks]]


@dataclass
class _Unit:
    """Running sums of one (game, seat)."""

    ll: float = 0.0
    acc: float = 0.0
    ticks: int = 0
    move_acc: float = 0.0
    move_ticks: int = 0
    stay: float = 0.0
    interact: float = 0.0
    noop: float = 0.0
    move: float = 0.0
    blocked: float = 0.0
    scored: bool = True

    def add(self, probs: Sequence[float], does: Sequence[float], human: int, facts: TickFacts, seat: int) -> None:
        """One tick: ``probs`` (smoothed when deterministic) scores the likelihood, ``does`` (what
        the policy really draws from) the accuracy and the behaviour shares."""
        p = probs[human]
        self.ll += math.log(p) if p > 0 else -math.inf
        self.acc += does[human]
        self.ticks += 1
        if human in MOVES:
            self.move_acc += does[human]
            self.move_ticks += 1
        self.stay += does[ACTION_STAY]
        self.interact += does[ACTION_INTERACT]
        self.noop += does[ACTION_INTERACT] * facts.noop_interact[seat]
        self.move += sum(does[a] for a in MOVES)
        self.blocked += sum(does[a] for a in MOVES if facts.blocked[seat][a])

    def values(self) -> dict[str, float]:
        nan = math.nan
        return {
            "ll": self.ll / self.ticks if self.scored and self.ticks else nan,
            "accuracy": self.acc / self.ticks if self.scored and self.ticks else nan,
            "move_accuracy": self.move_acc / self.move_ticks if self.scored and self.move_ticks else nan,
            "stay": self.stay / self.ticks if self.ticks else nan,
            "noop_interact": self.noop / self.interact if self.interact > 0 else nan,
            "blocked": self.blocked / self.move if self.move > 0 else nan,
        }


def smoothed(action: int, epsilon: float = EPSILON) -> tuple[float, ...]:
    """A deterministic choice as a distribution (see :data:`EPSILON`)."""
    return tuple((1 - epsilon if a == action else 0.0) + epsilon / NUM_ACTIONS for a in range(NUM_ACTIONS))


def one_hot(action: int) -> tuple[float, ...]:
    return tuple(1.0 if a == action else 0.0 for a in range(NUM_ACTIONS))


def act_with_distribution(policy: Policy, state: OvercookedState, clock: Any = None) -> tuple[Sequence[float] | None, int]:
    """``policy`` acts at ``state`` (its inner state moves on, its messages are dropped); the
    distribution it gave its action (``last_probs``, else ``probabilities(state)`` asked first;
    None for a deterministic policy) and the action."""
    ahead = getattr(policy, "probabilities", None)
    before = tuple(float(p) for p in ahead(state)) if callable(ahead) else None
    action = int(policy.act(state, clock))
    policy.outbox = []  # nobody reads messages in a recorded or an imagined game
    return getattr(policy, "last_probs", None) or before, action


# ----------------------------------------------------------------------------- what is scored
@dataclass(frozen=True)
class Predictor:
    """A row's source of distributions: a policy (``make``), ``repeat`` (the person's previous
    action, smoothed), or ``human`` (the person's own action: the reference row)."""

    label: str
    make: PolicyFactory | None = None
    kind: str = "policy"
    pair: tuple[PolicyFactory, PolicyFactory] | None = None
    """The two policies played out for ``score400`` (default: ``make`` with itself)."""


def _game_seed(game: HumanGame, seat: int, seed: int) -> int:
    return seed * 1000 + sum(map(ord, game.game_id)) % 997 * 2 + seat


def _units(
    predictor: Predictor, game: HumanGame, facts: Sequence[TickFacts], epsilon: float, seed: int
) -> list[_Unit]:
    units = []
    for seat in range(len(game.actions[0])):
        unit = _Unit(scored=predictor.kind != "human")
        policy = None
        clock = None
        if predictor.kind == "policy":
            assert predictor.make is not None
            policy = predictor.make()
            policy.reset(game.kitchen, seat, seed=_game_seed(game, seat, seed))
            if game.game_id in getattr(policy, "trained_games", ()):
                raise UserError(f"{predictor.label}: learned from {game.game_id}; score it on the other split")
            clock = make_clock(ClockSpec(), policy.stats)
        previous = ACTION_STAY
        for t, state in enumerate(game.states[: game.ticks]):
            human = game.actions[t][seat]
            if policy is not None:
                given, action = act_with_distribution(policy, state, clock)
                probs, does = (given, given) if given else (smoothed(action, epsilon), one_hot(action))
                assert clock is not None
                clock.advance()
            elif predictor.kind == "repeat":
                probs, does = smoothed(previous, epsilon), one_hot(previous)
            else:
                probs = does = one_hot(human)
            unit.add(probs, does, human, facts[t], seat)
            previous = human
        if policy is not None:
            policy.close()
        units.append(unit)
    return units


def play_from_start(
    makers: tuple[PolicyFactory, PolicyFactory], game: HumanGame, ticks: int = SCORE_TICKS, seed: int = 0
) -> float:
    """The score of two policies played from ``game``'s recorded start for ``ticks`` ticks (2019 rules)."""
    layout = game.kitchen
    policies = [make() for make in makers]
    clocks = []
    for i, policy in enumerate(policies):
        policy.reset(layout, i, seed=_game_seed(game, i, seed))
        clocks.append(make_clock(ClockSpec(), policy.stats))
    state = game.start
    score = 0.0
    try:
        for _ in range(ticks):
            actions = [int(p.act(state, c)) for p, c in zip(policies, clocks)]
            exchange_messages(policies)
            state, info = step(layout, state, actions, old_dynamics=True, with_events=False)
            score += info.sparse
            for clock in clocks:
                clock.advance()
    finally:
        for policy in policies:
            policy.close()
    return score


@dataclass
class FactsCache:
    """Tick facts by game id, computed on first use (one per command run, not global)."""

    facts: dict[str, list[TickFacts]] = field(default_factory=dict)

    def get(self, game: HumanGame) -> list[TickFacts]:
        if game.game_id not in self.facts:
            self.facts[game.game_id] = tick_facts(game)
        return self.facts[game.game_id]


def score_row(
    predictor: Predictor,
    games: Sequence[HumanGame],
    split: str,
    epsilon: float = EPSILON,
    seed: int = 0,
    cache: FactsCache | None = None,
    play: bool = True,
    on_game: Callable[[], None] | None = None,
) -> LikenessRow:
    """One :class:`LikenessRow` of ``predictor`` on ``games`` (all of one layout)."""
    if not games:
        raise ValueError("score_row needs games")
    cache = cache or FactsCache()
    values: dict[str, list[float]] = {m: [] for m in METRICS}
    ticks = 0
    for game in games:
        for unit in _units(predictor, game, cache.get(game), epsilon, seed):
            ticks += unit.ticks
            for key, value in unit.values().items():
                values[key].append(value)
        if predictor.kind == "human":
            values["score400"].append(float(game.score_until(SCORE_TICKS)))
        elif play and (predictor.pair is not None or predictor.make is not None):
            pair = predictor.pair or (predictor.make, predictor.make)
            values["score400"].append(play_from_start(pair, game, seed=seed))  # type: ignore[arg-type]
        if on_game is not None:
            on_game()
    metrics = {m: Estimate.of(v, seed) for m, v in values.items()}
    return LikenessRow(predictor.label, games[0].layout, split, metrics, ticks)


def pair_row(
    label: str, pair: tuple[PolicyFactory, PolicyFactory], games: Sequence[HumanGame], split: str, seed: int = 0
) -> LikenessRow:
    """A row with only ``score400``: two different policies played out together (e.g. BC + proxy)."""
    scores = [play_from_start(pair, g, seed=seed) for g in games]
    metrics: dict[str, Estimate | None] = {m: None for m in METRICS}
    metrics["score400"] = Estimate.of(scores, seed)
    return LikenessRow(label, games[0].layout, split, metrics)


def layouts_of(games: Iterable[HumanGame]) -> list[str]:
    return list(dict.fromkeys(g.layout for g in games))


__all__ = [
    "EPSILON",
    "act_with_distribution",
    "METRICS",
    "SCORE_TICKS",
    "Estimate",
    "FactsCache",
    "LikenessRow",
    "Predictor",
    "TickFacts",
    "pair_row",
    "play_from_start",
    "score_row",
    "smoothed",
    "state_facts",
    "tick_facts",
]
