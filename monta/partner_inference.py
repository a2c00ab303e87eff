"""Online inference of the partner's type: which model of a small library best explains its last ticks.

The mode check (:mod:`monta.mode_check`) plays both modes forward before the mode switch acts,
and a forward game needs a partner. The robot does not know its partner; it knows a few models
of partners (:data:`LIBRARY`: the greedy script, the humanlike members at their fitted pace, half
and double tempo, and on the five classic layouts the behaviour-cloned ``bc`` model, learned from
the 2019 *train* games, never the human proxies' test games). Each member is rebuilt and fed the
game so far (the states, as :func:`~monta.training.mode_data.replayed` does, which brings a paced
member's inner state to where it would be), and on every tick of the last ``window`` the
probability it gave the partner's move is read: a member that sets ``last_probs`` or has
``probabilities(state)`` (humanlike, bc) is scored on its distribution, a deterministic one
(greedy) on its action smoothed by :data:`~overcooked_pz.likeness.EPSILON`, as the likeness
tables score them. The partner's move is not observed, only the next state: every action of the
partner that, with some action of the robot, gives the partner's next cell, facing and held item
counts (:func:`partner_moves`). The member with the highest log-likelihood is the inference.
"""

from __future__ import annotations

import copy
import math
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from monta.training.mode_data import replayed
from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.likeness import EPSILON, act_with_distribution, smoothed
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Policy
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState

LIBRARY: Mapping[str, Mapping[str, Any]] = {
    "greedy": {"name": "greedy"},
    "paced": {"name": "humanlike"},
    "slow": {"name": "humanlike", "params": {"tempo": 0.5}},
    "fast": {"name": "humanlike", "params": {"tempo": 2.0}},
    "bc": {"name": "bc"},
    "stay": {"name": "stay"},
}
"""The partner models the robot knows (``bc`` only where a model learned from train games ships;
``stay``: a partner that idles, as one that stops mid-game does: beside it parking scores nothing)."""
DEFAULT_LIBRARY = ("greedy", "paced", "slow", "fast", "bc")
"""The library a check infers among when none is named (the second stop's, kept as it ran)."""
DETERMINISTIC = ("greedy", "stay")
"""Members whose forward games do not depend on their seed (up to the unstuck rule's rare draws):
one forward game each is enough."""
TAKES_DYNAMICS = ("greedy", "humanlike")
"""Library policies that plan with the rules and must be told which cooking rules are in force."""


def member(name: str, old_dynamics: bool = False) -> Policy:
    """A fresh policy of library member ``name``."""
    spec = LIBRARY[name]
    params = dict(spec.get("params") or {})
    if old_dynamics and spec["name"] in TAKES_DYNAMICS:
        params["old_dynamics"] = True
    return make_policy(str(spec["name"]), **params)


def available(names: Sequence[str], layout: Layout, old_dynamics: bool = False) -> tuple[str, ...]:
    """The members of ``names`` that can play ``layout`` (a ``bc`` model ships for five layouts)."""
    usable = []
    for name in names:
        try:
            member(name, old_dynamics).reset(layout, 1, 0)
        except UserError:
            continue
        usable.append(name)
    return tuple(usable)


def partner_moves(
    layout: Layout, before: OvercookedState, after: OvercookedState, who: int, old_dynamics: bool = False
) -> frozenset[int]:
    """The partner's actions that, with some action of the robot, turn ``before`` into ``after``'s
    partner (cell, facing, held item): what the partner may have pressed."""
    seen = after.players[who]
    moves = set()
    for mine in range(NUM_ACTIONS):
        for theirs in range(NUM_ACTIONS):
            if theirs in moves:
                continue
            joint = [mine, theirs] if who == 1 else [theirs, mine]
            new, _ = step(layout, before, joint, old_dynamics=old_dynamics)
            if new.players[who] == seen:
                moves.add(theirs)
    return frozenset(moves)


def _distribution(policy: Policy, state: OvercookedState) -> tuple[float, ...]:
    """What ``policy`` gives each action at ``state`` (it acts: its inner state moves on), a
    deterministic policy's action smoothed as the likeness tables smooth it."""
    given, action = act_with_distribution(policy, state)
    return tuple(given) if given else smoothed(action, EPSILON)


def replay(
    name: str, layout: Layout, who: int, seed: int, history: Sequence[OvercookedState], old_dynamics: bool = False
) -> Policy:
    """Member ``name`` rebuilt with ``seed`` and fed ``history``: a forward game's partner."""
    policy = replayed(lambda: member(name, old_dynamics), layout, who, seed, history)
    policy.outbox = []
    return policy


class ForwardPartners:
    """Each member's forward-game partners (one per draw seed) fed the game as it goes, so a
    forward game's partner is a copy of one brought up to now (the ticks since the last check)
    instead of a member rebuilt and fed the whole game again (:func:`replay`, whose cost grows
    with the tick). A copy is where :func:`replay` with the same seed and history would be: the
    same member fed the same states in order (``test_partner_inference`` checks the forward
    games' scores are the same); the seeds do not depend on the tick, so they must be fixed when
    the replicas are made."""

    def __init__(self, layout: Layout, who: int, old_dynamics: bool = False) -> None:
        self.layout, self.who, self.old_dynamics = layout, who, old_dynamics
        self._fed: dict[tuple[str, int], tuple[Policy, int]] = {}

    def partner(self, name: str, seed: int, history: Sequence[OvercookedState]) -> Policy:
        """Member ``name`` with ``seed`` as if rebuilt and fed ``history`` (the game so far, oldest
        first, the state now left out): a copy, so the forward game does not move the replica."""
        policy, fed = self._fed.get((name, seed), (None, -1))
        if policy is None:
            policy = member(name, self.old_dynamics)
            policy.reset(self.layout, self.who, seed)
        for state in history:
            if state.timestep > fed:
                policy.act(state, None)
                fed = state.timestep
        policy.outbox = []
        self._fed[(name, seed)] = (policy, fed)
        return copy.deepcopy(policy, {id(self.layout): self.layout})  # the layout is shared, never changed


@dataclass(frozen=True)
class Inference:
    """The likeliest member and every member's log-likelihood (nats over ``ticks`` ticks)."""

    partner: str
    loglik: Mapping[str, float]
    ticks: int

    def posterior(self) -> dict[str, float]:
        """Each member's probability given the window (a uniform prior over the library: before any
        tick is seen, every member weighs the same)."""
        top = max(self.loglik.values())
        weights = {name: math.exp(value - top) for name, value in self.loglik.items()}
        total = sum(weights.values())
        return {name: w / total for name, w in weights.items()}


class PartnerTracker:
    """Each library member fed the game as it goes (so an inference costs the ticks since the last
    one, not the whole game again), with the log-probability it gave each of the partner's last
    ``window`` moves."""

    def __init__(
        self, layout: Layout, who: int, names: Sequence[str], window: int, seed: int = 0, old_dynamics: bool = False
    ) -> None:
        if not names:
            raise ValueError("PartnerTracker: an empty library")
        self.layout, self.who, self.names, self.old_dynamics = layout, who, tuple(names), old_dynamics
        self._members = {name: member(name, old_dynamics) for name in self.names}
        for policy in self._members.values():
            policy.reset(layout, who, seed)
        self._logp: dict[str, deque[float]] = {name: deque(maxlen=window) for name in self.names}
        self._pending: tuple[OvercookedState, dict[str, tuple[float, ...]]] | None = None
        self._fed = -1

    def observe(self, states: Sequence[OvercookedState]) -> None:
        """Feed the states of ``states`` not fed yet, all but the last (the state now: the next
        move at it is not seen yet), scoring each member on the move that followed its last state."""
        for state in states[:-1]:
            if state.timestep > self._fed:
                self._feed(state)
        if states and self._pending is not None:
            self._score(states[-1])

    def _feed(self, state: OvercookedState) -> None:
        if self._pending is not None:
            self._score(state)
        self._pending = (state, {name: _distribution(p, state) for name, p in self._members.items()})
        self._fed = state.timestep

    def _score(self, after: OvercookedState) -> None:
        assert self._pending is not None
        before, probs = self._pending
        if after.timestep != before.timestep + 1:
            return
        moves = partner_moves(self.layout, before, after, self.who, self.old_dynamics)
        if moves:
            for name in self.names:
                self._logp[name].append(math.log(max(1e-12, sum(probs[name][a] for a in moves))))
        self._pending = None if after.timestep > self._fed else self._pending

    def inference(self, last: int | None = None) -> Inference:
        """The likeliest member over the window seen so far (ties: the earlier in the library), or
        over its ``last`` ticks only (an event-triggered check reads the partner since the event)."""
        seen = len(self._logp[self.names[0]])
        keep = seen if last is None else min(seen, last)
        loglik = {name: float(sum(list(self._logp[name])[seen - keep:])) for name in self.names}
        best = max(self.names, key=lambda n: (loglik[n], -self.names.index(n)))
        return Inference(best, loglik, keep)


def infer_partner(
    layout: Layout,
    states: Sequence[OvercookedState],
    who: int,
    names: Sequence[str],
    window: int,
    seed: int = 0,
    old_dynamics: bool = False,
) -> Inference:
    """The member of ``names`` likeliest to have played seat ``who``'s moves over the last ``window``
    transitions of ``states`` (the game so far, oldest first; see the module docstring)."""
    tracker = PartnerTracker(layout, who, names, window, seed, old_dynamics)
    tracker.observe(states)
    return tracker.inference()


__all__ = ["DEFAULT_LIBRARY", "DETERMINISTIC", "LIBRARY", "ForwardPartners", "Inference", "PartnerTracker", "available",
           "infer_partner", "member", "partner_moves", "replay"]
