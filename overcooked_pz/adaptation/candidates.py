"""The candidate adaptations of a live moment, and the controller that plays one.

A :class:`Candidate` is one adaptation to try at a moment of play: the robot keeps working
greedily, stays, parks on a pocket cell, gives way to a cell or changes its subtask; the human is
asked to wait or to give way to a cell. :func:`candidates` lists them in :data:`CANDIDATE_KINDS`
order (ties keep the earliest, so "nothing" wins unless adapting really helps) and
:class:`CandidateController` plays one. They live here, apart from the simulation that labels
them (:mod:`overcooked_pz.adaptation.labels.counterfactual`), because three users share them: that
simulation, MonTA's ``decide: simulate`` / ``decide: learned`` (which play the chosen candidate
with the same controller, so what the robot does is what was simulated) and the learned chooser's
features. :class:`PartnerModel` names the human model a candidate is judged against.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import ACTION_STAY, Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances, plan_to_cell
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import (
    Subtask,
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


def step_aside(layout: Layout, state: OvercookedState, agent: int, old_dynamics: bool = False) -> int | None:
    """The first move to the nearest cell off the partner's greedy route (:func:`pocket_cells`,
    around the partner) when ``agent`` stands on that route; None when it does not, or no such cell
    is reachable now. Why: a robot that waits in a corridor for a partner that waits for it to
    leave deadlocks both; backing off along the corridor lets the partner pass."""
    me = state.players[agent]
    partner = 1 - agent
    route = greedy_route(layout, state, partner, old_dynamics)
    if me.position not in route:
        return None
    pockets = pocket_cells(layout, state, agent, route, 1)
    plan = plan_to_cell(layout, me.position, me.orientation, pockets[0], (state.players[partner].position,)) if pockets else None
    return plan.actions[0] if plan is not None and plan.actions else None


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


