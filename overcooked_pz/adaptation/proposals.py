"""Turning a chosen candidate into a proposal, and the trivial choosers every table must beat.

An adapter that picks from the lists of :mod:`~overcooked_pz.adaptation.views` (numbered
subtasks, give-way plans) ends with "side X changes to candidate Y"; :func:`subtask_proposal`
and :func:`path_proposal` make the proposal, instruction and intent of that choice, the same for
a language model and for the baselines here. The trivial choosers decide nothing: they take the
first, last or a random listed candidate, the one nearest its agent, or always let the robot
(``self``) or always the human (``other``) change. Candidate lists are in a seeded random order,
so "first" is not "cheapest". ``never`` proposes nothing (the no-coordination baseline).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Mapping, Sequence
from types import MappingProxyType
from typing import Any

from overcooked_pz.adaptation.frame import Situation
from overcooked_pz.adaptation.interfaces import ModuleConfigError, PathProposal, SubtaskProposal
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.adaptation.views import ORDER_SEED, path_candidates, situation_key, subtask_options
from overcooked_pz.planning import distances
from overcooked_pz.tasks import Subtask, interact_cost

RULES = ("first", "last", "random", "nearest", "self", "other")
"""The trivial choosers (config ``kind`` names of both adapter roles), and ``never``."""
ADAPTER_ROLES = ("subtask_adapter", "path_adapter")


def subtask_proposal(situation: Situation, side: str, subtask: Subtask, **extra: Any) -> SubtaskProposal:
    """The proposal, instruction and intent of "``side`` (robot/human) changes to ``subtask``"."""
    s = situation
    adapting = "robot" if side == "robot" else "human"
    agent = s.robot if adapting == "robot" else s.human
    instruction = oracle.subtask_instruction(adapting, subtask, s.state.players[agent].held)
    intent = oracle.subtask_intent(adapting, subtask)
    if adapting == "robot":
        return SubtaskProposal(subtask, None, instruction, intent, **extra)
    return SubtaskProposal(s.goals[s.robot], subtask, instruction, intent, **extra)


def path_proposal(option: oracle.Option, **extra: Any) -> PathProposal:
    """The proposal of one listed give-way plan."""
    return PathProposal(option.adapting, option.temp_cell, option.instruction, option.intent, **extra)


def subtask_candidates(situation: Situation, seed: int = ORDER_SEED) -> list[tuple[str, Subtask]]:
    """Every listed (side, subtask): the robot's list, then the human's, as the view numbers them."""
    mine, theirs = subtask_options(situation, seed)
    return [("robot", g) for g in mine] + [("human", g) for g in theirs]


def _pick(rule: str, items: Sequence[Any], sides: Sequence[str], cost: Sequence[float], rng: random.Random) -> int:
    """Index of the item a trivial ``rule`` takes (-1: none fits)."""
    if not items:
        return -1
    if rule == "first":
        return 0
    if rule == "last":
        return len(items) - 1
    if rule == "random":
        return rng.randrange(len(items))
    if rule == "nearest":
        return min(range(len(items)), key=lambda k: (cost[k], k))
    side = "robot" if rule == "self" else "human"
    return next((k for k, s in enumerate(sides) if s == side), -1)


def _check(rule: str) -> str:
    if rule not in RULES:
        raise ModuleConfigError(f"trivial chooser: unknown rule {rule!r} (known: {', '.join(RULES)})")
    return rule


class TrivialSubtaskAdapter:
    """Changes the goal of the side and to the subtask a trivial ``rule`` picks from the list."""

    protocol = "options"

    def __init__(self, rule: str = "first", seed: int = 0, order_seed: int = ORDER_SEED) -> None:
        self.rule, self.seed, self.order_seed = _check(rule), seed, order_seed

    def propose(self, situation: Situation) -> SubtaskProposal:
        s = situation
        listed = subtask_candidates(s, self.order_seed)
        agent = {"robot": s.robot, "human": s.human}
        cost = [interact_cost(s.layout, s.state.players[agent[side]], g.target) for side, g in listed]
        rng = random.Random(f"{self.seed}:{situation_key(s)}")
        k = _pick(self.rule, listed, [side for side, _ in listed], cost, rng)
        if k < 0:
            return SubtaskProposal(s.goals[s.robot], None, oracle.NO_ADAPTATION, failure=f"{self.rule}: nothing listed")
        side, goal = listed[k]
        return subtask_proposal(s, side, goal, raw_text=f"{self.rule} -> {side} {goal}")


class TrivialPathAdapter:
    """Gives way with the listed plan a trivial ``rule`` picks (``nearest``: the temporary cell
    fewest moves from its agent)."""

    protocol = "options"

    def __init__(self, rule: str = "first", seed: int = 0, order_seed: int = ORDER_SEED) -> None:
        self.rule, self.seed, self.order_seed = _check(rule), seed, order_seed

    def propose(self, situation: Situation) -> PathProposal:
        s = situation
        listed = path_candidates(s, seed=self.order_seed)
        where = {"robot": s.state.players[s.robot].position, "human": s.state.players[s.human].position}
        cost = [float(distances(s.layout, where[o.adapting]).get(o.temp_cell, 1 << 20)) for o in listed]
        rng = random.Random(f"{self.seed}:{situation_key(s)}")
        k = _pick(self.rule, listed, [o.adapting for o in listed], cost, rng)
        if k < 0:
            return PathProposal(None, None, oracle.NO_ADAPTATION, failure=f"{self.rule}: nothing listed")
        return path_proposal(listed[k], raw_text=f"{self.rule} -> {k + 1}")


class NeverSubtaskAdapter:
    """Keeps both goals: the no-coordination baseline (fails every subtask conflict)."""

    protocol = "none"

    def propose(self, situation: Situation) -> SubtaskProposal:
        s = situation
        return SubtaskProposal(s.goals[s.robot], None, oracle.NO_ADAPTATION, failure="never adapts")


class NeverPathAdapter:
    """Never gives way: the no-coordination baseline."""

    protocol = "none"

    def propose(self, situation: Situation) -> PathProposal:
        return PathProposal(None, None, oracle.NO_ADAPTATION, failure="never adapts")


def trivial_factory(role: str, rule: str) -> Callable[..., Any]:
    """A config factory for ``kind: <rule>`` of an adapter role (``seed``/``order_seed`` keywords)."""
    if rule == "never":
        return NeverSubtaskAdapter if role == "subtask_adapter" else NeverPathAdapter
    cls = TrivialSubtaskAdapter if role == "subtask_adapter" else TrivialPathAdapter

    def factory(**params: Any) -> Any:
        return cls(rule, **params)

    factory.__name__ = f"{rule}_chooser"
    return factory


TRIVIAL_KINDS: Mapping[str, Mapping[str, Callable[..., Any]]] = MappingProxyType(
    {role: MappingProxyType({k: trivial_factory(role, k) for k in (*RULES, "never")}) for role in ADAPTER_ROLES}
)
"""Role -> kind -> factory of the baselines, the registry ``evaluate-modules`` adds to
:func:`~overcooked_pz.adaptation.interfaces.make_module` (``kind: first`` ... ``kind: never``)."""
