"""Candidate adaptation plans of MonTA's Path Adapter: one agent gives way, the other keeps going.

When two agents' greedy paths collide, one of them can step to a temporary cell, wait there the
fewest steps that let the partner (which keeps its ORIGINAL greedy path) go by, then continue to
its goal. :func:`adaptation_plans` lists these plans for one agent, cheapest collision-free first;
:func:`best_adaptation` says which agent should adapt, or "both" when either would cost the team
the same. Legs come from the project's BFS, collision checks from :mod:`collisions`.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Literal

from overcooked_pz.constants import DIRECTIONS, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances, plan_to_cell
from overcooked_pz.planning.collisions import first_collision

Path = tuple[Pos, ...]


@dataclass(frozen=True)
class AdaptationPlan:
    """Go to ``temp_cell``, wait ``wait`` steps, then go on to the goal; ``cells[t]`` is where the
    agent is at time ``t``. ``cost`` is the step at which it reaches its goal (``len(cells) - 1``);
    ``collides`` is True when no wait makes it clear the partner's path (``wait`` is then 0)."""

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
    fewest waiting steps (up to ``max_wait``, default the partner's path length) after which it no
    longer collides. Collision-free plans come first, each part sorted by cost, then wait, then
    cell.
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
    first, second = _leg(layout, start, cell), _leg(layout, cell, goal)[1:]
    for wait in range(max_wait + 1):
        cells = first + (cell,) * wait + second
        hit = first_collision(cells, partner)
        if hit is None:
            return AdaptationPlan(agent, cell, wait, cells, len(cells) - 1, False)
        if hit.time < len(first):  # on the way to the temporary cell: waiting there cannot help
            break
    cells = first + second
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
