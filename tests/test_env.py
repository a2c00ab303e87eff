"""The PettingZoo battery on every shipped layout, plus our own checks of the environment."""

from __future__ import annotations

import os
import pickle
from functools import partial
from types import SimpleNamespace

import numpy as np
import pettingzoo
import pytest
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, render_test

import overcooked_pz
from overcooked_pz import layout_names, load_layout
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
