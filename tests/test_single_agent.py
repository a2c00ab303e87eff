"""The Gymnasium single-agent view: registry, env checker, partner behaviour, determinism."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.env import ENV_ID, register_envs
from overcooked_pz.policy import Policy
from overcooked_pz.single_agent import SingleAgentKitchen


class Talker(Policy):
    name = "talker"

    def act(self, state, clock) -> int:
        if state.timestep == 0:
            self.send("hello", timestep=0)
        return ACTION_STAY


@pytest.fixture(scope="module", autouse=True)
def registered() -> None:
    register_envs()
    register_envs()  # twice is harmless


@pytest.mark.parametrize("obs_type", ["grid", "vector", "dict"])
def test_check_env_passes(obs_type: str) -> None:
    env = gymnasium.make(
        ENV_ID,
        layout="cramped_room",
        partner="greedy",
        partner_params={"noise": 0.0} if obs_type == "grid" else {},
        agent_index=1,
        obs_type=obs_type,
        horizon=50,
    )
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


def test_partner_plays_and_episode_truncates() -> None:
    env = gymnasium.make(
        ENV_ID, layout="asymmetric_advantages", partner="greedy", agent_index=0, obs_type="vector", horizon=300
    )
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    total, steps, truncated = 0.0, 0, False
    partner_moves = set()
    while not truncated:
        obs, reward, terminated, truncated, info = env.step(ACTION_STAY)
        assert not terminated
        partner_moves.add(info["partner_action"])
        total += reward
        steps += 1
    assert steps == 300
    assert len(partner_moves) > 2
    assert total > 0, "a greedy partner delivers alone in asymmetric_advantages while we stay"
    env.close()


def test_same_seed_same_game() -> None:
    def run(seed: int) -> list[int]:
        env = gymnasium.make(
            ENV_ID, layout="cramped_room", partner="random", agent_index=0, obs_type="vector", horizon=30
        )
        env.reset(seed=seed)
        out = [env.step(ACTION_STAY)[4]["partner_action"] for _ in range(30)]
        env.close()
        return out

    assert run(1) == run(1) != run(2)


def test_partner_instance_messages_and_render() -> None:
    env = SingleAgentKitchen(
        layout="cramped_room", partner=Talker(), obs_type="grid", horizon=5, render_mode="rgb_array"
    )
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.int64(4))
    assert info["messages"] == ["hello"]
    frame = env.render()
    assert frame.ndim == 3
    assert frame.shape[2] == 3
    assert frame.dtype == np.uint8
    env.close()


def test_bad_arguments() -> None:
    with pytest.raises(ValueError, match="agent_index must be 0 or 1"):
        SingleAgentKitchen(partner="stay", agent_index=2)
    with pytest.raises(ValueError, match="partner_params is only for a partner given by name"):
        SingleAgentKitchen(partner=Talker(), partner_params={"x": 1})
