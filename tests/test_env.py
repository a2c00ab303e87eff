"""The PettingZoo battery on every shipped layout, plus our own checks of the environment."""

from __future__ import annotations

import os
import pickle
import warnings
from dataclasses import replace
from functools import partial
from types import SimpleNamespace

import numpy as np
import pettingzoo
import pytest
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, parallel_seed_test, render_test, state_test

import overcooked_pz
from overcooked_pz import layout_names, load_layout
from overcooked_pz.errors import StateError
from overcooked_pz.rules import initial_state, step

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
ALL_LAYOUTS = layout_names()


def test_registered_with_pettingzoo() -> None:
    env = pettingzoo.make("parallel", "overcooked_pz/Kitchen-v0", layout="cramped_room")
    assert env.possible_agents == ["agent_0", "agent_1"]
    aec = pettingzoo.make("aec", "overcooked_pz/Kitchen-v0", layout="coordination_ring")
    aec.reset(seed=0)
    assert aec.agent_selection == "agent_0"


@pytest.mark.parametrize("name", ALL_LAYOUTS)
def test_parallel_api_on_every_shipped_layout(name: str) -> None:
    parallel_api_test(overcooked_pz.parallel_env(layout=name, horizon=30, obs_type="dict"), num_cycles=40)


@pytest.mark.parametrize("obs_type", ["grid", "vector", "dict", "text"])
def test_api_for_every_observation_type(obs_type: str) -> None:
    parallel_api_test(
        overcooked_pz.parallel_env(layout="counter_circuit_o_1order", horizon=50, obs_type=obs_type), num_cycles=60
    )
    if obs_type != "text":  # PettingZoo's AEC checker assumes array observations
        api_test(overcooked_pz.env(layout="cramped_room", horizon=20, obs_type=obs_type), num_cycles=30)


@pytest.mark.parametrize("name", ALL_LAYOUTS)
def test_render_and_max_cycles_on_every_shipped_layout(name: str) -> None:
    render_test(lambda render_mode=None: overcooked_pz.env(layout=name, horizon=4, render_mode=render_mode))
    max_cycles_test(
        SimpleNamespace(
            parallel_env=partial(overcooked_pz.parallel_env, layout=name), env=partial(overcooked_pz.env, layout=name)
        )
    )


@pytest.mark.parametrize("name", ALL_LAYOUTS)
def test_seed_and_state_tests_on_every_shipped_layout(name: str) -> None:
    """PettingZoo's seed and state checkers, their warnings raised as errors (a state outside its
    space, all zeros, of another shape or dtype than before would only warn)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_seed_test(partial(overcooked_pz.parallel_env, layout=name, horizon=30), num_cycles=30)
        state_test(
            overcooked_pz.env(layout=name, horizon=20),
            overcooked_pz.parallel_env(layout=name, horizon=20),
            num_cycles=10,
        )


def test_state_is_agent_0s_grid_plus_the_timestep() -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room", horizon=400)
    env.reset()
    for a in [0, 3, 5, 2, 0, 5]:  # agent 0 pots an onion: the state changes beyond positions
        obs, *_ = env.step({"agent_0": a, "agent_1": 4})
    state = env.state()
    assert state.shape == (5, 4, 27)
    np.testing.assert_array_equal(state[:, :, :-1], obs["agent_0"])
    np.testing.assert_array_equal(state[:, :, -1], np.full((5, 4), 6))


def test_state_tells_apart_times_the_grid_observation_cannot() -> None:
    """Far from the horizon the grid shows no clock; the state does, so a critic sees time."""
    env = overcooked_pz.parallel_env(layout="cramped_room", horizon=400)
    start = initial_state(env.layout)
    early_obs, _ = env.reset(options={"state": replace(start, timestep=10)})
    early = env.state()
    late_obs, _ = env.reset(options={"state": replace(start, timestep=300)})
    np.testing.assert_array_equal(early_obs["agent_0"], late_obs["agent_0"])
    assert not np.array_equal(early, env.state())


def test_state_space_is_built_once_holds_the_last_tick_and_is_shared_by_the_aec_env() -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room", horizon=3)
    env.reset()
    for _ in range(3):
        env.step({"agent_0": 4, "agent_1": 4})
    assert env.state_space.contains(env.state())  # the clock at the horizon itself
    assert env.state_space is env.state_space
    aec = overcooked_pz.env(layout="cramped_room", horizon=3)
    aec.reset()
    assert aec.state_space is aec.unwrapped.state_space
    np.testing.assert_array_equal(aec.state(), aec.unwrapped.state())


@pytest.mark.parametrize(
    ("action", "message"),
    [
        (7, "agent_0: action 7 out of range 0..5"),
        (-1, "agent_0: action -1 out of range 0..5"),
        ("up", "agent_0: action must be an integer 0..5, got 'up'"),
        (None, "agent_0: action must be an integer 0..5, got None"),
    ],
)
def test_aec_refuses_a_bad_action_at_its_own_call_and_stays_usable(action: object, message: str) -> None:
    """The converter used to store the bad action: the next agent's call raised, and every call
    after it, until reset."""
    env = overcooked_pz.env(layout="cramped_room")
    env.reset()
    with pytest.raises(ValueError, match=message):
        env.step(action)
    assert env.agent_selection == "agent_0"
    env.step(1)  # south: agent 0 at (1, 2) only turns
    env.step(4)
    env.step(4)
    env.step(4)
    assert env.unwrapped.game_state.timestep == 2
    assert env.unwrapped.game_state.players[0].orientation == (0, 1)


@pytest.mark.parametrize("timestep", [400, 900])
def test_reset_refuses_a_start_at_or_past_the_horizon(timestep: int) -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room", horizon=400)
    late = replace(initial_state(env.layout), timestep=timestep)
    with pytest.raises(StateError, match=rf"^timestep: {timestep} is at or past the horizon 400 \("):
        env.reset(options={"state": late.to_dict()})


def test_reset_at_the_last_tick_plays_one_step() -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room", horizon=400)
    env.reset(options={"state": replace(initial_state(env.layout), timestep=399)})
    _, _, _, truncations, _ = env.step({"agent_0": 4, "agent_1": 4})
    assert truncations == {"agent_0": True, "agent_1": True}


@pytest.mark.parametrize("horizon", [True, 0, 2.5])
def test_horizon_must_be_a_positive_integer_not_a_bool(horizon: object) -> None:
    with pytest.raises(ValueError, match=rf"horizon must be a positive integer, got {horizon!r}"):
        overcooked_pz.parallel_env(layout="cramped_room", horizon=horizon)


def test_multi_step_seed_determinism() -> None:
    """Same seed, same action samples, same trajectory for the whole episode."""

    def rollout(seed: int) -> list[dict]:
        env = overcooked_pz.parallel_env(layout="asymmetric_advantages", horizon=200)
        env.reset(seed=seed)
        states = []
        while env.agents:
            env.step({a: env.action_space(a).sample() for a in env.agents})
            states.append(env.game_state.to_dict())
        return states

    assert rollout(3) == rollout(3)
    assert rollout(3) != rollout(4)


def test_reset_from_state_dict_and_back() -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room")
    env.reset()
    for a in [0, 3, 5, 2, 0, 5]:  # agent 0 walks to the onion, takes it, goes to the pot, pots it
        env.step({"agent_0": a, "agent_1": 4})
    saved = env.unwrapped.game_state.to_dict()
    assert saved["objects"]
    assert saved["objects"][0]["name"] == "soup"
    other = overcooked_pz.parallel_env(layout="cramped_room")
    other.reset(options={"state": saved})
    assert other.game_state.to_dict() == saved
    assert overcooked_pz.OvercookedState.from_dict(saved).to_dict() == saved


def test_delivery_rewards_both_agents_by_default_and_infos_carry_events() -> None:
    layout = load_layout("cramped_room")
    state = overcooked_pz.OvercookedState.from_dict(
        {
            "players": [
                {
                    "position": [3, 2],
                    "orientation": [0, 1],
                    "held_object": {
                        "name": "soup",
                        "position": [3, 2],
                        "_ingredients": [{"name": "onion", "position": [3, 2]}] * 3,
                        "cooking_tick": 20,
                        "cook_time": 20,
                    },
                },
                {"position": [1, 1], "orientation": [0, -1], "held_object": None},
            ],
            "objects": [],
            "all_orders": [{"ingredients": ["onion"] * 3}],
        }
    )
    team = overcooked_pz.parallel_env(layout=layout)
    team.reset(options={"state": state})
    _, rewards, _, _, infos = team.step({"agent_0": 5, "agent_1": 4})
    assert rewards == {"agent_0": 20.0, "agent_1": 20.0}
    assert infos["agent_0"]["sparse_reward"] == 20
    assert infos["agent_1"]["sparse_reward"] == 0
    assert infos["agent_0"]["events"] == {"soup_delivery": True}
    solo = overcooked_pz.parallel_env(layout=layout, reward="individual")
    solo.reset(options={"state": state})
    assert solo.step({"agent_0": 5, "agent_1": 4})[1] == {"agent_0": 20.0, "agent_1": 0.0}


def test_truncates_at_horizon_and_never_terminates() -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room", horizon=5)
    env.reset()
    for t in range(5):
        _, _, terminations, truncations, _ = env.step({"agent_0": 4, "agent_1": 4})
        assert not any(terminations.values())
        assert all(truncations.values()) == (t == 4)
    assert env.agents == []


@pytest.mark.parametrize(
    ("actions", "message"),
    [
        ({"agent_0": 6, "agent_1": 0}, "agent_0: action 6 out of range"),
        ({"agent_0": "up", "agent_1": 0}, "agent_0: action must be an integer"),
        ({"agent_0": 0, "agent_1": -1}, "agent_1: action -1 out of range"),
        ({"agent_0": 0}, "missing action for agent_1"),
        ({"agent_0": 0, "agent_1": 0, "agent_7": 1}, "unknown agent"),
    ],
)
def test_wrong_actions_raise_value_error_naming_agent_and_value(actions: dict, message: str) -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room")
    env.reset()
    with pytest.raises(ValueError, match=message):
        env.step(actions)


def test_numpy_actions_are_accepted() -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room")
    env.reset()
    env.step({"agent_0": np.int64(1), "agent_1": np.array(2)})
    assert env.game_state.players[0].orientation == (0, 1)


def test_spaces_are_the_same_objects_every_call_and_env_pickles() -> None:
    env = overcooked_pz.parallel_env(layout="cramped_room", obs_type="vector")
    assert env.observation_space("agent_0") is env.observation_space("agent_1")
    assert env.action_space("agent_0") is env.action_space("agent_0")
    copy = pickle.loads(pickle.dumps(env))
    assert copy.layout.terrain == env.layout.terrain
    assert copy.obs_type == "vector"


def test_lossless_grid_channels() -> None:
    layout = load_layout("cramped_room")
    env = overcooked_pz.parallel_env(layout=layout, obs_type="grid", horizon=400)
    obs, _ = env.reset()
    grid = obs["agent_0"]
    assert grid.shape == (5, 4, 26)
    assert grid[1, 2, 0] == 1
    assert grid[3, 1, 1] == 1  # ego first, partner second
    assert obs["agent_1"][3, 1, 0] == 1
    assert obs["agent_1"][1, 2, 1] == 1
    assert grid[2, 0, 10] == 1  # pot layer
    assert grid[:, :, 25].sum() == 0  # urgency only in the last 40 steps
    late = initial_state(layout)
    late = overcooked_pz.OvercookedState(late.players, late.objects, 370, late.all_orders, late.bonus_orders)
    env.reset(options={"state": late})
    assert env._observations()["agent_0"][:, :, 25].all()


def test_two_layouts_with_different_recipes_never_affect_each_other() -> None:
    """Overcooked-AI's recipe globals made one layout change another's cook times."""
    slow = load_layout("cramped_room")
    fast = load_layout("mdp_test")  # onion_time 2
    soup_state = {
        "players": [
            {"position": [2, 1], "orientation": [0, -1], "held_object": None},
            {"position": [1, 2], "orientation": [0, -1], "held_object": None},
        ],
        "objects": [
            {
                "name": "soup",
                "position": [2, 0],
                "_ingredients": [{"name": "onion", "position": [2, 0]}] * 3,
                "cooking_tick": -1,
            }
        ],
    }
    fast_state = overcooked_pz.OvercookedState.from_dict(soup_state)
    fast_state, _ = step(fast, fast_state, [5, 4])
    slow_state = overcooked_pz.OvercookedState.from_dict(soup_state)
    slow_state, _ = step(slow, slow_state, [5, 4])
    assert fast_state.objects[(2, 0)].cook_time == 6
    assert slow_state.objects[(2, 0)].cook_time == 20


def test_old_dynamics_needs_three_ingredient_orders() -> None:
    with pytest.raises(ValueError, match="old_dynamics needs 3-ingredient orders"):
        overcooked_pz.parallel_env(layout="mdp_test", old_dynamics=True)
