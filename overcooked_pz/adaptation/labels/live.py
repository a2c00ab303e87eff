"""Live situations: what goes wrong in real games, beyond two moving greedy paths.

The synthetic frames of the benchmark show two agents walking greedy paths that cross. In games
trouble also comes from agents that stand still: an agent parked on the only stand cell of its
partner's goal, or inside a one-wide passage the partner must cross; a deadlock (neither has
progressed for ``k`` ticks while both have goals); an interact that cannot happen because the
partner is in the way; an idle robot that should step into a pocket or take a useful job. Each
kind found by :func:`live_situations` carries its oracle label (who adapts and the plan: a
pocket cell or a subtask) and the instruction in the paper's forms ("I will adapt to location
[x, y]", "Could you adapt to location [x, y]?", "I will pick up the dish", ...). Who adapts can
be checked by simulation with :func:`overcooked_pz.adaptation.labels.counterfactual.counterfactual_label`.
"""

from __future__ import annotations

from dataclasses import dataclass

from overcooked_pz.adaptation.candidates import pocket_cells
from overcooked_pz.adaptation.labels import oracle
from overcooked_pz.constants import Pos
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState
from overcooked_pz.tasks import (
    Subtask,
    greedy_plan,
    greedy_subtask,
    interact_cost,
    resolve_target,
    stand_cells,
    valid_subtasks,
)

LIVE_KINDS = ("blocks_stand", "corridor", "interact_blocked", "deadlock", "idle_robot")
DEADLOCK_TICKS = 8
"""Ticks without progress (both agents holding goals) that make a deadlock."""


@dataclass(frozen=True)
class LiveLabel:
    """One live situation: ``kind`` (see :data:`LIVE_KINDS`), the agent in the way or stuck
    (``culprit``, a player index), who adapts (``robot``/``human``) and how (``cell`` to step to,
    or ``subtask`` to take), with the instruction the robot sends."""

    kind: str
    culprit: int
    adapting: str
    cell: Pos | None
    subtask: Subtask | None
    instruction: str


def standin_goal(layout: Layout, state: OvercookedState, agent: int) -> Subtask | None:
    """The goal an agent without a greedy subtask is judged by: its cheapest valid subtask (what
    it could still do from here), None when it can do nothing at all."""
    me = state.players[agent]
    options = [s for s in valid_subtasks(layout, state, agent) if s.target is not None]
    if not options:
        return None
    return min(options, key=lambda s: (interact_cost(layout, me, s.target), s.sort_key))


def _target(layout: Layout, state: OvercookedState, agent: int, goal: Subtask | None) -> Pos | None:
    resolved = None if goal is None else resolve_target(layout, state, agent, goal)
    return None if resolved is None else resolved.target


def _who(agent: int, robot: int) -> str:
    return "robot" if agent == robot else "human"


def _step_aside(
    layout: Layout, state: OvercookedState, kind: str, culprit: int, robot: int, avoid: frozenset[Pos]
) -> LiveLabel | None:
    cells = pocket_cells(layout, state, culprit, avoid, 1)
    if not cells:
        return None
    who = _who(culprit, robot)
    return LiveLabel(kind, culprit, who, cells[0], None, oracle.path_instruction(who, cells[0]))  # type: ignore[arg-type]


def _route(
    layout: Layout, state: OvercookedState, agent: int, goals: tuple[Subtask | None, Subtask | None]
) -> frozenset[Pos]:
    goal = goals[agent]
    plan = None if goal is None else greedy_plan(layout, state, agent, goal)
    return frozenset(plan.cells) if plan is not None else frozenset({state.players[agent].position})


def live_situations(
    layout: Layout,
    state: OvercookedState,
    robot: int = 0,
    goals: tuple[Subtask | None, Subtask | None] | None = None,
    stalled: int = 0,
) -> list[LiveLabel]:
    """Every live situation of this moment, in :data:`LIVE_KINDS` order. ``goals``: each player's
    goal (None: its greedy subtask); ``stalled``: ticks since either agent last progressed."""
    goals = goals or (greedy_subtask(layout, state, 0), greedy_subtask(layout, state, 1))
    out: list[LiveLabel] = []
    for agent in (0, 1):
        partner = 1 - agent
        here = state.players[agent].position
        target = _target(layout, state, partner, goals[partner])
        if target is None:
            continue
        route = _route(layout, state, partner, goals)
        avoid = route | set(stand_cells(layout, target))
        if stand_cells(layout, target) == (here,):
            label = _step_aside(layout, state, "blocks_stand", agent, robot, avoid)
            out += [label] if label else []
        elif here in route and greedy_plan(layout, state, partner, goals[partner], avoid_partner=True) is None:
            label = _step_aside(layout, state, "corridor", agent, robot, avoid)
            out += [label] if label else []
    for agent in (0, 1):
        partner = 1 - agent
        target = _target(layout, state, agent, goals[agent])
        if target is None:
            continue
        me = state.players[agent]
        free = interact_cost(layout, me, target)
        around = interact_cost(layout, me, target, frozenset({state.players[partner].position}))
        if free <= 3 and around > free:
            cells = stand_cells(layout, target)
            avoid = frozenset(cells) | {me.position}
            label = _step_aside(layout, state, "interact_blocked", partner, robot, avoid)
            out += [label] if label else []
    if stalled >= DEADLOCK_TICKS and all(g is not None for g in goals):
        label = _step_aside(layout, state, "deadlock", robot, robot, _route(layout, state, 1 - robot, goals))
        label = label or _step_aside(layout, state, "deadlock", 1 - robot, robot, _route(layout, state, robot, goals))
        out += [label] if label else []
    if goals[robot] is None:
        out += _idle(layout, state, robot, goals)
    return out


def _idle(
    layout: Layout, state: OvercookedState, robot: int, goals: tuple[Subtask | None, Subtask | None]
) -> list[LiveLabel]:
    """An idle robot: step into a pocket when it is on the human's way, else take its cheapest job."""
    route = _route(layout, state, 1 - robot, goals)
    if state.players[robot].position in route:
        label = _step_aside(layout, state, "idle_robot", robot, robot, route)
        return [label] if label else []
    job = standin_goal(layout, state, robot)
    if job is None:
        return []
    text = oracle.subtask_instruction("robot", job, state.players[robot].held)
    return [LiveLabel("idle_robot", robot, "robot", None, job, text)]


__all__ = ["DEADLOCK_TICKS", "LIVE_KINDS", "LiveLabel", "live_situations", "standin_goal"]
