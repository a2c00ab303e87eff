"""BFS plans run through the real rules, collision detection, and Path Adapter candidates."""

from __future__ import annotations

import pytest

from overcooked_pz.constants import ACTION_INTERACT, ACTION_STAY, EAST, NORTH, SOUTH, WEST, Pos
from overcooked_pz.layout import Layout, load_layout, parse_grid
from overcooked_pz.planning import (
    AdaptationPlan,
    Plan,
    adaptation_plans,
    arrival,
    best_adaptation,
    cbs,
    collisions,
    first_collision,
    plan_to_cell,
    plan_to_interact,
    plans_collide,
)
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import OvercookedState, PlayerState

CRAMPED = ["XXPXX", "O1 2O", "X   X", "XDXSX"]
BAY_CORRIDOR = ["XXXDXXXXX", "O1     2P", "XXX XXXXX", "XXXSXXXXX"]


def state_with(layout: Layout, *players: tuple[Pos, Pos]) -> OvercookedState:
    return initial_state(layout).with_players(tuple(PlayerState(p, o) for p, o in players))


def run(layout: Layout, state: OvercookedState, plan: Plan, player: int = 0) -> list[OvercookedState]:
    """Execute ``plan`` for ``player`` while the other stays; every state along the way."""
    states = [state]
    for action in plan.actions:
        joint = [ACTION_STAY] * len(state.players)
        joint[player] = action
        state, _ = step(layout, state, joint)
        states.append(state)
    return states


# ------------------------------------------------------------------ BFS


@pytest.mark.parametrize("name", ["cramped_room", "coordination_ring", "asymmetric_advantages"])
def test_plan_to_interact_takes_an_onion(name: str) -> None:
    layout = load_layout(name)
    state = initial_state(layout)
    me, partner = state.players
    options = [
        plan_to_interact(layout, me.position, me.orientation, o, blocked=[partner.position])
        for o in layout.locations("O")
    ]
    plan = min((p for p in options if p is not None), key=lambda p: p.cost)
    assert plan.actions[-1] == ACTION_INTERACT
    states = run(layout, state, plan)
    assert [s.players[0].position for s in states] == list(plan.cells)
    assert states[-1].players[0].held is not None
    assert states[-1].players[0].held.name == "onion"
    assert states[-1].players[0].orientation == plan.orientation


def test_turning_costs_a_step() -> None:
    layout = parse_grid(CRAMPED)
    facing_west = plan_to_interact(layout, (1, 1), WEST, (0, 1))
    facing_north = plan_to_interact(layout, (1, 1), NORTH, (0, 1))
    assert facing_west is not None
    assert facing_north is not None
    assert facing_west.actions == (ACTION_INTERACT,)
    assert facing_north.cost == 2
    assert facing_north.cells == ((1, 1), (1, 1), (1, 1))
    states = run(layout, state_with(layout, ((1, 1), NORTH), ((3, 1), NORTH)), facing_north)
    assert states[-1].players[0].held.name == "onion"


def test_blocked_partner_cell_is_avoided() -> None:
    layout = parse_grid(CRAMPED)
    free = plan_to_cell(layout, (1, 1), NORTH, (3, 1))
    around = plan_to_cell(layout, (1, 1), NORTH, (3, 1), blocked=[(2, 1)])
    assert free is not None
    assert around is not None
    assert free.cost == 2
    assert (2, 1) in free.cells
    assert around.cost == 4
    assert (2, 1) not in around.cells
    states = run(layout, state_with(layout, ((1, 1), NORTH), ((2, 1), SOUTH)), around)
    assert states[-1].players[0].position == (3, 1)
    assert states[-1].players[1].position == (2, 1)


def test_unreachable_target_has_no_plan() -> None:
    layout = load_layout("forced_coordination")
    assert plan_to_cell(layout, (1, 1), NORTH, (3, 1)) is None


# ----------------------------------------------------------- collisions


def test_vertex_collision() -> None:
    a = ((1, 1), (2, 1))
    b = ((3, 1), (2, 1))
    hit = first_collision(a, b)
    assert hit is not None
    assert (hit.time, hit.kind, hit.cells) == (1, "vertex", ((2, 1), (2, 1)))


def test_swap_collision() -> None:
    hit = first_collision(((1, 1), (2, 1)), ((2, 1), (1, 1)))
    assert hit is not None
    assert (hit.time, hit.kind) == (1, "swap")


def test_following_is_no_collision_and_plans_wait_at_their_end() -> None:
    assert first_collision(((1, 1), (2, 1), (3, 1)), ((2, 1), (3, 1), (3, 2))) is None
    # b stops at (2, 1); a walks into it two steps later
    hit = first_collision(((1, 1), (1, 2), (2, 2), (2, 1)), ((3, 1), (2, 1)))
    assert hit is not None
    assert (hit.time, hit.kind) == (3, "vertex")
    assert first_collision(((1, 1),), ((1, 1),)).time == 0
    assert len(list(collisions(((1, 1), (2, 1), (1, 1)), ((2, 1), (1, 1), (2, 1))))) == 2


def test_collision_agrees_with_the_rules() -> None:
    layout = parse_grid(CRAMPED)
    state = state_with(layout, ((1, 1), NORTH), ((2, 1), NORTH))
    after, _ = step(layout, state, [2, 3])  # east / west: a swap, both stay
    assert [p.position for p in after.players] == [(1, 1), (2, 1)]
    a = Plan((2,), ((1, 1), (2, 1)), EAST)
    b = Plan((3,), ((2, 1), (1, 1)), WEST)
    assert plans_collide(a, b)


# ----------------------------------------------------------- adaptation


def corridor_paths() -> tuple[Layout, tuple[tuple[Pos, ...], tuple[Pos, ...]]]:
    layout = parse_grid(BAY_CORRIDOR)
    a = plan_to_cell(layout, (1, 1), NORTH, (7, 1))
    b = plan_to_cell(layout, (7, 1), NORTH, (1, 1))
    assert a is not None
    assert b is not None
    return layout, (a.cells, b.cells)


def test_adaptation_candidates_are_ordered_and_flagged() -> None:
    layout, paths = corridor_paths()
    assert first_collision(*paths) is not None
    plans = adaptation_plans(layout, paths, 0)
    assert {p.temp_cell for p in plans} == layout.floor
    keys = [(p.collides, p.cost, p.wait) for p in plans]
    assert keys == sorted(keys)
    best = plans[0]
    assert best == AdaptationPlan(
        0, (3, 2), 1, ((1, 1), (2, 1), (3, 1), (3, 2), (3, 2), (3, 1), (4, 1), (5, 1), (6, 1), (7, 1)), 9, False
    )
    for plan in plans:
        assert plan.cells[0] == (1, 1)
        assert plan.cells[-1] == (7, 1)
        assert plan.cost == len(plan.cells) - 1
        assert (first_collision(plan.cells, paths[1]) is not None) == plan.collides
        assert plan.temp_cell in plan.cells
    assert [p.temp_cell for p in plans if not p.collides] == [(3, 2)]


def test_minimal_wait_is_minimal() -> None:
    layout, paths = corridor_paths()
    best = adaptation_plans(layout, paths, 0)[0]
    arrive = best.cells.index(best.temp_cell) + 1
    assert best.wait >= 1
    shorter = best.cells[:arrive] + (best.temp_cell,) * (best.wait - 1) + best.cells[arrive + best.wait :]
    assert len(shorter) == len(best.cells) - 1
    assert first_collision(shorter, paths[1]) is not None


def test_radius_limits_the_temporary_cells() -> None:
    layout, paths = corridor_paths()
    near = adaptation_plans(layout, paths, 0, radius=1)
    assert {p.temp_cell for p in near} == {(1, 1), (2, 1)}
    assert all(p.collides for p in near)


def test_best_adaptation_picks_the_agent_that_can_give_way() -> None:
    layout, paths = corridor_paths()
    result = best_adaptation(layout, paths)
    agent, plan = result
    assert agent == 0
    assert plan is not None
    assert plan.temp_cell == (3, 2)
    assert result.plans[1] is None
    assert result.team_costs == (15, None)
    assert result.team_costs[0] == cbs(layout, (paths[0][0], paths[1][0]), (paths[0][-1], paths[1][-1])).cost


def test_best_adaptation_reports_both_on_a_tie() -> None:
    layout = parse_grid(["XXPXXX", "O1   X", "X    X", "X   2O", "XDXSXX"])
    a = plan_to_cell(layout, (1, 1), NORTH, (4, 1))
    b = plan_to_cell(layout, (4, 3), NORTH, (1, 3))
    assert a is not None
    assert b is not None
    assert first_collision(a.cells, b.cells) is None
    result = best_adaptation(layout, (a.cells, b.cells))
    assert result.agent == "both"
    assert result.tie
    assert result.delays == (0, 0)


def test_arrival_counts_the_final_wait() -> None:
    assert arrival(((1, 1), (2, 1), (2, 1))) == 1
    assert arrival(((2, 1), (1, 1), (2, 1))) == 2
    assert arrival(((1, 1),)) == 0
