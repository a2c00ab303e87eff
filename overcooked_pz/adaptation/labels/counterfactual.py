"""Counterfactual labels of a live moment: simulate every candidate adaptation, keep the best.

For a moment of play (layout, state, which player is the robot) each :class:`Candidate` (the
robot keeps working greedily, stays, parks on a pocket cell, gives way to a cell, changes its
subtask; the human is asked to wait or to give way to a cell) is played for ``horizon`` ticks
through the one rollout (:func:`overcooked_pz.rollout.rollout`), the robot by :class:`CandidateController`
(then greedy), the human by the *actual* partner model (a registry policy such as ``greedy`` or
``instructable`` with its compliance) that receives the candidate's message. Team progress is
compared as (reward earned in the horizon, minus the estimated ticks to the next delivery at its
end: recipe-DAG progress). The best candidate is the label; ties keep the earliest candidate in
:data:`CANDIDATE_KINDS` order, so "nothing" wins unless adapting really helps.

The same :class:`CandidateController` plays the chosen candidate in the live MonTA agent, so what
the robot does is what was simulated. :func:`counterfactual_label` is the public entry point
(the live agent and ``scenarios harvest`` both call it).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from overcooked_pz.adaptation.candidates import (
    CANDIDATE_KINDS,
    Candidate,
    CandidateController,
    CounterfactualConfig,
    PartnerModel,
    candidates,
    greedy_route,
    pocket_cells,
    preferred_first,
    wait_intent,
)
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.layout import Layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Message, Policy
from overcooked_pz.rollout import rollout
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import (
    estimate_delivery_time,
    greedy_subtask,
)


@dataclass(frozen=True)
class Outcome:
    """A simulated candidate: reward earned within the horizon and the estimated ticks to the
    next delivery at its end; ``key`` orders outcomes (higher is better)."""

    candidate: Candidate
    reward: float
    remaining: float

    @property
    def key(self) -> tuple[float, float]:
        return (self.reward, -self.remaining)


@dataclass(frozen=True)
class CounterfactualLabel:
    """The best candidate of a moment and every simulated outcome (in candidate order)."""

    best: Candidate
    outcomes: tuple[Outcome, ...]

    @property
    def adapting(self) -> str | None:
        return self.best.adapting

    @property
    def who(self) -> str:
        """The oracle's vocabulary: ``self`` (robot adapts), ``other`` (human), ``none``."""
        return {"robot": "self", "human": "other"}.get(self.best.adapting or "", "none")


# ------------------------------------------------------------------ the robot's side


# ------------------------------------------------------------------ simulation


def simulate(
    layout: Layout,
    state: OvercookedState,
    robot: int,
    candidate: Candidate,
    config: CounterfactualConfig | None = None,
    pending: Message | None = None,
    seed: int = 0,
) -> Outcome:
    """Play ``candidate`` for ``config.horizon`` ticks against the partner model. ``pending``: an
    instruction the real partner is still following (re-delivered unless the candidate sends a
    new one)."""
    config = config or CounterfactualConfig()
    human = 1 - robot
    partner = _partner(config.partner, layout, human, seed)
    greedy = make_policy("greedy", old_dynamics=config.old_dynamics)
    greedy.reset(layout, robot, seed)
    if candidate.adapting == "human":
        partner.receive(Message(robot, candidate.instruction, "instruction", dict(candidate.intent), state.timestep))
    elif pending is not None:
        partner.receive(pending)
    player = _CandidatePlayer(layout, robot, CandidateController(candidate, state.timestep), greedy)
    players = [player, partner] if robot == 0 else [partner, player]
    played = rollout(layout, state, players, config.horizon, old_dynamics=config.old_dynamics, deliver=None)
    reward, s = played.score, played.final
    goals = [greedy_subtask(layout, s, i, config.old_dynamics) for i in range(2)]
    remaining = estimate_delivery_time(layout, s, goals, config.old_dynamics)
    return Outcome(candidate, reward, remaining)


class _CandidatePlayer:
    """The simulated robot: the candidate's controller while it lasts, then greedy work."""

    name = "candidate"

    def __init__(self, layout: Layout, robot: int, controller: CandidateController, greedy: Policy) -> None:
        self.layout, self.robot, self.controller, self.greedy = layout, robot, controller, greedy

    def act(self, state: OvercookedState, clock: Any = None) -> int:
        mine = self.controller.action(self.layout, state, self.robot)
        return self.greedy.act(state, None) if mine is None else mine


def _partner(model: PartnerModel, layout: Layout, index: int, seed: int) -> Policy:
    policy = make_policy(model.name, **dict(model.params))
    policy.reset(layout, index, seed)
    return policy


def counterfactual_label(
    layout: Layout,
    state: OvercookedState,
    robot: int = 0,
    config: CounterfactualConfig | None = None,
    *,
    pending: Message | None = None,
    only: Sequence[Candidate] | None = None,
    prefer: Candidate | None = None,
    seed: int = 0,
) -> CounterfactualLabel:
    """Who adapts and how, by simulation: the candidate with the best outcome (ties: ``prefer``,
    the adaptation already under way, then the first in :data:`CANDIDATE_KINDS` order, so a
    receding-horizon player does not flip back on a tie); a new adaptation that earns no more
    reward than "nothing" must save ``config.margin`` ticks of estimated delivery time. ``only``: simulate these candidates
    instead of :func:`candidates`."""
    config = config or CounterfactualConfig()
    pool = preferred_first(list(only) if only is not None else candidates(layout, state, robot, config), prefer)
    outcomes = tuple(simulate(layout, state, robot, c, config, pending, seed) for c in pool)
    best = outcomes[0]
    for o in outcomes[1:]:
        if o.key > best.key:
            best = o
    nothing = next((o for o in outcomes if o.candidate.kind == "nothing"), None)
    small = nothing is not None and best.reward == nothing.reward and nothing.remaining - best.remaining < config.margin
    if small and best.candidate != prefer:
        best = nothing  # a new adaptation must save at least ``margin`` ticks
    return CounterfactualLabel(best.candidate, outcomes)


# ------------------------------------------------------------------ against the planner's label


@dataclass(frozen=True)
class Agreement:
    """The planner oracle's label of a situation beside the counterfactual one. They agree when
    the same side adapts (the planner's ``both`` agrees with either side) or neither adapts."""

    planner: str
    planner_who: str
    counterfactual: CounterfactualLabel

    @property
    def agree(self) -> bool:
        cf = self.counterfactual.who
        if self.planner_who == "both":
            return cf in ("self", "other")
        return cf == self.planner_who

    def to_dict(self) -> dict[str, Any]:
        """The combined label: the planner's type where both agree, else the counterfactual's."""
        best = self.counterfactual.best
        return {
            "type": self.planner if self.agree else f"counterfactual_{self.counterfactual.who}",
            "agree": self.agree,
            "planner_type": self.planner,
            "counterfactual": str(best),
            "who": self.planner_who if self.agree else self.counterfactual.who,
            "instruction": best.instruction,
            "intent": dict(best.intent),
        }


def compare_with_planner(situation: Any, config: CounterfactualConfig | None = None) -> Agreement:
    """Label a :class:`~overcooked_pz.adaptation.frame.Situation` both ways (the label a harvested
    live moment gets: keep the planner's where both agree)."""
    planned = oracle.label(situation, with_cbs=False)
    who = "none" if planned.conflict is None else (planned.who or "none")
    cf = counterfactual_label(situation.layout, situation.state, situation.robot, config)
    return Agreement(planned.type, who, cf)


__all__ = [
    "Agreement",
    "CANDIDATE_KINDS",
    "Candidate",
    "CandidateController",
    "CounterfactualConfig",
    "CounterfactualLabel",
    "Outcome",
    "PartnerModel",
    "candidates",
    "compare_with_planner",
    "counterfactual_label",
    "greedy_route",
    "pocket_cells",
    "preferred_first",
    "simulate",
    "wait_intent",
]
