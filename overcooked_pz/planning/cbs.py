"""Conflict-Based Search (Sharon et al. 2015): sum-of-costs optimal collision-free paths for a few
agents on the kitchen floor, used as the reference "what a perfectly coordinated team would do".

High level: a best-first search over constraint trees; each node holds one path per agent, and
the earliest step the kitchen would reject (:func:`rules.is_collision`, via
:mod:`~overcooked_pz.planning.collisions`) splits it into two children, each forbidding that move
to one of the two agents. Low level: space-time A* over (cell, time) with moves to the four
neighbours and waits, the true grid distance (from the project's BFS) as heuristic, and the goal
reached "for good": an agent may only finish at a time after which no constraint forbids it to
stay, so the cost of an agent is the step from which it stays on its goal forever.

Agents that keep conflicting are merged into a meta-agent planned by a joint A* (MA-CBS, Sharon
et al. 2012); this keeps optimality, solves corridor swaps that plain CBS needs exponentially many
nodes for, and proves an instance impossible (plain CBS would only run out of budget).
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import NamedTuple

from overcooked_pz.constants import Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.planning.bfs import distances
from overcooked_pz.planning.collisions import Collision, first_collision
from overcooked_pz.rules import is_collision

DEFAULT_MAX_NODES = 10_000
DEFAULT_TIME_LIMIT = 5.0
DEFAULT_MERGE_AFTER = 2
"""Conflicts between one pair of agents (counted over the whole tree) before they are planned
jointly; small is best on Overcooked-sized floors (see ``scripts/bench_planning.py``)."""

Path = tuple[Pos, ...]
VertexConstraint = tuple[Pos, int]
"""The agent may not be on ``cell`` at ``time``."""
EdgeConstraint = tuple[Pos, Pos, int]
"""The agent may not move ``from`` -> ``to`` arriving at ``time``."""


class NoPlanError(UserError):
    """No collision-free plan: a goal is off the floor or unreachable, the agents cannot get past
    each other, or the search ran out of its node or time budget."""


@dataclass(frozen=True)
class CBSResult:
    """Collision-free paths, one per agent, all padded (waiting on the goal) to one length."""

    paths: tuple[Path, ...]
    cost: int
    """Sum over agents of the step from which each stays on its goal for good."""
    nodes_expanded: int
    costs: tuple[int, ...] = ()
    """Each agent's own cost (its arrival-for-good step)."""

    @property
    def makespan(self) -> int:
        return len(self.paths[0]) - 1 if self.paths else 0


@dataclass(frozen=True)
class _Constraints:
    """One agent's constraints, as sets for the low level's membership tests."""

    vertex: frozenset[VertexConstraint] = frozenset()
    edge: frozenset[EdgeConstraint] = frozenset()

    def with_vertex(self, c: VertexConstraint) -> _Constraints:
        return _Constraints(self.vertex | {c}, self.edge)

    def with_edge(self, c: EdgeConstraint) -> _Constraints:
        return _Constraints(self.vertex, self.edge | {c})

    @property
    def last_time(self) -> int:
        return max(
            max((t for _, t in self.vertex), default=0),
            max((t for _, _, t in self.edge), default=0),
        )

    def last_time_at(self, cell: Pos) -> int:
        """The latest time the agent may not be on ``cell`` (-1 if never)."""
        return max((t for c, t in self.vertex if c == cell), default=-1)


@dataclass(frozen=True)
class _Problem:
    """What the low level needs, computed once per call."""

    moves: Mapping[Pos, tuple[Pos, ...]]
    """Cell -> cells reachable in one step, itself (a wait) first."""
    starts: tuple[Pos, ...]
    goals: tuple[Pos, ...]
    heuristics: tuple[Mapping[Pos, int], ...]
    deadline: float


@dataclass(frozen=True)
class _Node:
    """A constraint-tree node. ``groups`` partition the agents: a group of several is a merged
    meta-agent planned jointly."""

    constraints: tuple[_Constraints, ...]
    paths: tuple[Path, ...]
    cost: int
    groups: tuple[tuple[int, ...], ...]


class _OutOfTime(Exception):
    """Raised inside the search when the deadline passes; turned into NoPlanError by :func:`cbs`."""


def cbs(
    layout: Layout,
    starts: Sequence[Pos],
    goals: Sequence[Pos],
    *,
    blocked: Iterable[Pos] = (),
    max_nodes: int = DEFAULT_MAX_NODES,
    time_limit: float = DEFAULT_TIME_LIMIT,
    merge_after: int = DEFAULT_MERGE_AFTER,
) -> CBSResult:
    """Sum-of-costs optimal collision-free paths from ``starts`` to ``goals`` on ``layout``'s floor.

    ``blocked`` cells are treated as counters. ``max_nodes`` bounds the constraint-tree nodes
    expanded, ``time_limit`` the wall-clock seconds; running out raises :class:`NoPlanError`, as
    does an instance with no plan at all. A pair of agents that has conflicted more than
    ``merge_after`` times is merged and planned jointly (``merge_after=0``: one joint A*; a huge
    value: plain CBS, which never ends on an impossible instance).
    """
    deadline = time.perf_counter() + time_limit
    problem = _problem(layout, tuple(starts), tuple(goals), frozenset(blocked), deadline)
    try:
        return _search(problem, max_nodes, merge_after)
    except _OutOfTime:
        raise NoPlanError(_budget_message(problem, f"its time budget (time_limit={time_limit}s)")) from None


def _search(problem: _Problem, max_nodes: int, merge_after: int) -> CBSResult:
    n = len(problem.starts)
    constraints = tuple(_Constraints() for _ in range(n))
    paths: tuple[Path, ...] = ()
    for agent in range(n):
        path = _low_level(problem, agent, constraints[agent], paths)
        if path is None:  # pragma: no cover - _problem already checked reachability
            raise NoPlanError(f"agent {agent} cannot reach goal {problem.goals[agent]}")
        paths += (path,)
    root = _Node(constraints, paths, _sum_of_costs(paths), tuple((a,) for a in range(n)))
    conflict_counts: dict[tuple[int, int], int] = {}
    tie = itertools.count()
    frontier = [(root.cost, _count_conflicts(root.paths), next(tie), root)]
    expanded = 0
    while frontier:
        if expanded >= max_nodes:
            raise NoPlanError(_budget_message(problem, f"its node budget (max_nodes={max_nodes})", expanded))
        _check_deadline(problem)
        node = heapq.heappop(frontier)[3]
        expanded += 1
        conflict = _first_conflict(node.paths)
        if conflict is None:
            return _result(node, expanded)
        for child in _children(problem, node, conflict, conflict_counts, merge_after):
            heapq.heappush(frontier, (child.cost, _count_conflicts(child.paths), next(tie), child))
    raise NoPlanError(_impossible_message(problem))


def _check_deadline(problem: _Problem) -> None:
    if time.perf_counter() > problem.deadline:
        raise _OutOfTime


# ------------------------------------------------------------------ setup


def _problem(
    layout: Layout,
    starts: tuple[Pos, ...],
    goals: tuple[Pos, ...],
    blocked: frozenset[Pos],
    deadline: float,
) -> _Problem:
    """Validate the request and precompute moves and heuristics; bad input raises NoPlanError."""
    if len(starts) != len(goals):
        raise NoPlanError(f"{len(starts)} starts {starts} but {len(goals)} goals {goals}")
    if not starts:
        raise NoPlanError("no agents: starts and goals are empty")
    free = layout.floor - blocked
    for what, cells in (("start", starts), ("goal", goals)):
        for agent, cell in enumerate(cells):
            if cell not in free:
                why = "blocked" if cell in blocked else "not a floor cell"
                raise NoPlanError(f"agent {agent}'s {what} {cell} is {why} (starts {starts}, goals {goals})")
        if len(set(cells)) < len(cells):
            raise NoPlanError(f"two agents share a {what}: starts {starts}, goals {goals}")
    heuristics = []
    for agent, (start, goal) in enumerate(zip(starts, goals)):
        h = distances(layout, goal, blocked)
        if start not in h:
            raise NoPlanError(
                f"agent {agent}'s goal {goal} is unreachable from its start {start} (starts {starts}, goals {goals})"
            )
        heuristics.append(h)
    moves = {c: (c, *(n for n in layout.neighbors(c) if n in free)) for c in free}
    return _Problem(moves, starts, goals, tuple(heuristics), deadline)


def _impossible_message(problem: _Problem) -> str:
    return (
        f"no collision-free plan exists for starts {problem.starts} -> goals {problem.goals}: "
        "the agents cannot get past each other on this floor"
    )


def _budget_message(problem: _Problem, budget: str, expanded: int | None = None) -> str:
    after = "" if expanded is None else f" after expanding {expanded} nodes"
    return f"no collision-free plan found for starts {problem.starts} -> goals {problem.goals}: CBS hit {budget}{after}"


# ------------------------------------------------------------- high level


def _sum_of_costs(paths: Sequence[Path]) -> int:
    return sum(len(p) - 1 for p in paths)


def _pairwise(paths: Sequence[Path]) -> Iterable[tuple[int, int, Collision]]:
    for i, j in itertools.combinations(range(len(paths)), 2):
        hit = first_collision(paths[i], paths[j])
        if hit is not None:
            yield i, j, hit


def _first_conflict(paths: Sequence[Path]) -> tuple[int, int, Collision] | None:
    """The earliest rejected step over all pairs of agents (lowest pair on ties)."""
    return min(_pairwise(paths), key=lambda c: (c[2].time, c[0], c[1]), default=None)


def _count_conflicts(paths: Sequence[Path]) -> int:
    """Pairs of agents whose paths collide: the tie-break that prefers nearly-solved nodes."""
    return sum(1 for _ in _pairwise(paths))


def _children(
    problem: _Problem,
    node: _Node,
    conflict: tuple[int, int, Collision],
    counts: dict[tuple[int, int], int],
    merge_after: int,
) -> Iterable[_Node]:
    """Forbid the move to one agent or to the other; or, once the pair has conflicted more than
    ``merge_after`` times in the whole tree (``counts``, updated here), merge their groups."""
    i, j, hit = conflict
    counts[(i, j)] = counts.get((i, j), 0) + 1
    if counts[(i, j)] > merge_after:
        merged = tuple(sorted(_group_of(node, i) + _group_of(node, j)))
        if len(merged) == len(node.paths):
            yield _solved_jointly(problem)
            return
        groups = tuple(g for g in node.groups if i not in g and j not in g) + (merged,)
        child = _replanned(problem, node, merged, node.constraints, groups)
        if child is not None:
            yield child
        return
    t = hit.time
    for agent in (i, j):
        path = node.paths[agent]
        old = node.constraints[agent]
        if hit.kind == "vertex":
            new = old.with_vertex((_at(path, t), t))
        else:
            new = old.with_edge((_at(path, t - 1), _at(path, t), t))
        constraints = node.constraints[:agent] + (new,) + node.constraints[agent + 1 :]
        child = _replanned(problem, node, _group_of(node, agent), constraints, node.groups)
        if child is not None:
            yield child


def _solved_jointly(problem: _Problem) -> _Node:
    """All agents merged: the unconstrained joint optimum is the optimum of the whole tree (every
    node's plans are joint plans), so it ends the search as soon as it is popped."""
    everyone = tuple(range(len(problem.starts)))
    free = tuple(_Constraints() for _ in everyone)
    paths = _joint_low_level(problem, everyone, free)
    if paths is None:
        raise NoPlanError(_impossible_message(problem))
    return _Node(free, paths, _sum_of_costs(paths), (everyone,))


def _group_of(node: _Node, agent: int) -> tuple[int, ...]:
    return next(g for g in node.groups if agent in g)


def _replanned(
    problem: _Problem,
    node: _Node,
    group: tuple[int, ...],
    constraints: tuple[_Constraints, ...],
    groups: tuple[tuple[int, ...], ...],
) -> _Node | None:
    """The node with ``group``'s paths replanned under ``constraints``; None if it has none."""
    paths = list(node.paths)
    if len(group) == 1:
        agent = group[0]
        path = _low_level(problem, agent, constraints[agent], node.paths[:agent] + node.paths[agent + 1 :])
        if path is None:
            return None
        paths[agent] = path
    else:
        joint = _joint_low_level(problem, group, constraints)
        if joint is None:
            return None
        for agent, path in zip(group, joint):
            paths[agent] = path
    return _Node(constraints, tuple(paths), _sum_of_costs(paths), groups)


def _result(node: _Node, expanded: int) -> CBSResult:
    length = max(len(p) for p in node.paths)
    padded = tuple(p + (p[-1],) * (length - len(p)) for p in node.paths)
    costs = tuple(len(p) - 1 for p in node.paths)
    return CBSResult(padded, sum(costs), expanded, costs)


def _at(path: Path, t: int) -> Pos:
    return path[t] if t < len(path) else path[-1]


# -------------------------------------------------------------- low level


def _low_level(problem: _Problem, agent: int, constraints: _Constraints, others: Sequence[Path]) -> Path | None:
    """Space-time A*: the shortest path under ``constraints`` that ends on the goal for good.

    Among equally short paths it prefers the one colliding least with ``others`` (a conflict
    avoidance table), which keeps the constraint tree small without changing optimality.
    """
    start, goal = problem.starts[agent], problem.goals[agent]
    h, moves = problem.heuristics[agent], problem.moves
    vertex, edge = constraints.vertex, constraints.edge
    finish_after = constraints.last_time_at(goal)
    horizon = constraints.last_time + len(moves) + 1
    origin = (start, 0)
    best_conflicts = {origin: 0}
    parent: dict[tuple[Pos, int], tuple[Pos, int]] = {}
    closed: set[tuple[Pos, int]] = set()
    frontier = [(h[start], 0, 0, start)]
    while frontier:
        _, conflicts, neg_t, cell = heapq.heappop(frontier)
        t = -neg_t
        state = (cell, t)
        if state in closed or conflicts > best_conflicts[state]:
            continue
        closed.add(state)
        if cell == goal and t > finish_after:
            return _unwind(parent, state)
        if t >= horizon:
            continue
        nt = t + 1
        for nxt in moves[cell]:
            if (nxt, nt) in vertex or (cell, nxt, nt) in edge:
                continue
            child = (nxt, nt)
            c = conflicts + _conflicts_with(others, cell, nxt, nt)
            if child in closed or c >= best_conflicts.get(child, 1 << 30):
                continue
            best_conflicts[child] = c
            parent[child] = state
            heapq.heappush(frontier, (nt + h[nxt], c, -nt, nxt))
    return None


def _conflicts_with(others: Sequence[Path], cell: Pos, nxt: Pos, t: int) -> int:
    return sum(1 for p in others if is_collision((cell, _at(p, t - 1)), (nxt, _at(p, t))))


def _unwind(parent: Mapping[tuple[Pos, int], tuple[Pos, int]], state: tuple[Pos, int]) -> Path:
    cells = [state[0]]
    while state in parent:
        state = parent[state]
        cells.append(state[0])
    return tuple(reversed(cells))


# ------------------------------------------------------- joint low level


class _JointState(NamedTuple):
    """A search node of the meta-agent: members' cells, which have settled on their goal, the
    time, the sum of costs so far, and the node it came from (a tuple: millions are made)."""

    cells: tuple[Pos, ...]
    done: tuple[bool, ...]
    t: int
    g: int
    parent: _JointState | None


def _joint_low_level(
    problem: _Problem, group: tuple[int, ...], constraints: tuple[_Constraints, ...]
) -> tuple[Path, ...] | None:
    """A* over the joint moves of ``group`` (sum of costs, each member under its constraints).

    A member on its goal may settle (free, and it stays for good) once no constraint forbids the
    goal later; each step costs the members not yet settled. Past the members' last constraint
    the time no longer matters, so states are merged there and the search always ends.
    """
    goals = tuple(problem.goals[a] for a in group)
    heuristics = tuple(problem.heuristics[a] for a in group)
    member_constraints = tuple(constraints[a] for a in group)
    finish_after = tuple(c.last_time_at(goal) for c, goal in zip(member_constraints, goals))
    settle = max(c.last_time for c in member_constraints) + 1
    origin = _JointState(tuple(problem.starts[a] for a in group), (False,) * len(group), 0, 0, None)
    best = {(origin.cells, origin.done, 0): 0}
    tie = itertools.count()
    frontier = [(_joint_h(origin, heuristics, finish_after), 0, next(tie), origin)]
    for pops in itertools.count():
        if not frontier:
            return None
        if pops % 1024 == 1023:
            _check_deadline(problem)
        _, g, _, state = heapq.heappop(frontier)
        if g > best[(state.cells, state.done, min(state.t, settle))]:
            continue
        if all(state.done):
            return _joint_paths(state)
        for child in _joint_successors(problem, state, goals, member_constraints, finish_after):
            key = (child.cells, child.done, min(child.t, settle))
            if child.g < best.get(key, 1 << 30):
                best[key] = child.g
                f = child.g + _joint_h(child, heuristics, finish_after)
                heapq.heappush(frontier, (f, child.g, next(tie), child))
    return None  # pragma: no cover - the loop above returns


def _joint_h(state: _JointState, heuristics: Sequence[Mapping[Pos, int]], finish_after: Sequence[int]) -> int:
    return sum(
        max(h[cell], wait - state.t + 1)
        for cell, done, h, wait in zip(state.cells, state.done, heuristics, finish_after)
        if not done
    )


def _joint_successors(
    problem: _Problem,
    state: _JointState,
    goals: tuple[Pos, ...],
    constraints: tuple[_Constraints, ...],
    finish_after: tuple[int, ...],
) -> Iterable[_JointState]:
    """Settle one member (free), or make one time step with every unsettled member moving."""
    for m, (cell, done) in enumerate(zip(state.cells, state.done)):
        if not done and cell == goals[m] and state.t > finish_after[m]:
            settled = state.done[:m] + (True,) + state.done[m + 1 :]
            yield _JointState(state.cells, settled, state.t, state.g, state)
    t = state.t + 1
    options = []
    for cell, done, c in zip(state.cells, state.done, constraints):
        if done:
            options.append((cell,))
            continue
        options.append(tuple(n for n in problem.moves[cell] if (n, t) not in c.vertex and (cell, n, t) not in c.edge))
    step_cost = state.done.count(False)
    for cells in itertools.product(*options):
        if not is_collision(state.cells, cells):
            yield _JointState(cells, state.done, t, state.g + step_cost, state)


def _joint_paths(state: _JointState) -> tuple[Path, ...]:
    """Each member's cells over time, up to the step at which it settled."""
    timeline: list[_JointState] = []
    node: _JointState | None = state
    while node is not None:
        if not timeline or node.t != timeline[-1].t:
            timeline.append(node)
        node = node.parent
    timeline.reverse()
    paths = []
    for m in range(len(state.cells)):
        cells = [s.cells[m] for s in timeline]
        settled_at = next(s.t for s in timeline if s.done[m])
        paths.append(tuple(cells[: settled_at + 1]))
    return tuple(paths)
