"""The centralized joint planner: both seats agree, it never deadlocks where two greedy agents do."""

from __future__ import annotations

import pytest
from conftest import play

import overcooked_pz
from baselines import make_policy
from baselines.joint import JointPlanner, candidate_pairs, parking_cells
from overcooked_pz.tasks import subtasks_conflict


def play_team(layout_name: str, names: tuple[str, str], ticks: int = 400) -> tuple[float, list[tuple]]:
    """The team's score and, each tick, both seats' plans (``_plan``: None for a seat without one)."""
    policies = [make_policy(name) for name in names]
    plans: list[tuple] = []

    def record(t: int, state: object, actions: tuple[int, ...]) -> None:
        plans.append(tuple(getattr(p, "_plan", None) for p in policies))

    score = play(overcooked_pz.load_layout(layout_name), policies, ticks, on_tick=record).score
    return score, plans


def test_both_seats_commit_to_the_same_plan_every_tick() -> None:
    _, plans = play_team("monta_19", ("joint", "joint"), ticks=150)
    disagreements = [t for t, (a, b) in enumerate(plans) if a != b]
    assert disagreements == []


def test_joint_team_delivers_where_two_greedy_agents_deadlock() -> None:
    greedy, _ = play_team("monta_27", ("greedy", "greedy"))
    joint, _ = play_team("monta_27", ("joint", "joint"))
    assert greedy == 0
    assert joint >= 100


def test_joint_team_matches_greedy_pair_on_an_open_kitchen() -> None:
    greedy, _ = play_team("cramped_room", ("greedy", "greedy"))
    joint, _ = play_team("cramped_room", ("joint", "joint"))
    assert joint >= greedy


def test_candidate_pairs_never_conflict_on_the_recipe_dag() -> None:
    layout = overcooked_pz.load_layout("cramped_room")
    env = overcooked_pz.parallel_env(layout="cramped_room")
    env.reset(seed=0)
    state = env.unwrapped.game_state
    pairs = candidate_pairs(layout, state, handoffs=True)
    conflicting = [pair for pair, _ in pairs if subtasks_conflict(layout, state, *pair) is not None]
    assert conflicting == []


def test_parking_starts_at_the_players_own_cell_and_stays_in_its_region() -> None:
    layout = overcooked_pz.load_layout("monta_22")
    cells = parking_cells(layout, (5, 3))
    assert cells[0] == (5, 3)
    assert set(cells) <= layout.floor


def test_joint_planner_rejects_a_non_positive_candidate_count() -> None:
    with pytest.raises(ValueError, match="candidates must be at least 1"):
        JointPlanner(candidates=0)


def test_rollout_check_keeps_the_ceiling_above_every_trivial_team() -> None:
    """monta_22: the joint plan alone scored 0 where a robot standing still lets GA score 80."""
    pairs = (("greedy", "greedy"), ("stay", "greedy"), ("greedy", "stay"))
    trivial = max(play_team("monta_22", pair)[0] for pair in pairs)
    joint, _ = play_team("monta_22", ("joint", "joint"))
    assert trivial == 80
    assert joint >= trivial


def test_without_the_check_the_joint_plan_plays_alone() -> None:
    layout = overcooked_pz.load_layout("cramped_room")
    seat = JointPlanner(check_horizon=0)
    seat.reset(layout, 0, seed=0)
    env = overcooked_pz.parallel_env(layout="cramped_room")
    env.reset(seed=0)
    seat.act(env.unwrapped.game_state, None)
    assert seat.strategy == ("joint", "joint")
