"""A Gymnasium ``VectorEnv`` over the batched kitchen, every agent one entry, for self-play.

    import gymnasium, overcooked_pz
    envs = gymnasium.make_vec("overcooked_pz/Kitchen-v0", num_envs=64, layout="cramped_room")
    obs, info = envs.reset(seed=0)                # [64, W, H, 26]: 32 kitchens x 2 agents
    obs, rew, term, trunc, info = envs.step(envs.action_space.sample())

Entry ``e * players + p`` is agent ``p`` of kitchen ``e`` (``num_envs`` must be a multiple of
the layout's players). Rewards are those of :class:`overcooked_pz.env.KitchenEnv`: the team's
sparse reward by default (``reward="individual"``: each agent's own), plus
``shaped_reward_coef`` times the shaped one; ``info`` carries ``sparse_reward`` and
``shaped_reward`` per entry. Episodes truncate at ``horizon`` and reset in the same step
(``autoreset_mode`` SAME_STEP; ``info["final_obs"]`` holds the last observations then). The
single-agent view with a partner policy stays ``gymnasium.make(...)``; vectorise it with
``vectorization_mode="sync"``.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector.utils import batch_space

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.layout import Layout
from overcooked_pz.observations import ENCODERS
from overcooked_pz.vector.batched import BatchedKitchen
from overcooked_pz.vector.kitchen import check_num_envs

SINGLE_AGENT_ONLY = ("partner", "partner_params", "agent_index", "partner_clock")


class KitchenVectorEnv(gymnasium.vector.VectorEnv):
    """Self-play over ``num_envs // players`` batched kitchens (see the module docstring)."""

    metadata = {"autoreset_mode": gymnasium.vector.AutoresetMode.SAME_STEP, "render_modes": []}

    def __init__(
        self,
        num_envs: int = 2,
        layout: str | Layout = "cramped_room",
        obs_type: str = "grid",
        horizon: int = 400,
        old_dynamics: bool = False,
        reward: str = "team",
        shaped_reward_coef: float = 0.0,
        copy: bool = True,
    ) -> None:
        if obs_type not in ("grid", "vector"):
            raise ValueError(f"obs_type {obs_type!r}: the vector env offers 'grid' or 'vector'")
        if reward not in ("team", "individual"):
            raise ValueError(f"reward must be 'team' or 'individual', got {reward!r}")
        probe = BatchedKitchen(layout, 1, horizon=horizon, old_dynamics=old_dynamics, obs_type="none")
        players = probe.num_players
        check_num_envs(num_envs, players)
        self.kitchens = BatchedKitchen(
            probe.layout, num_envs // players, horizon=horizon, old_dynamics=old_dynamics, obs_type=obs_type
        )
        self.num_envs = int(num_envs)
        self.num_players = players
        self.reward_mode = reward
        self.shaped_reward_coef = float(shaped_reward_coef)
        self.copy = copy
        self.single_observation_space = ENCODERS[obs_type].space(probe.layout, players)
        self.single_action_space = spaces.Discrete(NUM_ACTIONS)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = None

    def _flat(self, obs: np.ndarray) -> np.ndarray:
        flat = obs.reshape((self.num_envs, *obs.shape[2:]))
        return flat.copy() if self.copy else flat

    def reset(self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None):
        """Every kitchen back to the layout's start (the kitchen has no randomness; ``seed``
        seeds the action spaces)."""
        super().reset(seed=seed)
        if seed is not None:
            self.action_space.seed(seed if isinstance(seed, int) else seed[0])
        return self._flat(self.kitchens.reset()), {}

    def step(self, actions: Any):
        actions = np.asarray(actions)
        if actions.shape != (self.num_envs,):
            raise ValueError(f"actions must have shape ({self.num_envs},), got {actions.shape}")
        joint = actions.reshape(self.kitchens.num_envs, self.num_players)
        out = self.kitchens.step(joint, final_obs=True)
        coef = self.shaped_reward_coef
        if self.reward_mode == "team":
            team = out.sparse.sum(axis=1) + coef * out.shaped.sum(axis=1)
            rewards = np.repeat(team, self.num_players).astype(np.float64)
        else:
            rewards = (out.sparse + coef * out.shaped).reshape(-1).astype(np.float64)
        truncated = np.repeat(out.done, self.num_players)
        terminated = np.zeros(self.num_envs, dtype=bool)
        infos: dict[str, Any] = {"sparse_reward": out.sparse.reshape(-1), "shaped_reward": out.shaped.reshape(-1)}
        if out.final_obs is not None:
            infos["final_obs"] = out.final_obs.reshape((self.num_envs, *out.final_obs.shape[2:]))
            infos["_final_obs"] = truncated
        return self._flat(out.obs), rewards, terminated, truncated, infos


def make_vector_env(num_envs: int = 2, **kwargs: Any) -> KitchenVectorEnv:
    """``gymnasium.make_vec``'s entry point for ``overcooked_pz/Kitchen-v0``."""
    given = [k for k in SINGLE_AGENT_ONLY if k in kwargs]
    if given:
        raise ValueError(
            f"{', '.join(given)}: the vector entry point is self-play (every agent an entry); for a partner "
            "policy use gymnasium.make_vec(..., vectorization_mode='sync')"
        )
    return KitchenVectorEnv(num_envs, **kwargs)
