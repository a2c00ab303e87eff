"""Scripted partners driving many kitchens at once: one joint-action source for N kitchens of a
layout (the greedy stream of the batched kitchen's differential checks)."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from baselines.greedy import GreedyAgent
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState


def greedy_joint_actions(
    layout: Layout, num_envs: int, *, old_dynamics: bool = False, noise: float = 0.15, seed: int = 0
) -> Callable[[int, Sequence[OvercookedState]], np.ndarray]:
    """``(step, states) -> [N, players]``: a noisy :class:`GreedyAgent` per player and kitchen,
    seeded apart (``seed``, kitchen, player) so the kitchens diverge."""
    teams = [
        [GreedyAgent(noise=noise, old_dynamics=old_dynamics) for _ in range(layout.num_players)]
        for _ in range(num_envs)
    ]
    for e, team in enumerate(teams):
        for i, agent in enumerate(team):
            agent.reset(layout, i, seed * 100_000 + e * 10 + i)

    def choose(t: int, states: Sequence[OvercookedState]) -> np.ndarray:
        return np.array([[a.act(s, None) for a in team] for team, s in zip(teams, states)], dtype=np.int64)

    return choose
