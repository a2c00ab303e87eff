"""CBS against an exhaustive joint-state search: same optimal sum of costs, valid paths."""

from __future__ import annotations

import heapq
import itertools
import random

import pytest

from overcooked_pz.constants import Pos
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout, load_layout, parse_grid
from overcooked_pz.planning import CBSResult, NoPlanError, cbs
from overcooked_pz.planning.cbs import DEFAULT_MERGE_AFTER
from overcooked_pz.planning.collisions import first_collision
from overcooked_pz.rules import is_collision

TINY = {
    "cramped": ["XXPXX", "O1 2O", "X   X", "XDXSX"],
    "ring": ["XXXPX", "X 1 P", "D2X X", "O   X", "XOSXX"],
    "open": ["XXPXXX", "O1   X", "X    X", "X   2O", "XDXSXX"],
    "tee": ["XXXPXXX", "O1   2S", "XXX XXX", "XXX XXX", "XXXDXXX"],
}
BAY_CORRIDOR = ["XXXDXXXXX", "O1     2P", "XXX XXXXX", "XXXSXXXXX"]
DEAD_END = ["XXDXXX", "O1  2P", "XXXSXX"]


def brute_force_cost(layout: Layout, starts: tuple[Pos, Pos], goals: tuple[Pos, Pos]) -> int | None:
    """Optimal sum of arrival-for-good times by Dijkstra over (pos_a, pos_b, done_a, done_b).

    An agent on its goal may declare itself done (free); a done agent stays put forever. Each step
    costs the number of agents not yet done; moves the kitchen rejects are not transitions."""
    floor = layout.floor
    options = {c: [c, *layout.neighbors(c)] for c in floor}
    origin = (starts[0], starts[1], False, False)
    best = {origin: 0}
    queue = [(0, origin)]
    while queue:
        cost, state = heapq.heappop(queue)
        if cost > best[state]:
            continue
        a, b, da, db = state
        if da and db:
            return cost
        successors: list[tuple[int, tuple[Pos, Pos, bool, bool]]] = []
        if a == goals[0] and not da:
            successors.append((0, (a, b, True, db)))
        if b == goals[1] and not db:
            successors.append((0, (a, b, da, True)))
        step_cost = (not da) + (not db)
        for na in [a] if da else options[a]:
            for nb in [b] if db else options[b]:
                if not is_collision((a, b), (na, nb)):
                    successors.append((step_cost, (na, nb, da, db)))
        for extra, nxt in successors:
            if cost + extra < best.get(nxt, 1 << 30):
                best[nxt] = cost + extra
                heapq.heappush(queue, (cost + extra, nxt))
    return None


def assert_valid(layout: Layout, result: CBSResult, starts: tuple[Pos, ...], goals: tuple[Pos, ...]) -> None:
    length = len(result.paths[0])
    assert all(len(p) == length for p in result.paths)
    costs = []
    for path, start, goal in zip(result.paths, starts, goals):
        assert path[0] == start
        assert path[-1] == goal
        for u, v in itertools.pairwise(path):
            assert v in layout.floor
            assert u == v or v in layout.neighbors(u)
        arrival = max((t for t, c in enumerate(path) if c != goal), default=-1) + 1
        costs.append(arrival)
    assert sum(costs) == result.cost
    for t in range(1, length):
        old = [p[t - 1] for p in result.paths]
        new = [p[t] for p in result.paths]
        assert not is_collision(old, new), (t, old, new)
    assert first_collision(result.paths[0], result.paths[1]) is None


def random_pairs(layout: Layout, n: int, seed: int) -> list[tuple[tuple[Pos, Pos], tuple[Pos, Pos]]]:
    rng = random.Random(seed)
    cells = sorted(layout.floor)
    return [(tuple(rng.sample(cells, 2)), tuple(rng.sample(cells, 2))) for _ in range(n)]


MERGE_SETTINGS = {"default": DEFAULT_MERGE_AFTER, "always-joint": 0, "plain-cbs": 10**9}


@pytest.mark.parametrize("merge", list(MERGE_SETTINGS))
@pytest.mark.parametrize("name", [*TINY, "bay"])
def test_cbs_cost_matches_brute_force(name: str, merge: str) -> None:
    if name == "bay" and merge == "plain-cbs":
        pytest.skip("plain CBS needs exponentially many nodes for corridor swaps (the reason to merge)")
    layout = parse_grid(TINY.get(name, BAY_CORRIDOR))
    merge_after = MERGE_SETTINGS[merge]
    solved = 0
    for starts, goals in random_pairs(layout, 150, seed=len(name)):
        expected = brute_force_cost(layout, starts, goals)
        if expected is None:
            with pytest.raises(NoPlanError, match=r"no collision-free plan exists|is unreachable from its start"):
                cbs(layout, starts, goals, merge_after=merge_after)
            continue
        result = cbs(layout, starts, goals, merge_after=merge_after)
        assert result.cost == expected, (starts, goals, result)
        assert_valid(layout, result, starts, goals)
        solved += 1
    assert solved > 50


def test_swap_in_corridor_uses_the_bay() -> None:
    layout = parse_grid(BAY_CORRIDOR)
    starts, goals = ((1, 1), (7, 1)), ((7, 1), (1, 1))
    result = cbs(layout, starts, goals)
    assert_valid(layout, result, starts, goals)
    assert any((3, 2) in path for path in result.paths)
    assert result.cost == brute_force_cost(layout, starts, goals) == 15


def test_swap_in_dead_end_is_impossible() -> None:
    layout = parse_grid(DEAD_END)
    with pytest.raises(NoPlanError, match=r"\(1, 1\).*\(4, 1\)"):
        cbs(layout, ((1, 1), (4, 1)), ((4, 1), (1, 1)))
    assert brute_force_cost(layout, ((1, 1), (4, 1)), ((4, 1), (1, 1))) is None


def test_agent_on_its_goal_steps_aside_and_returns() -> None:
    layout = parse_grid(BAY_CORRIDOR)
    starts, goals = ((3, 1), (1, 1)), ((3, 1), (7, 1))
    result = cbs(layout, starts, goals)
    assert_valid(layout, result, starts, goals)
    assert result.costs[0] > 0
    assert result.cost == brute_force_cost(layout, starts, goals)


@pytest.mark.parametrize(
    ("starts", "goals", "message"),
    [
        (((1, 1), (2, 1)), ((0, 0), (3, 1)), "not a floor cell"),
        (((1, 1), (2, 1)), ((3, 1), (3, 1)), "share a goal"),
        (((1, 1),), ((3, 1), (2, 1)), "1 starts"),
    ],
)
def test_bad_requests_raise_user_errors(starts: tuple[Pos, ...], goals: tuple[Pos, ...], message: str) -> None:
    with pytest.raises(NoPlanError, match=message) as info:
        cbs(parse_grid(TINY["cramped"]), starts, goals)
    assert isinstance(info.value, UserError)


def test_unreachable_goal_and_blocked_cells() -> None:
    layout = load_layout("forced_coordination")
    with pytest.raises(NoPlanError, match="unreachable"):
        cbs(layout, ((1, 1), (3, 1)), ((1, 2), (1, 3)))
    corridor = parse_grid(BAY_CORRIDOR)
    with pytest.raises(NoPlanError, match="unreachable"):
        cbs(corridor, ((1, 1), (7, 1)), ((6, 1), (2, 1)), blocked=[(4, 1)])
    result = cbs(corridor, ((1, 1), (7, 1)), ((2, 1), (6, 1)), blocked=[(3, 2)])
    assert all((3, 2) not in p for p in result.paths)


def test_budgets_are_honoured() -> None:
    layout = parse_grid(BAY_CORRIDOR)
    starts, goals = ((1, 1), (7, 1)), ((7, 1), (1, 1))
    needed = cbs(layout, starts, goals).nodes_expanded
    assert needed > 1
    with pytest.raises(NoPlanError, match="node budget"):
        cbs(layout, starts, goals, max_nodes=needed - 1)
    with pytest.raises(NoPlanError, match="time budget"):
        cbs(layout, starts, goals, time_limit=-1.0)
    assert cbs(layout, starts, goals, max_nodes=needed).cost == 15


def test_three_agents_are_collision_free_and_optimal() -> None:
    layout = parse_grid(TINY["open"])
    rng = random.Random(3)
    cells = sorted(layout.floor)
    for _ in range(30):
        starts, goals = tuple(rng.sample(cells, 3)), tuple(rng.sample(cells, 3))
        result = cbs(layout, starts, goals)
        for t in range(1, len(result.paths[0])):
            assert not is_collision([p[t - 1] for p in result.paths], [p[t] for p in result.paths])
        assert [p[0] for p in result.paths] == list(starts)
        assert [p[-1] for p in result.paths] == list(goals)
        for merge_after in (0, 10**9):  # one joint A* over all three / plain CBS
            assert cbs(layout, starts, goals, merge_after=merge_after).cost == result.cost


@pytest.mark.parametrize("name", ["cramped_room", "coordination_ring", "counter_circuit_o_1order"])
def test_classic_layouts_match_brute_force(name: str) -> None:
    layout = load_layout(name)
    for starts, goals in random_pairs(layout, 25, seed=7):
        expected = brute_force_cost(layout, starts, goals)
        result = cbs(layout, starts, goals)
        assert result.cost == expected
        assert_valid(layout, result, starts, goals)


def test_plain_cbs_on_an_impossible_swap_stops_at_its_budget() -> None:
    layout = parse_grid(DEAD_END)
    with pytest.raises(NoPlanError, match=r"node budget \(max_nodes=200\)"):
        cbs(layout, ((1, 1), (4, 1)), ((4, 1), (1, 1)), max_nodes=200, merge_after=10**9)


def test_time_budget_stops_a_long_joint_search() -> None:
    layout = load_layout("corridor")
    starts, goals = ((5, 7), (12, 2)), ((8, 6), (6, 4))
    assert cbs(layout, starts, goals).cost == brute_force_cost(layout, starts, goals)
    with pytest.raises(NoPlanError, match="time budget"):  # how soon it gives up: python -m benchmarks planning
        cbs(layout, starts, goals, time_limit=0.001)
