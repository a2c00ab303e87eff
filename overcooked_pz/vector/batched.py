"""The batched kitchen as a training environment: step, observe, reward, reset at the horizon.

    from overcooked_pz.vector import BatchedKitchen
    kitchens = BatchedKitchen("cramped_room", num_envs=1024, obs_type="grid")
    obs = kitchens.reset()                        # [N, players, W, H, C]
    out = kitchens.step(actions)                  # actions [N, players] of 0..5
    out.obs, out.sparse, out.shaped, out.done     # rewards [N, players]; done [N]

A kitchen whose clock reaches ``horizon`` is reset in the same step (``done`` marks it, and
``out.obs`` is its new first observation; ``final_obs=True`` keeps the last one too). Every
kitchen starts at the layout's start, so all of them finish together unless states are set
(:meth:`BatchedKitchen.set_state`, which refuses what ``env.reset(options={"state": ...})`` refuses).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState, check_state
from overcooked_pz.vector.kitchen import VectorKitchen
from overcooked_pz.vector.observe import BatchObserver

OBS_TYPES = ("grid", "vector", "both", "none")


@dataclass(frozen=True)
class BatchStep:
    """What one batched step returns. ``obs`` is a view the next step overwrites (copy to keep);
    a dict ``{"grid", "vector"}`` for ``obs_type="both"``, None for ``"none"``."""

    obs: object
    sparse: np.ndarray
    shaped: np.ndarray
    done: np.ndarray
    final_obs: object = None


class BatchedKitchen:
    """``num_envs`` kitchens with observations and automatic reset (see the module docstring)."""

    def __init__(
        self,
        layout: str | Layout = "cramped_room",
        num_envs: int = 64,
        *,
        horizon: int = 400,
        old_dynamics: bool = False,
        obs_type: str = "grid",
    ) -> None:
        if isinstance(horizon, (bool, np.bool_)) or not isinstance(horizon, (int, np.integer)) or horizon < 1:
            raise ValueError(f"horizon must be a positive integer, got {horizon!r}")
        if obs_type not in OBS_TYPES:
            raise ValueError(f"obs_type {obs_type!r} is not one of {list(OBS_TYPES)}")
        self.kitchen = VectorKitchen(layout, num_envs, old_dynamics=old_dynamics)
        self.observer = BatchObserver(self.kitchen, int(horizon))
        self.horizon = int(horizon)
        self.obs_type = obs_type

    @property
    def layout(self) -> Layout:
        return self.kitchen.layout

    @property
    def num_envs(self) -> int:
        return self.kitchen.num_envs

    @property
    def num_players(self) -> int:
        return self.kitchen.num_players

    def observe(self) -> object:
        """The current observations (of the chosen type) of every agent."""
        if self.obs_type == "grid":
            return self.observer.grid()
        if self.obs_type == "vector":
            return self.observer.vector()
        if self.obs_type == "both":
            return {"grid": self.observer.grid(), "vector": self.observer.vector()}
        return None

    def reset(self) -> object:
        self.kitchen.reset()
        return self.observe()

    def set_state(self, index: int, state: OvercookedState | Mapping[str, Any]) -> None:
        """Overwrite kitchen ``index`` with ``state`` (an :class:`OvercookedState` or its JSON), checked
        as ``env.reset(options={"state": ...})`` checks it, horizon included; the batch's orders too."""
        if not isinstance(state, OvercookedState):
            state = OvercookedState.from_dict(state, recipe_time=self.layout.recipe_book.time)
        self.kitchen.set_state(index, check_state(state, self.layout, self.horizon))

    def step(self, actions: np.ndarray, *, final_obs: bool = False) -> BatchStep:
        sparse, shaped = self.kitchen.transition(actions)
        done = self.kitchen.timestep >= self.horizon
        last = None
        if done.any():
            if final_obs:
                last = _copy(self.observe())
            self.kitchen.reset(done)
        return BatchStep(self.observe(), sparse, shaped, done, last)


def _copy(obs: object) -> object:
    if isinstance(obs, dict):
        return {k: v.copy() for k, v in obs.items()}
    return None if obs is None else np.array(obs, copy=True)
