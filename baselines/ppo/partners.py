"""The partner a PPO learner trains (or is evaluated) beside in the batched kitchen.

* ``self``: self-play, no partner (both seats are the learner);
* ``bc`` / ``human_proxy``: a behaviour-cloned human model (:class:`baselines.bc.model.BCModel`,
  numpy; the layout's shipped one or ``partner_checkpoint``), batched: one forward pass over every
  kitchen's partner observation (the model's encoding from the partner's own seat: ``vector`` from
  the batched kitchen, ``featurized`` from :class:`overcooked_pz.vector.featurize.BatchFeaturizer`), actions
  sampled from the softmax with the partner's seeded generator, unstuck as the scalar policy is;
* any registered policy by name (``greedy``, ``random``, ...): one scalar policy per kitchen, run
  alongside the batch on each kitchen's :class:`~overcooked_pz.state.OvercookedState` (the batched
  kitchen's states are the scalar ones, so the rules are the same; ~0.6 ms a kitchen-step for GA).

The partner's seat per kitchen is ``alternate`` (kitchen ``i`` has it in seat ``i % 2``) or
``random`` (drawn again at every episode start). The partner holds its own generator, so its
stream does not depend on the learner's, and its state is plain data a checkpoint can store.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Protocol

import numpy as np

from overcooked_pz.constants import NUM_ACTIONS
from overcooked_pz.errors import UserError
from overcooked_pz.policy import Policy
from overcooked_pz.vector import BatchedKitchen
from overcooked_pz.vector.featurize import BatchFeaturizer


class Partner(Protocol):
    """What the trainer asks of a partner."""

    needs_vector: bool
    """Whether :meth:`act` reads the batched ``vector`` observations."""
    seats: np.ndarray
    """``[N]`` the partner's seat in each kitchen (the learner has the other)."""

    def act(self, kitchens: BatchedKitchen, vector: np.ndarray | None) -> np.ndarray:
        """``[N]`` the partner's actions for this tick."""

    def episode_start(self, mask: np.ndarray, kitchens: BatchedKitchen) -> None:
        """Kitchens ``mask`` begin a new episode (seats redrawn, scalar policies reset)."""

    def state(self) -> dict[str, Any]:
        """Plain data (ints, strings, lists) to resume from; see :meth:`load_state`."""

    def load_state(self, state: dict[str, Any]) -> None: ...


def sample(probs: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """One action per row of ``probs`` (inverse CDF of one uniform draw per row)."""
    cdf = np.cumsum(probs, axis=1)
    u = rng.random(len(probs))[:, None] * cdf[:, -1:]
    return np.minimum((cdf < u).sum(axis=1), NUM_ACTIONS - 1)


class _Seating:
    """The partner's seat per kitchen and the partner's generator."""

    def __init__(self, num_envs: int, seating: str, rng: np.random.Generator) -> None:
        self.num_envs, self.seating, self.rng = num_envs, seating, rng
        self.seats = np.arange(self.num_envs) % 2
        if self.seating == "random":
            self.seats = self.rng.integers(0, 2, self.num_envs)

    def redraw(self, mask: np.ndarray) -> None:
        if self.seating == "random" and mask.any():
            self.seats[mask] = self.rng.integers(0, 2, int(mask.sum()))

    def state(self) -> dict[str, Any]:
        return {"rng": self.rng.bit_generator.state, "seats": [int(s) for s in self.seats]}

    def load_state(self, state: dict[str, Any]) -> None:
        self.rng.bit_generator.state = state["rng"]
        self.seats = np.asarray(state["seats"], dtype=np.int64)


class BCPartner(_Seating):
    """A BC model stepping in every kitchen at once (see the module docstring), unstuck as the
    scalar ``bc`` policy is (:mod:`baselines.bc.policy`): when a kitchen's players (cell, facing,
    held item) have not changed for ``unstuck_ticks`` ticks, the partner's actions of those ticks
    are ruled out for this one."""

    needs_vector = True

    def __init__(
        self, model: Any, num_envs: int, seating: str, rng: np.random.Generator, unstuck_ticks: int | None = None
    ) -> None:
        super().__init__(num_envs, seating, rng)
        self.model = model
        self.k = int(model.meta.get("unstuck_ticks", 3)) if unstuck_ticks is None else unstuck_ticks
        self._keys = np.zeros((num_envs, max(self.k, 1), 6), dtype=np.int64)
        self._acts = np.zeros((num_envs, max(self.k, 1)), dtype=np.int64)
        self._count = np.zeros(num_envs, dtype=np.int64)
        self._featurizer: BatchFeaturizer | None = None

    @staticmethod
    def _key(kitchens: BatchedKitchen) -> np.ndarray:
        k = kitchens.kitchen
        return np.concatenate([k.pos, k.ori, k.held.astype(np.int64)], axis=1).astype(np.int64)

    def probabilities(self, kitchens: BatchedKitchen, vector: np.ndarray) -> np.ndarray:
        """``[N, 6]`` this tick's distribution per kitchen, the unstuck rule applied."""
        if getattr(self.model, "obs_type", "vector") == "vector":
            obs = vector[np.arange(self.num_envs), self.seats]
        elif self.model.obs_type == "featurized":  # batched, equal to the scalar featuriser's
            if self._featurizer is None or self._featurizer.kitchen is not kitchens.kitchen:
                self._featurizer = BatchFeaturizer(kitchens.kitchen)
            obs = self._featurizer.observe()[np.arange(self.num_envs), self.seats]
        else:  # any other encoding: built per kitchen from its state (baselines.bc.model.observation_batch)
            k = kitchens.kitchen
            obs = self.model.observations([(kitchens.layout, k.get_state(i), int(s)) for i, s in enumerate(self.seats)])
        probs = self.model.probabilities(obs).astype(np.float64)
        if self.k > 0:
            stuck = (self._count == self.k) & (self._keys == self._key(kitchens)[:, None]).all(axis=(1, 2))
            rows = np.flatnonzero(stuck)
            if rows.size:
                allowed = probs[rows].copy()
                allowed[np.arange(rows.size)[:, None], self._acts[rows]] = 0.0
                keep = allowed.sum(axis=1) > 0
                probs[rows[keep]] = allowed[keep]
        return probs / probs.sum(axis=1, keepdims=True)

    def act(self, kitchens: BatchedKitchen, vector: np.ndarray | None) -> np.ndarray:
        assert vector is not None, "the BC partner reads vector observations"
        actions = sample(self.probabilities(kitchens, vector), self.rng)
        if self.k > 0:
            self._keys[:, :-1], self._acts[:, :-1] = self._keys[:, 1:].copy(), self._acts[:, 1:].copy()
            self._keys[:, -1], self._acts[:, -1] = self._key(kitchens), actions
            self._count = np.minimum(self._count + 1, self.k)
        return actions

    def episode_start(self, mask: np.ndarray, kitchens: BatchedKitchen) -> None:
        self.redraw(mask)
        self._count[mask] = 0

    def state(self) -> dict[str, Any]:
        return {**super().state(), "keys": self._keys.tolist(), "acts": self._acts.tolist(),
                "count": self._count.tolist()}  # fmt: skip

    def load_state(self, state: dict[str, Any]) -> None:
        super().load_state(state)
        self._keys = np.asarray(state["keys"], dtype=np.int64).reshape(self._keys.shape)
        self._acts = np.asarray(state["acts"], dtype=np.int64).reshape(self._acts.shape)
        self._count = np.asarray(state["count"], dtype=np.int64)


class PolicyPartner(_Seating):
    """One scalar :class:`~overcooked_pz.policy.Policy` per kitchen, run alongside the batch.
    On resume the policies start afresh (their plans are not checkpointed; the kitchens are)."""

    needs_vector = False

    def __init__(
        self, name: str, num_envs: int, seating: str, rng: np.random.Generator, old_dynamics: bool = False,
        params: dict[str, Any] | None = None,
    ) -> None:  # fmt: skip
        from overcooked_pz.plugins import make_policy, policy_parameters

        super().__init__(num_envs, seating, rng)
        params = {**({"old_dynamics": old_dynamics} if "old_dynamics" in policy_parameters(name) else {}), **(params or {})}
        self.name = name
        self.policies: list[Policy] = [make_policy(name, **params) for _ in range(num_envs)]
        self._fresh = np.ones(num_envs, dtype=bool)

    def act(self, kitchens: BatchedKitchen, vector: np.ndarray | None) -> np.ndarray:
        if self._fresh.any():
            self._reset(self._fresh, kitchens)
        k = kitchens.kitchen
        return np.array([p.act(k.get_state(i), None) for i, p in enumerate(self.policies)], dtype=np.int64)

    def episode_start(self, mask: np.ndarray, kitchens: BatchedKitchen) -> None:
        self.redraw(mask)
        self._fresh |= mask

    def _reset(self, mask: np.ndarray, kitchens: BatchedKitchen) -> None:
        seeds = self.rng.integers(0, 2**31, int(mask.sum()))
        for i, seed in zip(np.flatnonzero(mask), seeds):
            self.policies[i].reset(kitchens.layout, int(self.seats[i]), seed=int(seed))
        self._fresh[:] = False

    def load_state(self, state: dict[str, Any]) -> None:
        super().load_state(state)
        self._fresh[:] = True


BATCHED_BC = ("bc", "human_proxy")
"""Partner names stepped as a batched BC model (default model: the layout's shipped one of that role)."""


def bc_folder(partner: str, checkpoint: str | None, layout: str) -> Path:
    """The BC checkpoint folder a config names (default: the layout's shipped model of that role)."""
    if checkpoint:
        return Path(checkpoint)
    from baselines.bc.policy import default_checkpoint

    return default_checkpoint(layout, partner)


def load_bc(folder: Path, layout: str, obs_size: int) -> Any:
    """A BC model checked to fit ``layout`` (a ``vector`` model: its vector observation; one line
    naming the folder if not)."""
    try:
        from baselines.bc.model import load_model
    except ImportError as exc:
        raise UserError(f"partner: bc needs baselines.bc ({exc})") from None
    if not (folder / "meta.json").exists():
        raise UserError(f"partner_checkpoint: {folder}: no BC model there (meta.json missing); train one with train-bc")
    model = load_model(folder)
    trained_on = model.meta.get("layout")
    if trained_on not in (None, layout):
        raise UserError(
            f"partner_checkpoint: {folder}: a BC model of {trained_on!r}, the config's layout is {layout!r}"
        )
    if getattr(model, "obs_type", "vector") == "vector" and model.obs_size != obs_size:
        raise UserError(
            f"partner_checkpoint: {folder}: the model reads {model.obs_size} numbers, {layout}'s vector has {obs_size}"
        )
    return model


def make_partner(
    partner: str, checkpoint: str | None, seating: str, layout: str, num_envs: int, seed: int, vector_size: int,
    old_dynamics: bool = False,
) -> Partner | None:  # fmt: skip
    """The partner a config names (None for self-play); ``vector_size``: the layout's vector
    observation's; ``old_dynamics`` goes to a policy that plans with the rules (GA)."""
    if partner == "self":
        return None
    rng = np.random.default_rng([seed, 0x9A27])
    if partner in BATCHED_BC:
        return BCPartner(load_bc(bc_folder(partner, checkpoint, layout), layout, vector_size), num_envs, seating, rng)
    return PolicyPartner(partner, num_envs, seating, rng, old_dynamics)


def vector_size(layout: str, horizon: int) -> int:
    """How many numbers the layout's ``vector`` observation has."""
    from overcooked_pz.layout import load_layout
    from overcooked_pz.observations import feature_vector
    from overcooked_pz.rules import initial_state

    lay = load_layout(layout)
    return int(feature_vector(lay, initial_state(lay), 0, horizon).size)


def obs_type(learner_obs: str, partner: Partner | None) -> str:
    """The batched kitchen's observations: the learner's, and the vector too for a BC partner."""
    return "both" if partner is not None and partner.needs_vector and learner_obs != "vector" else learner_obs


def learner_slots(num_envs: int, partner: Partner | None) -> tuple[np.ndarray, np.ndarray]:
    """(kitchen, seat) of every learner actor: both seats in self-play (kitchen-major, as
    ``obs.reshape(N * 2, ...)``), else the seat the partner leaves free."""
    if partner is None:
        return np.repeat(np.arange(num_envs), 2), np.tile(np.arange(2), num_envs)
    return np.arange(num_envs), 1 - partner.seats


def split_obs(obs: Any, kind: str) -> tuple[np.ndarray, np.ndarray | None]:
    """(the learner's observations, the vector ones or None) of what the kitchen returned."""
    if isinstance(obs, dict):
        return obs[kind], obs["vector"]
    return obs, obs if kind == "vector" else None


def joint_actions(
    kitchens: BatchedKitchen, partner: Partner | None, learner: np.ndarray, slots: tuple[np.ndarray, np.ndarray],
    vector: np.ndarray | None,
) -> np.ndarray:  # fmt: skip
    """``[N, 2]`` actions: the learner's in its slots, the partner's in its seats."""
    joint = np.zeros((kitchens.num_envs, 2), dtype=np.int64)
    joint[slots] = learner
    if partner is not None:
        joint[np.arange(kitchens.num_envs), partner.seats] = partner.act(kitchens, vector)
    return joint
