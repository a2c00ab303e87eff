"""The subtask check: the robot's next subtask played forward against the inferred partner.

Beside people-like partners working all game is the best trivial team on every kitchen, so a
whole-game switch between work, park and solo has nothing to win (the seventh stop: -0.7 [-2.0,
+0.0] beside the human proxies). What the greedy rules miss there is what the partner is about to
do: they count an item the partner *holds* as on its way, never an item it is walking to, so the
robot fetches the onion the partner fetches too, or waits with a dish while the partner plates.
This part is model-predictive control over the robot's next subtask: when the greedy play is
about to pick one (the robot's hands changed, or the greedy pick changed kind), it lists the
candidates (:func:`candidate_subtasks`: the greedy rule's other options by cost, then the cheapest
valid subtask of each other kind), and plays a short forward game per candidate in which the robot
commits to it (:class:`Commitment`, until done, invalid or ``commit`` ticks) and then plays greedy,
against the partner the mode check infers (the same :class:`~monta.partner_inference.PartnerTracker`
and :class:`~monta.partner_inference.ForwardPartners` replicas, the posterior above
:data:`~monta.mode_check.POSTERIOR_FLOOR`, the same partner draws for every candidate: the
differences are paired), and once with plain greedy play (what the robot does anyway). Every
forward game goes through the one rollout (:func:`~monta.strategy.simulate.forward_game`).

A game's value is its score plus ``shaping`` times the kitchen's progress it made
(:func:`progress`: ingredients in pots, soups cooking or plated, dishes in hand), so a 60-tick
game that serves nothing still tells a candidate that fills the pot from one that duplicates the
partner's onion. The robot commits to the best candidate only when it beats greedy play by more
than ``margin``; otherwise it plays greedy (counted as ``subtask_check_stays``). A pick counts as
an adaptation (``adaptations``, ``subtask_check_picks``), a check as ``subtask_checks`` and its
wall time as module ``subtask_check`` (only when made).

Gated like the mode switch: the check needs the mode check's tracker (``switch_check``), it does
nothing while the robot parks, and ``beside`` names the members beside which it may act (the
likeliest member of the inference; None: all).

``stall`` (``subtask_stall``): the monitor's trouble signal. A check is also due once the kitchen has
made no progress (held items and objects unchanged) for ``stall`` ticks since the later of the last
change and the last check, on the *wide* candidates (every valid subtask by cost, the other pot too):
beside ``bc`` on coordination_ring a partner holding a dish stood 160 ticks on the pot's stand cell
while the robot held the onion that pot waited for, and no pick was due (hands and pick unchanged).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from baselines.joint import task_signature
from monta.memory import Memory, Override, Seat
from monta.mode_check import draw_seed, partner_weights
from monta.partner_inference import DETERMINISTIC, ForwardPartners, Inference, PartnerTracker
from monta.strategy.simulate import forward_game
from overcooked_pz.constants import DISH, INGREDIENTS, SOUP
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import interact_cost
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState, Soup
from overcooked_pz.tasks import Subtask, choice_order, greedy_choices, greedy_subtask, subtask_done, valid_subtasks

Robot = Callable[[Memory], Policy]
"""Builds a forward game's robot: the executor's greedy play reading its commitment from ``memory``."""


@dataclass(frozen=True)
class SubtaskCheckConfig:
    """``candidates``: subtasks played forward besides greedy play; ``horizon``: ticks a forward game
    lasts; ``draws``: partner draws per random member (the greedy member: ``greedy_draws``);
    ``margin``: points a candidate must win over greedy play (on the ``confirm`` draws when set); ``shaping``: points per unit of
    :func:`progress`; ``commit``: ticks a commitment lasts at most; ``every``: ticks between
    checks at least; ``beside``: members beside which it acts (None: all)."""

    candidates: int = 3
    horizon: int = 60
    draws: int = 2
    greedy_draws: int = 1
    margin: float = 5.0
    shaping: float = 1.0
    commit: int = 30
    every: int = 4
    beside: tuple[str, ...] | None = None
    stall: int = 0
    """Ticks without progress in the kitchen (:func:`~baselines.joint.task_signature` unchanged) after
    which a check is due as well, on the wide candidates (0: off)."""
    confirm: int = 0
    """Fresh partner draws a winning candidate is played again with (0: off); its gain is then the
    gain on those draws alone (the best of several noisy estimates is biased up)."""


@dataclass(frozen=True)
class SubtaskVerdict:
    """The inferred partner, greedy play's value, each candidate's (paired draws), the best one and
    its gain over greedy play."""

    inference: Inference
    greedy: float
    scores: dict[Subtask, float] = field(default_factory=dict)
    best: Subtask | None = None
    gain: float = 0.0


def progress(state: OvercookedState) -> float:
    """How far the kitchen is towards its next deliveries: an ingredient in a pot or on a plate
    counts 1, a soup cooking or ready 2 more, a plated soup 1 more, a dish or an ingredient in hand
    0.5 (a delivery, 20 points, is worth more than all of it)."""
    total = 0.0
    for obj in state.objects.values():
        if isinstance(obj, Soup):
            total += len(obj.ingredients) + (2 if not obj.is_idle else 0)
    for player in state.players:
        held = player.held
        if isinstance(held, Soup) and held.name == SOUP:
            total += len(held.ingredients) + 3
        elif held is not None and (held.name == DISH or held.name in INGREDIENTS):
            total += 0.5
    return total


def candidate_subtasks(
    layout: Layout,
    state: OvercookedState,
    robot: int,
    k: int,
    old_dynamics: bool = False,
    handoffs: bool = True,
    wide: bool = False,
) -> list[Subtask]:
    """Up to ``k`` subtasks other than the greedy pick: the greedy rule's other options by cost, then
    the cheapest valid subtask of each kind the rule did not offer (a dish while the rule fetches an
    onion, say); drops on a counter only where the rule offers them. ``wide`` (a stalled kitchen):
    then every other valid subtask by cost too (the other pot, when the partner stands at this one)."""
    options = sorted(greedy_choices(layout, state, robot, old_dynamics, handoffs), key=choice_order)
    out = [s for s, _ in options[1:]]
    offered = {s.kind for s, _ in options}
    player = state.players[robot]
    cheapest: dict[str, tuple[float, Subtask]] = {}
    for s in valid_subtasks(layout, state, robot, old_dynamics):
        if s.kind in offered or s.kind == "drop_item" or s.target is None:
            continue
        cost = interact_cost(layout, player, s.target)
        if s.kind not in cheapest or (cost, s.sort_key) < (cheapest[s.kind][0], cheapest[s.kind][1].sort_key):
            cheapest[s.kind] = (cost, s)
    out += [s for c, s in sorted(cheapest.values(), key=lambda c: (c[0], c[1].sort_key)) if c < math.inf]
    if wide:
        pick = options[0][0] if options else None
        rest = [(interact_cost(layout, player, s.target), s) for s in valid_subtasks(layout, state, robot, old_dynamics)
                if s.target is not None and s.kind != "drop_item" and s != pick and s not in out]
        out += [s for c, s in sorted(rest, key=lambda c: (c[0], c[1].sort_key)) if c < math.inf]
    return out[:k]


class Commitment:
    """A robot committed to a subtask (``memory.robot_override``) until it is done, stops being
    valid, or ``until``: the one expiry rule of the live robot and of a forward game's robot."""

    def __init__(self, memory: Memory, layout: Layout, index: int, old_dynamics: bool = False) -> None:
        self.memory, self.layout, self.index, self.old_dynamics = memory, layout, index, old_dynamics
        self._prev: OvercookedState | None = None

    def commit(self, subtask: Subtask, until: int, state: OvercookedState) -> None:
        self.memory.robot_override = Override(subtask, until)
        self._prev = state

    def step(self, state: OvercookedState) -> bool:
        """Drop the commitment that is over at ``state``; whether one is still held."""
        override = self.memory.robot_override
        prev, self._prev = self._prev, state
        if override is None:
            return False
        done = prev is not None and prev.timestep + 1 == state.timestep and subtask_done(
            self.layout, prev, state, self.index, override.subtask)
        if done or state.timestep > override.until or override.subtask not in valid_subtasks(
                self.layout, state, self.index, self.old_dynamics):
            self.memory.robot_override = None
            return False
        return True


def check_subtasks(
    layout: Layout,
    states: Sequence[OvercookedState],
    robot: int,
    config: SubtaskCheckConfig,
    tracker: PartnerTracker,
    forward: ForwardPartners,
    make_robot: Robot,
    seed: int,
    old_dynamics: bool = False,
    handoffs: bool = True,
    wide: bool = False,
) -> SubtaskVerdict:
    """Infer the partner from ``states`` (the game so far, the last one now), then play greedy play
    and each candidate forward against every member of the posterior, the same draws for each (see
    the module docstring)."""
    tracker.observe(states)
    inference = tracker.inference()
    state, history = states[-1], states[:-1]
    candidates = candidate_subtasks(layout, state, robot, config.candidates, old_dynamics, handoffs, wide)
    if not candidates:
        return SubtaskVerdict(inference, 0.0)
    start = progress(state)
    weights = partner_weights(inference, "posterior")

    def values(subtasks: Sequence[Subtask | None], first: int, draws: int) -> dict[Subtask | None, float]:
        """Each of ``subtasks`` (None: greedy play) scored over partner draws ``first`` on (``draws``
        of them; the greedy member ``greedy_draws``, ``stay`` one), weighted over the posterior."""
        out = dict.fromkeys(subtasks, 0.0)
        for name, weight in weights.items():
            n = config.greedy_draws if name == "greedy" else 1 if name in DETERMINISTIC else draws
            for k in range(first, first + n):
                partner_seed = draw_seed(seed, state.timestep, k, "snapshot")
                for subtask in out:
                    out[subtask] += weight * _value(subtask, name, partner_seed) / n
        return out

    def _value(subtask: Subtask | None, name: str, partner_seed: int) -> float:
        memory = Memory()
        player = make_robot(memory)
        player.reset(layout, robot, seed)
        commitment = Commitment(memory, layout, robot, old_dynamics)
        if subtask is not None:
            commitment.commit(subtask, state.timestep + config.commit, state)
        partner = forward.partner(name, partner_seed, history)
        game = forward_game(layout, state, player, partner, robot, config.horizon, old_dynamics, before=commitment.step)
        return game.score + config.shaping * (progress(game.final) - start)

    scores = values([None, *candidates], 0, config.draws)
    greedy = scores.pop(None)
    best = max(candidates, key=lambda s: (scores[s], -candidates.index(s)))
    gain = scores[best] - greedy
    if config.confirm and gain > config.margin:  # fresh draws: the best of several noisy estimates is biased up
        again = values([None, best], max(config.draws, config.greedy_draws), config.confirm)
        gain = again[best] - again[None]
    return SubtaskVerdict(inference, greedy, dict(scores), best, gain)


class SubtaskCheck:
    """The part (see the module docstring). ``make_robot`` builds the forward games' robot (the
    executor's greedy play); :meth:`reset` hands it the mode check's tracker and replicas."""

    module = "subtask_check"

    def __init__(self, config: SubtaskCheckConfig, make_robot: Robot, handoffs: bool = True, start: int = 10) -> None:
        self.config = config
        self.make_robot = make_robot
        self.handoffs = handoffs
        self.start = start
        self.seat: Seat | None = None
        self.seed = 0
        self._tracker: PartnerTracker | None = None
        self._forward: ForwardPartners | None = None
        self._commitment: Commitment | None = None
        self._states: list[OvercookedState] = []
        self._thought: Any = None
        self._asked: OvercookedState | None = None
        self._last_check = -(10**9)
        self._seen: tuple[Any, str | None] | None = None
        self._signature: Any = None
        self._progressed = 0
        self._wide = False

    def reset(
        self, seat: Seat, memory: Memory, seed: int, tracker: PartnerTracker | None, forward: ForwardPartners | None
    ) -> None:
        self.seat, self.seed, self._tracker, self._forward = seat, seed, tracker, forward
        self._commitment = Commitment(memory, seat.layout, seat.index, seat.old_dynamics)
        self._states, self._thought, self._asked, self._last_check, self._seen = [], None, None, -(10**9), None
        self._signature, self._progressed, self._wide = None, 0, False

    @property
    def gated_off(self) -> bool:
        """Whether the check never acts: it has no partner tracker (no mode check to share)."""
        return self._tracker is None or self._forward is None

    def step(self, state: OvercookedState, working: bool) -> None:
        """Remember the state, expire the commitment, and, while the robot works, check a new
        subtask pick (through the clock) and commit to a winning candidate when it lands."""
        seat, commitment = self.seat, self._commitment
        assert seat is not None and commitment is not None
        self._states.append(state)
        signature = task_signature(state)
        if signature != self._signature:
            self._signature, self._progressed = signature, state.timestep
        if not working:
            commitment.memory.robot_override = None
            self._thought = None
            return
        held = commitment.step(state)
        if self.gated_off:
            return
        if self._thought is None and not held and self._due(state):
            self._asked, self._last_check = state, state.timestep
            self._thought = seat.think(self.module, self._check, tuple(self._states), self._wide)
        if self._thought is not None and self._thought.ready:
            thought, self._thought = self._thought, None
            verdict = seat.result(thought, self.module, state)
            if verdict is not None:
                self._adopt(state, verdict)

    def _due(self, state: OvercookedState) -> bool:
        """A new pick is about to be made: the robot's hands changed or the greedy pick changed
        kind since the last tick (at most once every ``every`` ticks, from ``start``)."""
        assert self.seat is not None
        me = state.players[self.seat.index]
        pick = greedy_subtask(self.seat.layout, state, self.seat.index, self.seat.old_dynamics, self.handoffs)
        kind = pick.kind if pick is not None else None
        seen, self._seen = self._seen, (me.held, kind)
        changed = seen is None or seen != (me.held, kind)
        stall = self.config.stall
        self._wide = bool(stall) and state.timestep - max(self._progressed, self._last_check) >= stall
        if state.timestep < self.start or state.timestep - self._last_check < self.config.every:
            return False
        if self._wide:
            self.seat.stats.count("subtask_check_stalls")
        return changed or self._wide

    def _check(self, states: tuple[OvercookedState, ...], wide: bool = False) -> SubtaskVerdict:
        seat = self.seat
        assert seat is not None and self._tracker is not None and self._forward is not None
        return check_subtasks(seat.layout, states, seat.index, self.config, self._tracker, self._forward,
                              self.make_robot, self.seed, seat.old_dynamics, self.handoffs, wide)

    def _adopt(self, state: OvercookedState, verdict: SubtaskVerdict) -> None:
        """Commit to the verdict's best candidate when it wins by more than the margin, beside an
        allowed member, and is still valid now (a real-time verdict lands late)."""
        seat, commitment = self.seat, self._commitment
        assert seat is not None and commitment is not None
        seat.stats.count("subtask_checks")
        beside = self.config.beside
        if verdict.best is None or verdict.gain <= self.config.margin or (
                beside is not None and verdict.inference.partner not in beside):
            seat.stats.count("subtask_check_stays")
            return
        asked = self._asked
        if asked is not None and asked.players[seat.index].held != state.players[seat.index].held:
            seat.stats.count("subtask_check_late")
            return
        if verdict.best not in valid_subtasks(seat.layout, state, seat.index, seat.old_dynamics):
            seat.stats.count("subtask_check_late")
            return
        commitment.commit(verdict.best, state.timestep + self.config.commit, state)
        seat.stats.count("subtask_check_picks")
        seat.stats.count("adaptations")


__all__ = ["Commitment", "SubtaskCheck", "SubtaskCheckConfig", "SubtaskVerdict", "candidate_subtasks",
           "check_subtasks", "progress"]
