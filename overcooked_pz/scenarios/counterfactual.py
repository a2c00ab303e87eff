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

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.constants import ACTION_STAY, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances, plan_to_cell
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Message, Policy
from overcooked_pz.rollout import rollout
from overcooked_pz.scenarios import oracle
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import (
    Subtask,
    estimate_delivery_time,
    greedy_plan,
    greedy_subtask,
    interact_cost,
    subtask_done,
    valid_subtasks,
)

CANDIDATE_KINDS = (
    "nothing",
    "human_wait",
    "robot_stay",
    "robot_park",
    "robot_give_way",
    "human_give_way",
    "robot_subtask",
)
"""Every candidate kind, in tie-break order (the first is the default: no adaptation)."""
ROBOT_KINDS = frozenset({"robot_stay", "robot_park", "robot_give_way", "robot_subtask"})
HUMAN_KINDS = frozenset({"human_wait", "human_give_way"})
GIVE_WAY_WAIT = 6
"""Ticks a robot that gave way waits on its cell before it resumes greedy work."""
POCKETS = 2
"""Pocket cells tried per agent (the nearest ones off the partner's greedy path)."""
SUBTASKS = 2
"""Alternative robot subtasks tried (the cheapest valid ones other than the greedy choice)."""
WAIT_WORDS = "Could you wait where you are for a moment?"


def wait_intent(ticks: int) -> dict[str, Any]:
    """What asking the human to wait ``ticks`` ticks means to an instructable partner."""
    return {"action": "wait", "ticks": ticks, "agent": "human"}


@dataclass(frozen=True)
class PartnerModel:
    """The registry policy that stands for the human in the simulation (e.g. ``greedy``, or
    ``instructable`` with ``{compliance: 0.8}``)."""

    name: str = "greedy"
    params: Mapping[str, Any] = field(default_factory=dict)

    @classmethod
    def parse(cls, spec: Any, where: str = "partner") -> PartnerModel:
        if isinstance(spec, PartnerModel):
            return spec
        if isinstance(spec, str):
            return cls(spec)
        if isinstance(spec, Mapping) and isinstance(spec.get("name"), str):
            params = spec.get("params") or {}
            if not isinstance(params, Mapping):
                raise UserError(f"{where}.params: expected a mapping, got {params!r}")
            return cls(spec["name"], dict(params))
        raise UserError(f"{where}: expected a policy name or {{name: ..., params: {{...}}}}, got {spec!r}")

    @property
    def follows_instructions(self) -> bool:
        return self.name == "instructable"


@dataclass(frozen=True)
class CounterfactualConfig:
    """``horizon``: ticks each candidate is simulated; ``partner``: the human's model;
    ``old_dynamics``: the cooking rules in force."""

    horizon: int = 40
    partner: PartnerModel = field(default_factory=PartnerModel)
    old_dynamics: bool = False
    margin: float = 10.0
    """Ticks of estimated delivery time an adaptation must save over "nothing" at equal reward
    (simulated partners differ from the real one in their random unsticking: noise)."""

    @classmethod
    def parse(cls, spec: Mapping[str, Any] | None, where: str = "counterfactual") -> CounterfactualConfig:
        spec = dict(spec or {})
        unknown = set(spec) - {"horizon", "partner", "old_dynamics", "margin"}
        if unknown:
            raise UserError(f"{where}: unknown field(s) {', '.join(sorted(unknown))} (known: horizon, partner, margin)")
        margin = spec.get("margin", 10.0)
        if not isinstance(margin, (int, float)) or isinstance(margin, bool) or margin < 0:
            raise UserError(f"{where}.margin: expected a number >= 0, got {margin!r}")
        horizon = spec.get("horizon", 40)
        if not isinstance(horizon, int) or isinstance(horizon, bool) or horizon < 1:
            raise UserError(f"{where}.horizon: expected a whole number >= 1, got {horizon!r}")
        partner = PartnerModel.parse(spec.get("partner", "greedy"), f"{where}.partner")
        return cls(horizon, partner, bool(spec.get("old_dynamics", False)), float(margin))


@dataclass(frozen=True)
class Candidate:
    """One adaptation to try: ``kind`` (see :data:`CANDIDATE_KINDS`), the cell or subtask it
    uses, and the message it sends (``instruction`` text and ``intent`` the partner follows)."""

    kind: str
    cell: Pos | None = None
    subtask: Subtask | None = None
    instruction: str = oracle.NO_ADAPTATION
    intent: Mapping[str, Any] = field(default_factory=lambda: dict(oracle.NONE_INTENT))

    @property
    def adapting(self) -> str | None:
        """``robot``, ``human`` or None (no adaptation)."""
        if self.kind in ROBOT_KINDS:
            return "robot"
        return "human" if self.kind in HUMAN_KINDS else None

    @property
    def message_kind(self) -> str:
        return "instruction" if self.adapting == "human" else "notice"

    def __str__(self) -> str:
        what = self.cell if self.cell is not None else self.subtask
        return self.kind if what is None else f"{self.kind}({what})"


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


class CandidateController:
    """Plays a candidate for the robot: :meth:`action` gives the action, or None meaning "work
    greedily now" (the caller's greedy agent acts). Used by the simulation and the live agent."""

    def __init__(self, candidate: Candidate, tick: int) -> None:
        self.candidate = candidate
        self.tick = tick
        self.arrived: int | None = None
        self.done = False
        self._prev: OvercookedState | None = None

    def action(self, layout: Layout, state: OvercookedState, robot: int) -> int | None:
        c = self.candidate
        if self.done or c.adapting != "robot":
            return None
        if c.kind == "robot_stay":
            return ACTION_STAY
        if c.kind == "robot_subtask":
            return self._subtask(layout, state, robot)
        assert c.cell is not None
        me = state.players[robot]
        if me.position != c.cell:
            partner = tuple(p.position for i, p in enumerate(state.players) if i != robot)
            plan = plan_to_cell(layout, me.position, me.orientation, c.cell, partner)
            plan = plan or plan_to_cell(layout, me.position, me.orientation, c.cell)
            if plan is None or not plan.actions:
                self.done = True
                return None
            return plan.actions[0]
        if self.arrived is None:
            self.arrived = state.timestep
        if c.kind == "robot_give_way" and state.timestep - self.arrived >= GIVE_WAY_WAIT:
            self.done = True
            return None
        return ACTION_STAY

    def _subtask(self, layout: Layout, state: OvercookedState, robot: int) -> int | None:
        subtask = self.candidate.subtask
        assert subtask is not None
        prev, self._prev = self._prev, state
        if prev is not None and subtask_done(layout, prev, state, robot, subtask):
            self.done = True
            return None
        plan = greedy_plan(layout, state, robot, subtask, avoid_partner=True) or greedy_plan(
            layout, state, robot, subtask
        )
        if plan is None or not plan.actions:
            self.done = True
            return None
        return plan.actions[0]


# ------------------------------------------------------------------ candidates


def pocket_cells(layout: Layout, state: OvercookedState, agent: int, avoid: frozenset[Pos], n: int) -> list[Pos]:
    """The ``n`` nearest floor cells ``agent`` reaches around its partner, off the cells in
    ``avoid`` (the partner's route and stand cell): where it can step out of the way."""
    me = state.players[agent].position
    others = tuple(p.position for i, p in enumerate(state.players) if i != agent)
    dist = distances(layout, me, others)
    options = sorted((d, c) for c, d in dist.items() if c not in avoid and c != me)
    return [c for _, c in options[:n]]


def greedy_route(layout: Layout, state: OvercookedState, agent: int, old_dynamics: bool = False) -> frozenset[Pos]:
    """The cells of ``agent``'s greedy plan now, with where it stands (its way: what a pocket cell
    keeps off)."""
    goal = greedy_subtask(layout, state, agent, old_dynamics)
    plan = None if goal is None else greedy_plan(layout, state, agent, goal)
    cells = {state.players[agent].position}
    if plan is not None:
        cells.update(plan.cells)
    return frozenset(cells)


def candidates(
    layout: Layout, state: OvercookedState, robot: int, config: CounterfactualConfig | None = None
) -> list[Candidate]:
    """Every candidate worth simulating now, in :data:`CANDIDATE_KINDS` order."""
    config = config or CounterfactualConfig()
    human = 1 - robot
    out = [Candidate("nothing")]
    if config.partner.follows_instructions:
        out.append(
            Candidate("human_wait", state.players[human].position, None, WAIT_WORDS, wait_intent(config.horizon))
        )
    out.append(Candidate("robot_stay", state.players[robot].position, None, "I will wait here", {"action": "wait"}))
    human_route = greedy_route(layout, state, human, config.old_dynamics)
    for kind in ("robot_park", "robot_give_way"):
        for cell in pocket_cells(layout, state, robot, human_route, POCKETS):
            out.append(
                Candidate(kind, cell, None, oracle.path_instruction("robot", cell), oracle.path_intent("robot", cell))
            )
    if config.partner.follows_instructions:
        robot_route = greedy_route(layout, state, robot, config.old_dynamics)
        for cell in pocket_cells(layout, state, human, robot_route, 1):
            out.append(
                Candidate(
                    "human_give_way",
                    cell,
                    None,
                    oracle.path_instruction("human", cell),
                    oracle.path_intent("human", cell),
                )
            )
    mine = greedy_subtask(layout, state, robot, config.old_dynamics)
    me = state.players[robot]
    others = [
        s for s in valid_subtasks(layout, state, robot, config.old_dynamics) if s != mine and s.target is not None
    ]
    others.sort(key=lambda s: (interact_cost(layout, me, s.target), s.sort_key))
    for s in others[:SUBTASKS]:
        text = oracle.subtask_instruction("robot", s, me.held)
        out.append(Candidate("robot_subtask", None, s, text, oracle.subtask_intent("robot", s)))
    return out


def preferred_first(pool: Sequence[Candidate], prefer: Candidate | None) -> list[Candidate]:
    """``pool`` with ``prefer`` (the adaptation under way) first, so ties keep it: the order the
    simulation and the learned chooser both see."""
    if prefer is None:
        return list(pool)
    return [prefer] + [c for c in pool if c != prefer]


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
    """Label a :class:`~overcooked_pz.scenarios.frame.Situation` both ways (the label a harvested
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
