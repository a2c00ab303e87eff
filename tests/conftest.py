"""Shared test helpers."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def bc_stand_in(folder: Path, layout: str = "cramped_room", *, seed: int = 0, favour: int | None = None) -> Path:
    """A tiny random-weight BC checkpoint (``weights.npz`` + ``meta.json``, the format of
    :mod:`baselines.bc.model`) for ``layout``'s vector observation; ``favour`` makes it pick that
    action almost surely. A test stand-in, never a model."""
    from baselines.bc.model import BCModel, save_model
    from baselines.ppo.partners import vector_size

    rng = np.random.default_rng(seed)
    size = vector_size(layout, 400)
    weights = [rng.normal(0, 0.3, (size, 8)), np.zeros(8), rng.normal(0, 0.3, (8, 6)), np.zeros(6)]
    if favour is not None:
        weights[3][favour] = 50.0
    model = BCModel(
        tuple(np.asarray(w, dtype=np.float32) for w in weights),
        np.zeros(size, dtype=np.float32),
        np.ones(size, dtype=np.float32),
        {"layout": layout, "kind": "test stand-in", "old_dynamics": True},
    )
    return save_model(model, folder)
