"""Candidate adaptation plans of MonTA's Path Adapter: one agent gives way, the other keeps going.

When two agents' greedy paths collide, one of them can step to a temporary cell, wait there until
the partner (which keeps its ORIGINAL greedy path) has gone by, then continue to its goal.
:func:`adaptation_plans` lists these plans for one agent, cheapest collision-free first;
:func:`best_adaptation` says which agent should adapt, or "both" when either would cost the team
the same.

Both legs of a plan (start -> temporary cell, temporary cell -> goal) come from
:func:`timed_route`, a breadth-first search over (cell, time) against the partner's timed path:
among equally short legs it takes one that does not run into the partner (e.g. through the cell
where the partner has finished and stands), so no valid plan is missed because a partner-blind
BFS happened to break a tie the wrong way. :func:`step_aside` models a finished agent: after its
interact it moves off the partner's way (the earliest cell it can stay on for good) instead of
standing on its goal forever. Collision checks are the kitchen's rule (:mod:`collisions`).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Collection, Iterator, Sequence
from dataclasses import dataclass
from typing import Literal

from overcooked_pz.constants import DIRECTIONS, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances, plan_to_cell
from overcooked_pz.planning.collisions import cell_at
from overcooked_pz.rules import is_collision

Path = tuple[Pos, ...]


@dataclass(frozen=True)
class AdaptationPlan:
    """Go to ``temp_cell``, wait ``wait`` steps, then go on to the goal; ``cells[t]`` is where the
    agent is at time ``t``. ``cost`` is the step at which it reaches its goal (``len(cells) - 1``);
    ``collides`` is True when no timed route through the cell clears the partner's path (``wait``
    is then 0 and ``cells`` the partner-blind legs)."""

    agent: int
    temp_cell: Pos
    wait: int
    cells: Path
    cost: int
    collides: bool


@dataclass(frozen=True)
class BestAdaptation:
    """Which agent should give way. Unpacks as ``agent, plan = best_adaptation(...)``, where
    ``agent`` is 0, 1, ``"both"`` (equal team cost; ``plan`` is then agent 0's, ``plans`` has
    both) or None (neither agent has a collision-free plan; ``plan`` is None)."""

    agents: tuple[int, ...]
    """The agents whose best plan gives the lowest team cost (both on a tie, none if no plan)."""
    plans: tuple[AdaptationPlan | None, ...]
    """Each agent's cheapest collision-free plan (indexed by agent), None where it has none."""
    team_costs: tuple[int | None, ...]
    """Per agent: its best plan's cost plus the partner's arrival on its unchanged path."""
    delays: tuple[int | None, ...]
    """Per agent: its best plan's cost minus its arrival on its own original path."""

    @property
    def agent(self) -> int | Literal["both"] | None:
        if not self.agents:
            return None
        return "both" if len(self.agents) > 1 else self.agents[0]

    @property
    def plan(self) -> AdaptationPlan | None:
        return self.plans[self.agents[0]] if self.agents else None

    @property
    def tie(self) -> bool:
        return len(self.agents) > 1

    def __iter__(self) -> Iterator[object]:
        yield self.agent
        yield self.plan


def arrival(cells: Sequence[Pos], goal: Pos | None = None) -> int:
    """The step from which a timed plan stays on ``goal`` (its last cell by default) for good."""
    goal = cells[-1] if goal is None else goal
    t = len(cells)
    while t > 0 and cells[t - 1] == goal:
        t -= 1
    return t if cells[-1] == goal else len(cells)


# ------------------------------------------------------------------ space-time search


def stays_clear(cell: Pos, t: int, partner: Sequence[Pos]) -> bool:
    """Whether standing on ``cell`` from time ``t`` on never collides with the partner's path."""
    return all(
        not is_collision((cell, cell_at(partner, k)), (cell, cell_at(partner, k + 1)))
        for k in range(t, max(t, len(partner)))
    )


def timed_route(
    layout: Layout,
    start: Pos,
    partner: Sequence[Pos],
    targets: Collection[Pos],
    *,
    t0: int = 0,
    for_good: bool = False,
    wait_first: bool = False,
    shortest: bool = False,
) -> Path | None:
    """The earliest timed cells from ``start`` (at time ``t0``) onto a cell of ``targets`` that
    never collide with ``partner`` (its cell at every time, then standing on its last); None when
    there is none. ``for_good``: the cell must also stay clear afterwards (:func:`stays_clear`).

    A breadth-first search over (cell, time) whose moves are the kitchen's (the four directions
    and a wait). ``shortest``: only moves one step closer to the (single) target and no waits, so
    the route is one of the equally short BFS legs, the first that clears the partner.
    Tie-break among equally early routes: the first move in :data:`DIRECTIONS` order, the wait
    last, or first with ``wait_first`` (a finished agent stays as long as it can). Time stops
    mattering once the partner stands still, so the search ends.
    """
    targets = frozenset(targets)
    static = max(len(partner) - 1, t0)
    limit = static + len(layout.floor) + 1
    order: list[Pos | None] = [None, *DIRECTIONS] if wait_first else [*DIRECTIONS, None]
    dist: dict[Pos, int] = {}
    if shortest:
        (target,) = targets
        dist, order = distances(layout, target), list(DIRECTIONS)
    origin = (start, min(t0, static))
    parent: dict[tuple[Pos, int], tuple[Pos, int]] = {}
    seen = {origin}
    queue = deque([(start, t0)])
    while queue:
        cell, t = queue.popleft()
        if cell in targets and (not for_good or stays_clear(cell, t, partner)):
            return _unwind(parent, (cell, min(t, static)), origin)
        if t >= limit:
            continue
        here, there = cell_at(partner, t), cell_at(partner, t + 1)
        for d in order:
            nxt = cell if d is None else layout.moves[(cell, d)]
            if shortest and dist.get(nxt, -1) != dist[cell] - 1:
                continue
            key = (nxt, min(t + 1, static))
            if key in seen or is_collision((cell, here), (nxt, there)):
                continue
            seen.add(key)
            parent[key] = (cell, min(t, static))
            queue.append((nxt, t + 1))
    return None


def _unwind(parent: dict[tuple[Pos, int], tuple[Pos, int]], key: tuple[Pos, int], origin: tuple[Pos, int]) -> Path:
    cells = [key[0]]
    while key != origin:
        key = parent[key]
        cells.append(key[0])
    return tuple(reversed(cells))


def step_aside(layout: Layout, cells: Sequence[Pos], partner: Sequence[Pos]) -> Path:
    """A finished agent's timed cells continued: after its last step (its interact) it stays if
    that never blocks the partner, else walks by :func:`timed_route` to the nearest cell where it
    can stay for good. Unchanged when it cannot get out of the way (a dead end)."""
    cells = tuple(cells)
    t = len(cells) - 1
    if stays_clear(cells[-1], t, partner):
        return cells
    route = timed_route(layout, cells[-1], partner, layout.floor, t0=t, for_good=True, wait_first=True)
    return cells if route is None else cells + route[1:]


# ------------------------------------------------------------------ give-way plans


def adaptation_plans(
    layout: Layout,
    paths: Sequence[Sequence[Pos]],
    agent: int,
    *,
    goals: Sequence[Pos] | None = None,
    radius: int | None = None,
    max_wait: int | None = None,
) -> list[AdaptationPlan]:
    """Every "temporary cell, wait, continue" plan for ``agent`` against the partner's path.

    ``paths`` are both agents' current greedy paths (``paths[i][0]`` their positions now), e.g.
    ``plan_to_interact(...).cells``; ``goals`` default to the paths' last cells. Temporary cells
    are the floor cells the agent can reach within ``radius`` moves (None: any). Each gets the
    fewest waiting steps (up to ``max_wait``, default the partner's path length) after which a
    shortest leg on to the goal clears the partner for good; both legs are the equally short BFS
    legs that avoid the partner (:func:`timed_route` with ``shortest``). Collision-free plans
    come first, each part sorted by cost, then wait, then cell.
    """
    if len(paths) != 2:
        raise ValueError(f"adaptation is for two agents, got {len(paths)} paths")
    goal = paths[agent][-1] if goals is None else goals[agent]
    partner = tuple(paths[1 - agent])
    start = paths[agent][0]
    reach = distances(layout, start)
    if goal not in reach:
        raise ValueError(f"agent {agent}'s goal {goal} is not reachable from {start}")
    limit = len(partner) if max_wait is None else max_wait
    plans = [
        _plan_via(layout, agent, start, cell, goal, partner, limit)
        for cell, d in sorted(reach.items())
        if radius is None or d <= radius
    ]
    plans.sort(key=lambda p: (p.collides, p.cost, p.wait, p.temp_cell))
    return plans


def _leg(layout: Layout, start: Pos, cell: Pos) -> Path:
    plan = plan_to_cell(layout, start, DIRECTIONS[0], cell)
    assert plan is not None, (start, cell)  # both cells are in one connected region
    return plan.cells


def _plan_via(
    layout: Layout, agent: int, start: Pos, cell: Pos, goal: Pos, partner: Path, max_wait: int
) -> AdaptationPlan:
    """The plan through ``cell`` with the fewest waiting steps that avoids ``partner``."""
    first = timed_route(layout, start, partner, (cell,), shortest=True)
    if first is not None:
        t = len(first) - 1
        for wait in range(max_wait + 1):
            if wait and is_collision((cell, cell_at(partner, t + wait - 1)), (cell, cell_at(partner, t + wait))):
                break  # the partner comes onto the temporary cell: waiting longer cannot help
            second = timed_route(layout, cell, partner, (goal,), t0=t + wait, for_good=True, shortest=True)
            if second is not None:
                cells = first + (cell,) * wait + second[1:]
                return AdaptationPlan(agent, cell, wait, cells, len(cells) - 1, False)
    cells = _leg(layout, start, cell) + _leg(layout, cell, goal)[1:]
    return AdaptationPlan(agent, cell, 0, cells, len(cells) - 1, True)


def best_adaptation(
    layout: Layout,
    paths: Sequence[Sequence[Pos]],
    goals: Sequence[Pos] | None = None,
    *,
    radius: int | None = None,
) -> BestAdaptation:
    """The cheapest way for the team to resolve a collision by one agent giving way.

    Team cost of agent ``i`` adapting: its best collision-free plan's cost plus the partner's
    arrival on its unchanged path. The lower team cost wins; equal costs report both agents.
    """
    goal_cells = tuple(p[-1] for p in paths) if goals is None else tuple(goals)
    plans: list[AdaptationPlan | None] = []
    team: list[int | None] = []
    delays: list[int | None] = []
    for agent in range(2):
        options = adaptation_plans(layout, paths, agent, goals=goal_cells, radius=radius)
        best = options[0] if options and not options[0].collides else None
        plans.append(best)
        partner_arrival = arrival(paths[1 - agent], goal_cells[1 - agent])
        team.append(None if best is None else best.cost + partner_arrival)
        delays.append(None if best is None else best.cost - arrival(paths[agent], goal_cells[agent]))
    valid = [c for c in team if c is not None]
    winners = tuple(a for a in range(2) if valid and team[a] == min(valid))
    return BestAdaptation(winners, tuple(plans), tuple(team), tuple(delays))
