"""Evaluating a trained PPO policy on the batched kitchen, in self-play or beside any partner
(:mod:`baselines.ppo.partners`), e.g. a held-out human proxy in both seats."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import torch

from baselines.ppo.config import PPOConfig
from baselines.ppo.model import ActorCritic
from baselines.ppo.partners import Partner, joint_actions, learner_slots, make_partner, obs_type, split_obs, vector_size
from overcooked_pz.vector import BatchedKitchen


def mean_ci(values: list[float] | np.ndarray) -> tuple[float, float]:
    """Mean and the half-width of its normal-approximation 95% interval."""
    x = np.asarray(values, dtype=np.float64)
    if x.size == 0:
        return float("nan"), float("nan")
    half = 1.96 * x.std(ddof=1) / math.sqrt(x.size) if x.size > 1 else float("nan")
    return float(x.mean()), float(half)


def evaluate(
    model: ActorCritic, config: PPOConfig, episodes: int, seed: int = 12345, partner: Partner | None | str = "config"
) -> dict[str, Any]:
    """The trained policy (sampled actions) for ``episodes`` full games, in self-play or beside
    ``partner`` (default: the config's, seats alternating, so half the games in each seat): the
    team's sparse reward per episode, mean and 95% interval, and per learner seat."""
    if partner == "config":
        partner = make_partner(
            config.partner, config.partner_checkpoint, "alternate", config.layout, episodes, seed,
            vector_size(config.layout, config.horizon), config.old_dynamics,
        )  # fmt: skip
    kitchens = BatchedKitchen(
        config.layout, episodes, horizon=config.horizon, old_dynamics=config.old_dynamics,
        obs_type=obs_type(config.obs, partner),
    )  # fmt: skip
    obs = kitchens.reset()
    generator = torch.Generator(device="cpu").manual_seed(seed)
    totals = np.zeros(episodes)
    slots = learner_slots(episodes, partner)
    for _ in range(config.horizon):
        mine, vector = split_obs(obs, config.obs)
        x = torch.from_numpy(mine[slots].reshape(len(slots[0]), -1)).to(device=config.device, dtype=torch.float32)
        with torch.no_grad():
            logits, _ = model(x)
            probs = torch.softmax(logits.cpu(), dim=-1)
            action = torch.multinomial(probs, 1, generator=generator).squeeze(-1)
        out = kitchens.step(joint_actions(kitchens, partner, action.numpy(), slots, vector))
        totals += out.sparse.sum(axis=1)
        obs = out.obs
    mean, half = mean_ci(totals)
    result: dict[str, Any] = {
        "partner": "self" if partner is None else config.partner,
        "episodes": episodes,
        "sparse_mean": round(mean, 2),
        "sparse_ci95": round(half, 2),
        "soups_mean": round(mean / 20, 2),
    }
    if partner is not None:
        for seat in (0, 1):
            m, h = mean_ci(totals[slots[1] == seat])
            result[f"learner_seat{seat}"] = {"episodes": int((slots[1] == seat).sum()), "sparse_mean": round(m, 2),
                                             "sparse_ci95": None if math.isnan(h) else round(h, 2)}  # fmt: skip
    return result
