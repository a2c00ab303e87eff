"""The learned chooser's input: one row of planner signals per (moment, candidate adaptation).

The candidates are the counterfactual oracle's own list
(:func:`~overcooked_pz.adaptation.candidates.candidates`: keep working, stay, park on a pocket
cell, give way, change subtask, ask the human to wait or to give way). The chooser does not
simulate them; it scores each from what the planning tools say about the moment without looking
ahead: whether the kitchen is stalled and for how long, the live situations of
:func:`~overcooked_pz.adaptation.labels.live.live_situations` and who is the culprit, who is idle, whether
each agent's greedy route crosses the other, how cramped the kitchen is, and of the candidate its
kind, whether it is the adaptation under way, how far its cell is and whether it is on the human's
route and whether it is a collision point (:func:`~overcooked_pz.analysis.collision_points`), and
whether each agent could deliver alone with the other frozen where it stands. Everything is read
from the task model, the one BFS and the layout analysis, never re-derived.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np

from baselines.greedy import GreedyAgent
from monta.features.situation import SCALE  # one scale for every planner length MonTA learns from
from overcooked_pz.adaptation.candidates import CANDIDATE_KINDS, Candidate
from overcooked_pz.adaptation.labels.live import DEADLOCK_TICKS, LIVE_KINDS, live_situations
from overcooked_pz.analysis import collision_points, region_can_finish, teaming_fluency
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.layout.model import adjacent_floor, flood
from overcooked_pz.planning.bfs import distances
from overcooked_pz.rules import step
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import Subtask, greedy_plan, greedy_subtask, interact_cost, park_cell

FAR = 3.0
"""A length that does not exist (no route, no cell), after scaling."""


@dataclass(frozen=True)
class Context:
    """What the robot knows of a moment beyond the state: ticks since the task state last changed,
    whether the partner follows instructions (as far as the robot can tell), the adaptation under
    way."""

    stalled: int = 0
    listens: bool = True
    incumbent: Candidate | None = None


@dataclass(frozen=True)
class Route:
    """An agent's greedy route now: its cells (with where it stands), its length (None: no
    route) and whether the partner blocks every route to the goal."""

    cells: frozenset
    length: int | None
    blocked: bool


@dataclass(frozen=True)
class Planned:
    """What the planners say of a moment, computed once for all its candidates: each player's
    greedy subtask, route and BFS distances (indexed by player)."""

    goals: tuple[Subtask | None, ...]
    routes: tuple[Route, ...]
    reach: tuple[dict, ...]


def planned(layout: Layout, state: OvercookedState) -> Planned:
    goals = tuple(greedy_subtask(layout, state, i) for i in range(len(state.players)))
    routes = tuple(_route(layout, state, i, goal) for i, goal in enumerate(goals))
    reach = tuple(distances(layout, p.position) for p in state.players)
    return Planned(goals, routes, reach)


def _route(layout: Layout, state: OvercookedState, agent: int, goal: Subtask | None) -> Route:
    here = frozenset({state.players[agent].position})
    if goal is None:
        return Route(here, None, False)
    plan = greedy_plan(layout, state, agent, goal)
    if plan is None:
        return Route(here, None, False)
    blocked = greedy_plan(layout, state, agent, goal, avoid_partner=True) is None
    return Route(here | frozenset(plan.cells), len(plan.actions), blocked)


def _length(n: float | None) -> float:
    return FAR if n is None else min(n / SCALE, FAR)


class _Kitchen:
    """A layout keyed by its terrain and orders (a Layout holds mappings, so it is not hashable):
    what the per-kitchen signals below depend on, so they are computed once per kitchen."""

    def __init__(self, layout: Layout) -> None:
        self.layout = layout
        self.key = (layout.terrain, layout.orders)

    def __hash__(self) -> int:
        return hash(self.key)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _Kitchen) and self.key == other.key


def _collision_cells(layout: Layout) -> frozenset:
    """The kitchen's collision points (:func:`~overcooked_pz.analysis.collision_points`): cells
    where a standing agent leaves its partner unable to deliver."""
    return _collisions(_Kitchen(layout))


@cache
def _collisions(kitchen: _Kitchen) -> frozenset:
    return frozenset(collision_points(kitchen.layout))


def kitchen_features(layout: Layout) -> tuple[float, ...]:
    """How cramped the kitchen is: floor size, share of corridor cells (at most two floor
    neighbours), share of dead ends (one), pots, and the paper's teaming fluency (the share of
    cells that are not collision points)."""
    return _kitchen_features(_Kitchen(layout))


@cache
def _kitchen_features(kitchen: _Kitchen) -> tuple[float, ...]:
    layout = kitchen.layout
    floor = layout.floor
    degrees = [len(adjacent_floor(layout, c)) for c in floor]
    n = max(len(floor), 1)
    return (
        len(floor) / 50.0,
        sum(d <= 2 for d in degrees) / n,
        sum(d <= 1 for d in degrees) / n,
        len(layout.pots) / 4.0,
        float(teaming_fluency(layout).fluency),
    )


def can_finish_alone(layout: Layout, state: OvercookedState, agent: int, partner_at: Pos | None = None) -> bool:
    """Whether ``agent`` could deliver alone with its partner frozen where it stands (or on
    ``partner_at``)."""
    others = {partner_at} if partner_at is not None else {p.position for i, p in enumerate(state.players) if i != agent}
    return region_can_finish(layout, flood(layout.floor - others, state.players[agent].position))


def when_heard(layout: Layout, state: OvercookedState, old_dynamics: bool = False) -> OvercookedState:
    """The state a message sent now takes effect in: messages are delivered after the tick's
    moves, so a partner asked to wait stops where this tick's greedy moves leave both players."""
    movers = [GreedyAgent(auto_unstuck=False, old_dynamics=old_dynamics) for _ in state.players]
    for i, mover in enumerate(movers):
        mover.reset(layout, i)
    return step(layout, state, [m.act(state) for m in movers], old_dynamics=old_dynamics)[0]


def moment_features(layout: Layout, state: OvercookedState, robot: int, context: Context, seen: Planned) -> list[float]:
    """The signals shared by every candidate of a moment."""
    human = 1 - robot
    goals = (seen.goals[0], seen.goals[1])
    mine, theirs = seen.routes[robot], seen.routes[human]
    me, them = state.players[robot], state.players[human]
    found = live_situations(layout, state, robot, goals, context.stalled)
    flags = [float(any(s.kind == k and s.culprit == who for s in found)) for k in LIVE_KINDS for who in (robot, human)]
    gap = seen.reach[robot].get(them.position)
    return [
        float(context.listens),
        min(context.stalled / 40.0, 2.0),
        float(context.stalled >= DEADLOCK_TICKS),
        float(goals[robot] is None),
        float(goals[human] is None),
        float(me.held is not None),
        float(them.held is not None),
        float(me.position in theirs.cells),
        float(them.position in mine.cells),
        _length(mine.length),
        _length(theirs.length),
        float(mine.blocked),
        float(theirs.blocked),
        _length(gap),
        float(context.incumbent is not None),
        state.timestep / 400.0,
        float(me.position in _collision_cells(layout)),
        float(them.position in _collision_cells(layout)),
        float(can_finish_alone(layout, state, robot)),
        float(can_finish_alone(layout, state, human)),
        *flags,
        *kitchen_features(layout),
    ]


def candidate_features(
    layout: Layout, state: OvercookedState, robot: int, candidate: Candidate, context: Context, seen: Planned
) -> list[float]:
    """The signals of one candidate: its kind, whether it is under way, its cell or subtask."""
    human = 1 - robot
    kind = [float(candidate.kind == k) for k in CANDIDATE_KINDS]
    who = robot if candidate.adapting != "human" else human
    cell_dist: float | None = None
    on_route = 0.0
    openness = 0.0
    blocking = 0.0
    if candidate.cell is not None:
        blocking = float(candidate.cell in _collision_cells(layout))
        cell_dist = seen.reach[who].get(candidate.cell)
        on_route = float(candidate.cell in seen.routes[1 - who].cells)
        openness = len(adjacent_floor(layout, candidate.cell)) / 4.0
    cost = None
    if candidate.subtask is not None and candidate.subtask.target is not None:
        cost = interact_cost(layout, state.players[robot], candidate.subtask.target)
    return [
        *kind,
        float(candidate == context.incumbent),
        _length(cell_dist),
        on_route,
        openness,
        blocking,
        _length(cost),
    ]


def start_features(layout: Layout, state: OvercookedState, robot: int, listens: bool) -> np.ndarray:
    """The strategy model's input at the start of a game: how cramped the kitchen is, whether each
    agent could deliver alone with the other frozen at its start (so standing aside, or asking the
    human to wait, leaves a working kitchen), whether each start is a collision point, how far apart
    the agents start, whether the partner follows instructions, and (last, so that a model fitted
    before it was added reads the row's first features) whether the partner could deliver alone
    with the agent parked on :func:`~overcooked_pz.tasks.park_cell`."""
    human = 1 - robot
    me, them = state.players[robot], state.players[human]
    gap = distances(layout, me.position).get(them.position)
    cells = _collision_cells(layout)
    row = [
        float(listens),
        *kitchen_features(layout),
        float(can_finish_alone(layout, state, robot)),
        float(can_finish_alone(layout, state, human)),
        float(me.position in cells),
        float(them.position in cells),
        _length(gap),
        float(can_finish_alone(layout, state, human, park_cell(layout, state, robot))),
    ]
    return np.asarray([row], np.float32)


def feature_rows(
    layout: Layout, state: OvercookedState, robot: int, pool: Sequence[Candidate], context: Context
) -> np.ndarray:
    """One row per candidate of ``pool``: the moment's signals, then the candidate's."""
    seen = planned(layout, state)
    shared = moment_features(layout, state, robot, context, seen)
    rows = [shared + candidate_features(layout, state, robot, c, context, seen) for c in pool]
    return np.asarray(rows, np.float32)


__all__ = [
    "Context",
    "Planned",
    "Route",
    "can_finish_alone",
    "candidate_features",
    "feature_rows",
    "kitchen_features",
    "moment_features",
    "planned",
    "start_features",
    "when_heard",
]
