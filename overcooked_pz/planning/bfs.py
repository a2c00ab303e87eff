"""The one breadth-first search of the project, over (cell, facing) on the floor grid.

Its edges are exactly the kitchen's movement rule (:attr:`Layout.moves`): a direction action
moves onto free floor, or only turns the player when the way is blocked. So a plan's length
counts the turn a player needs when it arrives facing the wrong way, and a plan to a feature
ends with ``interact``. ``blocked`` cells (usually the partner's) count as non-floor.

**Tie-break.** Open floors have many equally short paths; the one returned is fixed, and it is
the one the greedy agent (``baselines.greedy``), the scenario labels and MonTA all walk, since
they all plan here: nodes are expanded first-in first-out and each node's children in
:data:`~overcooked_pz.constants.DIRECTIONS` order (north, south, east, west), a node keeping the
first parent that reaches it. So among shortest paths the one whose earliest differing move
comes first in that order wins (e.g. north before east: up, then across). A plan to interact
stands on the feature's side reached soonest, ties again in ``DIRECTIONS`` order.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache

from overcooked_pz.constants import ACTION_INTERACT, DIRECTION_ACTION, DIRECTIONS, Pos
from overcooked_pz.layout import Layout
from overcooked_pz.state import PlayerState

Node = tuple[Pos, Pos]  # (cell, facing)


@dataclass(frozen=True)
class Plan:
    """Actions from a start, and the cell after each one (``cells[0]`` is the start)."""

    actions: tuple[int, ...]
    cells: tuple[Pos, ...]
    orientation: Pos
    """Facing after the last action."""

    @property
    def cost(self) -> int:
        return len(self.actions)

    @property
    def goal(self) -> Pos:
        return self.cells[-1]


@dataclass(frozen=True)
class SearchTree:
    """Distances and parents from one start node; built once and cached."""

    dist: dict[Node, int]
    parent: dict[Node, tuple[Node, int]]

    def plan_to(self, node: Node, start: Node) -> Plan:
        facing = node[1]
        actions: list[int] = []
        cells: list[Pos] = [node[0]]
        while node != start:
            node, action = self.parent[node]
            actions.append(action)
            cells.append(node[0])
        return Plan(tuple(reversed(actions)), tuple(reversed(cells)), facing)


@lru_cache(maxsize=4096)
def search(floor: frozenset[Pos], start: Pos, facing: Pos, blocked: frozenset[Pos] = frozenset()) -> SearchTree:
    """BFS from ``(start, facing)`` over every reachable (cell, facing)."""
    free = floor - blocked if blocked else floor
    origin = (start, facing)
    dist = {origin: 0}
    parent: dict[Node, tuple[Node, int]] = {}
    queue = deque([origin])
    while queue:
        node = queue.popleft()
        (x, y), _ = node
        d0 = dist[node] + 1
        for direction in DIRECTIONS:
            nxt = (x + direction[0], y + direction[1])
            child = (nxt if nxt in free else (x, y), direction)
            if child not in dist:
                dist[child] = d0
                parent[child] = (node, DIRECTION_ACTION[direction])
                queue.append(child)
    return SearchTree(dist, parent)


_NOTHING: frozenset[Pos] = frozenset()


def _block(blocked: Iterable[Pos], position: Pos) -> frozenset[Pos]:
    """The cells a search from ``position`` avoids (never its own); an empty list builds no set."""
    return frozenset(blocked) - {position} if blocked else _NOTHING


def _tree(layout: Layout, position: Pos, orientation: Pos, blocked: Iterable[Pos]) -> SearchTree:
    return search(layout.floor, position, orientation, _block(blocked, position))


def plan_to_interact(
    layout: Layout, position: Pos, orientation: Pos, target: Pos, blocked: Iterable[Pos] = ()
) -> Plan | None:
    """Shortest plan to stand next to ``target``, face it and interact; None if unreachable."""
    return _plan_to_interact(layout.floor, position, orientation, target, _block(blocked, position))


@lru_cache(maxsize=16384)
def _plan_to_interact(
    floor: frozenset[Pos], position: Pos, orientation: Pos, target: Pos, blocked: frozenset[Pos]
) -> Plan | None:
    """:func:`plan_to_interact` on the cached tree, itself cached (a plan is a value: the greedy
    rules ask for the same one on every tick a player stands still, and the forward games of a
    check meet the same cells again)."""
    tree = search(floor, position, orientation, blocked)
    best: tuple[int, Node] | None = None
    for d in DIRECTIONS:
        stand = (target[0] - d[0], target[1] - d[1])
        node = (stand, d)
        if node in tree.dist and (best is None or tree.dist[node] < best[0]):
            best = (tree.dist[node], node)
    if best is None:
        return None
    plan = tree.plan_to(best[1], (position, orientation))
    return Plan(plan.actions + (ACTION_INTERACT,), plan.cells + (plan.cells[-1],), best[1][1])


def plan_to_cell(
    layout: Layout, position: Pos, orientation: Pos, cell: Pos, blocked: Iterable[Pos] = ()
) -> Plan | None:
    """Shortest plan to stand on floor ``cell`` (any facing); None if unreachable."""
    tree = _tree(layout, position, orientation, blocked)
    options = [(tree.dist[(cell, d)], (cell, d)) for d in DIRECTIONS if (cell, d) in tree.dist]
    if cell == position:
        return Plan((), (position,), orientation)
    if not options:
        return None
    return tree.plan_to(min(options)[1], (position, orientation))


def distances(layout: Layout, position: Pos, blocked: Iterable[Pos] = ()) -> dict[Pos, int]:
    """Fewest moves from ``position`` to every reachable floor cell (facing ignored)."""
    tree = _tree(layout, position, DIRECTIONS[0], blocked)
    out: dict[Pos, int] = {}
    for (cell, _), d in tree.dist.items():
        if d < out.get(cell, 1 << 30):
            out[cell] = d
    return out


@lru_cache(maxsize=4096)
def interact_costs(floor: frozenset[Pos], position: Pos, orientation: Pos) -> dict[Pos, float]:
    """:func:`interact_cost` (nothing blocked) of every cell a player at ``(position,
    orientation)`` can interact with, from one BFS tree (cached: a featurized observation asks
    for dozens of targets per player and tick); a cell missing is unreachable (``math.inf``)."""
    costs: dict[Pos, float] = {}
    for ((x, y), (dx, dy)), d in search(floor, position, orientation).dist.items():
        target = (x + dx, y + dy)
        if d + 1 < costs.get(target, math.inf):
            costs[target] = d + 1
    return costs


def interact_cost(
    layout: Layout, player: PlayerState, target: Pos, blocked: Iterable[Pos] = frozenset()
) -> float:
    """Actions to interact with ``target`` (moves, a turn if needed, interact): the length of
    :func:`plan_to_interact`'s plan, read from the cached BFS tree without building the plan;
    ``math.inf`` when unreachable (so costs add and compare without a None check)."""
    dist = _tree(layout, player.position, player.orientation, blocked).dist
    best = math.inf
    for dx, dy in DIRECTIONS:
        d = dist.get(((target[0] - dx, target[1] - dy), (dx, dy)))
        if d is not None and d < best:
            best = d
    return best + 1
