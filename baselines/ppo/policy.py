"""The ``ppo`` partner: a trained self-play PPO policy, loaded from its folder, as a
:class:`~overcooked_pz.policy.Policy` (so sweeps pair it with MonTA, SAA, GA like any partner).

    {name: ppo, params: {checkpoint: runs/ppo_cramped}}
    {name: ppo, params: {checkpoint: forced_coordination_bc}}   # a shipped policy, by name

The shipped policies (``baselines/ppo/checkpoints``): ``cramped_room`` (self-play, new dynamics,
``configs/ppo_cramped.yaml``) and, for Carroll et al.'s reproduction (old dynamics;
docs/results/carroll.md), ``<layout>_sp`` (self-play) and ``<layout>_bc`` (trained beside the
layout's BC model) for the five classic layouts.

It sees what it was trained on (the lossless grid, or the feature vector, of its player) and
samples its action from the network's distribution with the policy's seeded generator
(``sample: false`` takes the most likely action instead).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.observations import feature_vector, lossless_grid
from overcooked_pz.policy import Policy
from overcooked_pz.state import OvercookedState

CHECKPOINTS = Path(__file__).parent / "checkpoints"
SHIPPED = CHECKPOINTS / "cramped_room"
"""The policy trained by ``configs/ppo_cramped.yaml`` (shipped: it is small)."""


def shipped_policies() -> list[str]:
    """The names of the shipped policies (folders of ``baselines/ppo/checkpoints``)."""
    return sorted(p.parent.name for p in CHECKPOINTS.glob("*/meta.json"))


def resolve_checkpoint(checkpoint: str | Path) -> Path:
    """A policy folder: ``checkpoint`` itself when it exists, else the shipped policy of that name."""
    path = Path(checkpoint)
    if path.exists() or path.is_absolute() or len(path.parts) != 1:
        return path
    if (CHECKPOINTS / path / "meta.json").exists():
        return CHECKPOINTS / path
    raise UserError(f"ppo: checkpoint: {str(checkpoint)!r} is neither a folder nor a shipped policy "
                    f"({', '.join(shipped_policies())})")  # fmt: skip


class PPOPolicy(Policy):
    """A trained PPO actor (see the module docstring)."""

    name = "ppo"

    def __init__(self, checkpoint: str = str(SHIPPED), sample: bool = True, device: str = "cpu") -> None:
        super().__init__()
        from baselines.ppo.model import load_policy

        self.model, self.meta = load_policy(resolve_checkpoint(checkpoint), device)
        self.checkpoint = str(checkpoint)
        self.sample = sample
        self.device = device
        self.horizon = int(self.meta.get("horizon", 400))
        self.obs_kind = self.meta.get("obs", "grid")

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        size = int(np.prod(self._observe(layout, _start(layout)).shape))
        if size != self.model.obs_size:
            raise UserError(
                f"ppo: {self.checkpoint} was trained on {self.meta.get('layout')} ({self.model.obs_size} inputs); "
                f"layout {layout.name} gives {size}: train a policy on it (overcooked-pz train-ppo)"
            )

    def _observe(self, layout: Layout, state: OvercookedState) -> np.ndarray:
        if self.obs_kind == "vector":
            return feature_vector(layout, state, self.index, self.horizon)
        return lossless_grid(layout, state, self.index, self.horizon)

    def act(self, state: OvercookedState, clock: Any) -> int:
        import torch

        assert self.layout is not None, "reset() first"
        x = torch.as_tensor(self._observe(self.layout, state).reshape(1, -1), dtype=torch.float32, device=self.device)
        with torch.no_grad():
            logits, _ = self.model(x)
        probs = torch.softmax(logits[0].double(), dim=-1).cpu().numpy()
        if not self.sample:
            return int(probs.argmax())
        return int(min(np.searchsorted(np.cumsum(probs), self.rng.random() * probs.sum()), len(probs) - 1))


def _start(layout: Layout) -> OvercookedState:
    from overcooked_pz.rules import initial_state

    return initial_state(layout)
