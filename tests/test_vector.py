"""The batched kitchen equals the scalar rules (state, rewards, observations of every entry),
keeps its invariants, converts to and from OvercookedState, and speaks Gymnasium's VectorEnv."""

from __future__ import annotations

import datetime
import os
from dataclasses import replace
from types import MappingProxyType

import gymnasium
import numpy as np
import pytest

import overcooked_pz  # also registers the ids
from baselines.batch import greedy_joint_actions
from overcooked_pz.errors import StateError
from overcooked_pz.layout import CLASSIC_LAYOUTS, layout_names, load_layout
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import ITEMS, OvercookedState
from overcooked_pz.vector import BatchedKitchen, VectorKitchen
from overcooked_pz.vector.differential import Mismatch, random_actions, run_differential
from overcooked_pz.vector.gym_env import KitchenVectorEnv
from overcooked_pz.vector.lookup import DISH_CODE, SOUP_CODE, T_DISH, T_ONION, T_SERVING, T_TOMATO


def _rotation() -> list[tuple[int, str] | object]:
    """The classic layouts every run, and a third of the others (marked slow), rotating by day (or
    by ``OVERCOOKED_PZ_VECTOR_ROTATION``=0/1/2): three full runs cover every shipped layout, and
    ``scripts/check_vector.py`` covers them all at 256 kitchens x 400 steps."""
    shift = os.environ.get("OVERCOOKED_PZ_VECTOR_ROTATION")
    turn = int(shift) if shift is not None else datetime.date.today().toordinal() % 3
    names = layout_names()
    return [
        (i, n) if n in CLASSIC_LAYOUTS else pytest.param(i, n, marks=pytest.mark.slow)
        for i, n in enumerate(names)
        if n in CLASSIC_LAYOUTS or i % 3 == turn
    ]


LAYOUTS = _rotation()


def _old_ok(name: str) -> bool:
    return all(len(r.ingredients) == 3 for r in load_layout(name).orders)


def greedy_actions(layout, num_envs: int, old_dynamics: bool, seed: int = 0):
    return greedy_joint_actions(layout, num_envs, old_dynamics=old_dynamics, seed=seed)


@pytest.mark.parametrize("index, name", LAYOUTS)
def test_random_stream_equals_scalar_step(index: int, name: str) -> None:
    """8 kitchens x 400 random steps; old dynamics on every other layout that allows it."""
    old = index % 2 == 1 and _old_ok(name)
    n = load_layout(name).num_players
    result = run_differential(name, 8, 400, random_actions(8, n, seed=index, interact_bias=0.3), old_dynamics=old)
    assert result.resets == 8


@pytest.mark.parametrize("index, name", LAYOUTS)
def test_greedy_stream_equals_scalar_step(index: int, name: str) -> None:
    """8 greedy kitchens x 200 steps with a horizon of 120 (one automatic reset on the way);
    the dynamics alternate the other way round from the random test."""
    layout = load_layout(name)
    old = index % 2 == 0 and _old_ok(name)
    result = run_differential(layout, 8, 200, greedy_actions(layout, 8, old), old_dynamics=old, horizon=120)
    assert result.resets == 8


def test_greedy_streams_deliver_soups() -> None:
    """The differential runs cover deliveries (the reward path), not only walking."""
    layout = load_layout("cramped_room")
    result = run_differential(layout, 8, 200, greedy_actions(layout, 8, False), horizon=400)
    assert result.deliveries >= 8


def test_mismatch_names_env_step_and_field() -> None:
    """A wrong batched entry is reported with its env index, step and field."""
    layout = load_layout("cramped_room")
    batch = BatchedKitchen(layout, 4, obs_type="both")
    batch.reset()
    batch.kitchen.timestep[2] = 5  # corrupt entry 2
    from overcooked_pz.vector.differential import _compare_all

    with pytest.raises(Mismatch, match=r"cramped_room: env 2, step 0: timestep: batched 5, scalar 0"):
        _compare_all(batch, [initial_state(layout)] * 4, batch.observe(), None, None, None, 400, 0, True)


def test_states_round_trip_and_step_from_anywhere() -> None:
    """Mid-game scalar states (soups with mixed ingredients, held soups) set into the batch read
    back equal, and stepping on from them still equals the scalar step."""
    layout = load_layout("cramped_room_tomato")
    choose = greedy_actions(layout, 1, False, seed=3)
    state, visited = initial_state(layout), []
    for t in range(300):
        state, _ = step(layout, state, [int(a) for a in choose(t, [state])[0]])
        visited.append(state)
    picks = visited[::20]
    kitchen = VectorKitchen(layout, len(picks))
    for e, s in enumerate(picks):
        kitchen.set_state(e, s)
    for e, s in enumerate(picks):
        assert kitchen.get_state(e) == s
    rng = np.random.default_rng(0)
    for _ in range(50):
        joint = rng.integers(0, 6, size=(len(picks), 2))
        kitchen.transition(joint)
        picks = [step(layout, s, [int(a) for a in joint[e]])[0] for e, s in enumerate(picks)]
    assert [kitchen.get_state(e) for e in range(len(picks))] == picks


def test_set_state_rejects_other_orders() -> None:
    layout = load_layout("cramped_room")
    other = initial_state(load_layout("cramped_room_tomato"))
    with pytest.raises(ValueError, match="orders differ"):
        VectorKitchen(layout, 2).set_state(0, other)


def test_transition_rejects_bad_actions() -> None:
    kitchen = VectorKitchen("cramped_room", 3)
    with pytest.raises(ValueError, match=r"shape \(3, 2\)"):
        kitchen.transition(np.zeros((3, 3), dtype=np.int64))
    with pytest.raises(ValueError, match=r"lie in 0..5"):
        kitchen.transition(np.full((3, 2), 6))


# ---------------------------------------------------------------- properties
def _totals(k: VectorKitchen) -> tuple[np.ndarray, np.ndarray]:
    """Ingredients anywhere (loose or in soups) and plates anywhere (dishes and plated soups)."""
    t = k.tables
    loose = ((k.obj == 1) | (k.obj == 2)).sum(1) + ((k.held == 1) | (k.held == 2)).sum(1)
    in_soups = (t.soup_length[k.soup_code] * (k.obj == SOUP_CODE)).sum(1) + (
        t.soup_length[k.held_code] * (k.held == SOUP_CODE)
    ).sum(1)
    plated = ((k.obj == SOUP_CODE) & ~t.is_pot[None, :]).sum(1) + (k.held == SOUP_CODE).sum(1)
    plates = (k.obj == DISH_CODE).sum(1) + (k.held == DISH_CODE).sum(1) + plated
    return loose + in_soups, plates


@pytest.mark.parametrize("name", ["cramped_room", "counter_circuit", "multiplayer_schelling", "forced_coordination"])
def test_no_two_players_share_a_cell(name: str) -> None:
    layout = load_layout(name)
    kitchen = VectorKitchen(layout, 64)
    rng = np.random.default_rng(1)
    for _ in range(300):
        kitchen.transition(rng.integers(0, 6, size=(64, layout.num_players)))
        ordered = np.sort(kitchen.pos, axis=1)
        assert not (ordered[:, 1:] == ordered[:, :-1]).any()
        assert kitchen.tables.is_floor[kitchen.pos].all()


@pytest.mark.parametrize("name", ["cramped_room", "cramped_room_tomato", "asymmetric_advantages_tomato"])
def test_objects_are_conserved(name: str) -> None:
    """Ingredients appear only from a dispenser pickup and leave only in a delivered soup; plates
    likewise from the dish dispenser and to the serving cell."""
    layout = load_layout(name)
    n = 64
    kitchen = VectorKitchen(layout, n)
    t = kitchen.tables
    choose = random_actions(n, layout.num_players, seed=2, interact_bias=0.5)
    ingredients, plates = _totals(kitchen)
    for s in range(400):
        joint = choose(s, [])
        facing = t.terrain[t.front[kitchen.pos, kitchen.ori]]
        acting = joint == 5
        empty = kitchen.held == 0
        picked = (acting & empty & ((facing == T_ONION) | (facing == T_TOMATO))).sum(1)
        dishes = (acting & empty & (facing == T_DISH)).sum(1)
        serving = acting & (kitchen.held == SOUP_CODE) & (facing == T_SERVING)
        served = serving.sum(1)
        served_ingredients = (t.soup_length[kitchen.held_code] * serving).sum(1)
        kitchen.transition(joint)
        new_ingredients, new_plates = _totals(kitchen)
        np.testing.assert_array_equal(new_ingredients, ingredients + picked - served_ingredients)
        np.testing.assert_array_equal(new_plates, plates + dishes - served)
        ingredients, plates = new_ingredients, new_plates


# ---------------------------------------------------------------- Gymnasium
def test_make_vec_builds_the_batched_self_play_env() -> None:
    envs = gymnasium.make_vec("overcooked_pz/Kitchen-v0", num_envs=6, layout="cramped_room")
    assert isinstance(envs, KitchenVectorEnv)
    assert envs.num_envs == 6
    assert envs.kitchens.num_envs == 3


def test_vector_env_api() -> None:
    """Spaces, shapes and dtypes of reset and step; autoreset in the same step with final_obs."""
    envs = KitchenVectorEnv(8, layout="cramped_room", horizon=10, shaped_reward_coef=1.0)
    obs, info = envs.reset(seed=0)
    assert obs.shape == (8, 5, 4, 26)
    assert envs.observation_space.contains(obs)
    assert envs.single_observation_space.shape == (5, 4, 26)
    assert envs.action_space.shape == (8,)
    first = obs.copy()
    for t in range(10):
        obs, rewards, terminated, truncated, info = envs.step(envs.action_space.sample())
        assert envs.observation_space.contains(obs)
        assert rewards.shape == (8,)
        assert rewards.dtype == np.float64
        assert not terminated.any()
        assert truncated.all() == (t == 9)
    assert "final_obs" in info
    np.testing.assert_array_equal(obs, first)
    assert info["final_obs"].shape == (8, 5, 4, 26)


def test_vector_env_team_reward_matches_kitchen_env() -> None:
    """The same joint actions give the same team rewards as the PettingZoo env, per agent."""
    layout = load_layout("cramped_room")
    envs = KitchenVectorEnv(2, layout=layout, shaped_reward_coef=0.5)
    envs.reset()
    pz = overcooked_pz.parallel_env(layout=layout, shaped_reward_coef=0.5)
    pz.reset()
    choose = greedy_actions(layout, 1, False, seed=5)
    for t in range(150):
        joint = choose(t, [pz.game_state])[0]
        _, rewards, _, _, _ = envs.step(joint)
        _, pz_rewards, _, _, _ = pz.step({"agent_0": int(joint[0]), "agent_1": int(joint[1])})
        assert list(rewards) == [pz_rewards["agent_0"], pz_rewards["agent_1"]]


def test_vector_entry_point_refuses_partner_arguments() -> None:
    with pytest.raises(ValueError, match="vectorization_mode='sync'"):
        gymnasium.make_vec("overcooked_pz/Kitchen-v0", num_envs=2, partner="greedy")


def test_vector_env_needs_whole_teams() -> None:
    with pytest.raises(ValueError, match="multiple of 2"):
        KitchenVectorEnv(3, layout="cramped_room")


# ---------------------------------------------------------------- one validation with env.reset
def _onion_on_the_floor(layout) -> OvercookedState:
    start = initial_state(layout)
    return replace(start, objects=MappingProxyType({(1, 1): ITEMS["onion"]}))


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (_onion_on_the_floor, r"^objects\[0\]\.position: onion at \[1, 1\] is not on a counter or pot \(floor\)$"),
        (lambda layout: replace(initial_state(layout), timestep=-5), r"^timestep: -5 is not in 0\.\."),
        (lambda layout: replace(initial_state(layout), timestep=900), r"^timestep: 900 is at or past the horizon 400"),
    ],
)
def test_set_state_refuses_what_reset_refuses_with_the_same_line(make, message: str) -> None:
    layout = load_layout("cramped_room")
    bad = make(layout)
    with pytest.raises(StateError, match=message):
        overcooked_pz.parallel_env(layout=layout, horizon=400).reset(options={"state": bad})
    kitchens = BatchedKitchen(layout, 2, horizon=400)
    with pytest.raises(StateError, match=message):
        kitchens.set_state(1, bad)
    with pytest.raises(StateError, match=message):
        kitchens.set_state(1, bad.to_dict())
    assert kitchens.kitchen.get_state(1) == initial_state(layout)  # nothing half-written


def test_batched_set_state_takes_a_state_json_and_plays_on_from_it() -> None:
    layout = load_layout("cramped_room")
    kitchens = BatchedKitchen(layout, 2, horizon=400, obs_type="none")
    late = replace(initial_state(layout), timestep=399)
    kitchens.set_state(0, late.to_dict())
    out = kitchens.step(np.full((2, 2), 4))
    assert out.done.tolist() == [True, False]


@pytest.mark.parametrize("index", [2, -1, True, 0.0])
def test_set_state_refuses_an_index_outside_the_batch(index: object) -> None:
    """numpy would read -1 as the last kitchen and True as the second."""
    kitchen = VectorKitchen("cramped_room", 2)
    with pytest.raises(ValueError, match=rf"index must be an integer in 0\.\.1, got {index!r}"):
        kitchen.set_state(index, initial_state(kitchen.layout))


@pytest.mark.parametrize("make", [VectorKitchen, BatchedKitchen])
@pytest.mark.parametrize("num_envs", [True, False, 0, 2.0])
def test_num_envs_must_be_a_positive_integer_not_a_bool(make, num_envs: object) -> None:
    with pytest.raises(ValueError, match=rf"num_envs must be a positive integer, got {num_envs!r}"):
        make("cramped_room", num_envs)


def test_vector_env_refuses_a_bool_num_envs() -> None:
    with pytest.raises(
        ValueError, match=r"num_envs must be a positive multiple of 2 \(the layout's players\), got True"
    ):
        KitchenVectorEnv(True)
