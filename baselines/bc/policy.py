"""The ``bc`` and ``human_proxy`` partners (Carroll et al. 2019): behaviour-cloned people.

    {name: bc}                              # the layout's shipped BC model (learned from the train games)
    {name: human_proxy}                     # the layout's human proxy (learned from the test games)
    {name: bc, params: {checkpoint: DIR}}   # a model of your own (overcooked-pz train-bc)

Both sample their action from the network's softmax (of the logits over ``temperature``, 1 unless
given or set in the model's ``meta.json``; the stay action's weight multiplied by ``stay_weight``,
1 unless given or set there) with the policy's seeded generator, and
are unstuck as in Carroll et al.: when the state (every player's cell, facing and held item) has
not changed for ``unstuck_ticks`` ticks, the actions taken in those ticks are ruled out for this
one. The models were trained on games played under the 2019 rules: play them with
``old_dynamics: true`` (recorded in the model's ``meta.json``). Numpy only, no torch.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Any

import numpy as np

from baselines.bc.model import BCModel, load_model
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Policy
from overcooked_pz.rules import initial_state
from overcooked_pz.state import OvercookedState

CHECKPOINTS = Path(__file__).parent / "checkpoints"
"""The shipped models: ``checkpoints/<layout>/{bc,human_proxy}/`` for the five classic layouts."""


def default_checkpoint(layout: str, role: str) -> Path:
    """The shipped model of ``role`` for ``layout`` (refused in one line when there is none)."""
    folder = CHECKPOINTS / layout / role
    if not (folder / "meta.json").is_file():
        shipped = sorted(p.name for p in CHECKPOINTS.iterdir() if p.is_dir()) if CHECKPOINTS.is_dir() else []
        raise UserError(
            f"{role}: no shipped model for layout {layout} (shipped: {', '.join(shipped)}); "
            f"train one with overcooked-pz train-bc and pass params: {{checkpoint: DIR}}"
        )
    return folder


def _key(state: OvercookedState) -> tuple:
    return tuple((p.position, p.orientation, None if p.held is None else p.held.name) for p in state.players)


class BCPolicy(Policy):
    """A behaviour-cloned person (see the module docstring); ``role`` picks the default model."""

    name = "bc"
    role = "bc"

    def __init__(
        self,
        checkpoint: str | None = None,
        sample: bool = True,
        unstuck_ticks: int | None = None,
        temperature: float | None = None,
        stay_weight: float | None = None,
    ) -> None:
        super().__init__()
        if temperature is not None and not temperature > 0:
            raise UserError(f"{self.name}: temperature: expected a positive number, got {temperature!r:.20}")
        if stay_weight is not None and not 0 <= stay_weight <= 1:
            raise UserError(f"{self.name}: stay_weight: expected a number from 0 to 1, got {stay_weight!r:.20}")
        self.stay_weight = stay_weight
        self.checkpoint = checkpoint
        self.sample = sample
        self.unstuck_ticks = unstuck_ticks
        self.temperature = temperature
        self.model: BCModel | None = None
        if checkpoint is not None:
            self.model = load_model(checkpoint)
        self._history: deque[tuple[tuple, int]] = deque()

    @property
    def trained_games(self) -> frozenset[str]:
        """The human games the model learned from (never evaluate it on them)."""
        model = self.model
        return frozenset((model.meta.get("trained_on") or {}).get("games", ())) if model else frozenset()

    def reset(self, layout: Layout, index: int, seed: int | None = None) -> None:
        super().reset(layout, index, seed)
        if self.checkpoint is None and (self.model is None or self.model.meta.get("layout") != layout.name):
            self.model = load_model(default_checkpoint(layout.name, self.role))
        assert self.model is not None
        if layout.num_players != 2:
            raise UserError(
                f"{self.name}: learned from two-player games; layout {layout.name} has {layout.num_players}"
            )
        size = self.model.observe(layout, initial_state(layout), index).shape[0]
        if size != self.model.obs_size:
            raise UserError(
                f"{self.name}: the model learned on {self.model.meta.get('layout')} ({self.model.obs_size} inputs); "
                f"layout {layout.name} gives {size}"
            )
        k = self.unstuck_ticks if self.unstuck_ticks is not None else int(self.model.meta.get("unstuck_ticks", 3))
        self._history = deque(maxlen=max(k, 1))
        self._k = k

    def probabilities(self, state: OvercookedState) -> np.ndarray:
        """This tick's action distribution, the unstuck rule applied (does not record the tick)."""
        assert self.layout is not None and self.model is not None, "reset() first"
        obs = self.model.observe(self.layout, state, self.index)
        t = self.temperature if self.temperature is not None else float(self.model.meta.get("temperature", 1.0))
        z = self.model.logits(obs).astype(np.float64) / t
        probs = np.exp(z - z.max())
        w = self.stay_weight if self.stay_weight is not None else float(self.model.meta.get("stay_weight", 1.0))
        if w < 1.0 and probs.sum() > probs[ACTION_STAY]:
            probs[ACTION_STAY] *= w
        key = _key(state)
        if self._k > 0 and len(self._history) == self._k and all(h == key for h, _ in self._history):
            allowed = probs.copy()
            allowed[[a for _, a in self._history]] = 0.0
            if allowed.sum() > 0:
                probs = allowed
                self.stats.count("unstuck")
        return probs / probs.sum()

    def act(self, state: OvercookedState, clock: Any) -> int:
        probs = self.probabilities(state)
        if self.sample:
            action = int(min(np.searchsorted(np.cumsum(probs), self.rng.random()), len(probs) - 1))
        else:
            action = int(probs.argmax())
        if self._k > 0:
            self._history.append((_key(state), action))
        return action


class HumanProxyPolicy(BCPolicy):
    """The human proxy: the same model, learned from the test games (the partner to evaluate with)."""

    name = "human_proxy"
    role = "human_proxy"
