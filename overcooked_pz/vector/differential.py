"""The proof that the batched kitchen is the scalar one: run both on the same joint actions and
compare every batch entry's state, rewards, done flag and observations after every step.

Used by ``tests/test_vector.py`` (small batches) and ``scripts/check_vector.py`` (256 kitchens x
400 steps on every shipped layout). A mismatch raises :class:`Mismatch` naming the env index,
the step and the field, e.g. ``env 3, step 17: grid[agent 0][x=2, y=1, channel 12]: batched 1,
scalar 0``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from overcooked_pz.layout import Layout, load_layout
from overcooked_pz.observations import feature_vectors, lossless_grids
from overcooked_pz.rules import initial_state, step
from overcooked_pz.state import OvercookedState
from overcooked_pz.vector.batched import BatchedKitchen

ActionSource = Callable[[int, Sequence[OvercookedState]], np.ndarray]
"""``(step, scalar states) -> [N, players]`` joint actions for the next step."""
BatchActionSource = Callable[[int, dict[str, np.ndarray], BatchedKitchen], np.ndarray]
"""``(step, the batched kitchen's observations {"grid", "vector"}, the batched kitchen) -> [N,
players]`` joint actions: a policy stepping inside the batched kitchen, as a training partner does
(a ``featurized`` BC partner reads the kitchen's arrays)."""


class Mismatch(AssertionError):
    """The batched and the scalar kitchen disagree (the message says where)."""


@dataclass(frozen=True)
class DifferentialResult:
    layout: str
    old_dynamics: bool
    num_envs: int
    steps: int
    transitions: int
    """Kitchen-steps compared (num_envs x steps)."""
    deliveries: int
    resets: int


def random_actions(num_envs: int, num_players: int, seed: int = 0, interact_bias: float = 0.0) -> ActionSource:
    """Uniform joint actions (``interact_bias`` adds that probability of interacting)."""
    rng = np.random.default_rng(seed)

    def choose(t: int, states: Sequence[OvercookedState]) -> np.ndarray:
        actions = rng.integers(0, 6, size=(num_envs, num_players))
        if interact_bias:
            actions[rng.random((num_envs, num_players)) < interact_bias] = 5
        return actions

    return choose


def run_differential(
    layout: str | Layout,
    num_envs: int,
    steps: int,
    actions: ActionSource | None,
    *,
    old_dynamics: bool = False,
    horizon: int = 400,
    check_obs: bool = True,
    batch_actions: BatchActionSource | None = None,
) -> DifferentialResult:
    """Step both kitchens ``steps`` times; raise :class:`Mismatch` at the first difference.
    ``batch_actions`` (instead of ``actions``) chooses from the batched kitchen's observations."""
    if (actions is None) == (batch_actions is None):
        raise ValueError("give exactly one of actions and batch_actions")
    layout = load_layout(layout)
    batch = BatchedKitchen(layout, num_envs, horizon=horizon, old_dynamics=old_dynamics, obs_type="both")
    obs = batch.reset()
    states = [initial_state(layout)] * num_envs
    _compare_all(batch, states, obs, None, None, None, horizon, -1, check_obs)
    deliveries = resets = 0
    for t in range(steps):
        joint = np.asarray(actions(t, states) if actions is not None else batch_actions(t, obs, batch))
        out = batch.step(joint)
        infos, dones = [], []
        for e in range(num_envs):
            state, info = step(layout, states[e], [int(a) for a in joint[e]], old_dynamics=old_dynamics)
            done = state.timestep >= horizon
            if done:
                state = initial_state(layout)
                resets += 1
            deliveries += sum(1 for r in info.sparse_by_agent if r)
            states[e] = state
            infos.append(info)
            dones.append(done)
        _compare_all(batch, states, out.obs, out, infos, dones, horizon, t, check_obs)
        obs = out.obs
    return DifferentialResult(layout.name, old_dynamics, num_envs, steps, num_envs * steps, deliveries, resets)


def _compare_all(batch, states, obs, out, infos, dones, horizon, t, check_obs) -> None:
    layout = batch.layout
    label = f"{layout.name}{' (old dynamics)' if batch.kitchen.old_dynamics else ''}"
    for e, state in enumerate(states):
        got = batch.kitchen.get_state(e)
        if got != state:
            raise Mismatch(f"{label}: env {e}, step {t}: {_state_difference(got, state)}")
    if out is not None:
        for field in ("sparse", "shaped"):
            theirs = np.array([getattr(info, f"{field}_by_agent") for info in infos], dtype=np.float64)
            mine = getattr(out, field).astype(np.float64)
            if not np.array_equal(mine, theirs):
                e = int(np.argwhere(mine != theirs)[0][0])
                raise Mismatch(
                    f"{label}: env {e}, step {t}: {field} reward by player: batched {tuple(mine[e])}, scalar {tuple(theirs[e])}"
                )
        theirs_done = np.array(dones)
        if not np.array_equal(out.done, theirs_done):
            e = int(np.argwhere(out.done != theirs_done)[0][0])
            raise Mismatch(f"{label}: env {e}, step {t}: done: batched {bool(out.done[e])}, scalar {dones[e]}")
    if not check_obs:
        return
    for kind, encode, axes in (
        ("grid", lossless_grids, ("x", "y", "channel")),
        ("vector", feature_vectors, ("index",)),
    ):
        theirs = np.stack([np.stack(encode(layout, state, horizon)) for state in states])
        mine = obs[kind]
        if mine.shape != theirs.shape or not np.array_equal(mine, theirs):
            if mine.shape != theirs.shape:
                raise Mismatch(f"{label}: step {t}: {kind} shape: batched {mine.shape}, scalar {theirs.shape}")
            e, agent = (int(v) for v in np.argwhere(mine != theirs)[0][:2])
            diff = _array_difference(mine[e, agent], theirs[e, agent], axes)
            raise Mismatch(f"{label}: env {e}, step {t}: {kind}[agent {agent}]{diff}")


def _array_difference(mine: np.ndarray, theirs: np.ndarray, axes: tuple[str, ...]) -> str:
    if mine.shape != theirs.shape:
        return f": shape: batched {mine.shape}, scalar {theirs.shape}"
    at = tuple(int(v) for v in np.argwhere(mine != theirs)[0])
    cell = ", ".join(f"{a}={v}" for a, v in zip(axes, at))
    return f"[{cell}]: batched {mine[at]}, scalar {theirs[at]}"


def _state_difference(got: OvercookedState, want: OvercookedState) -> str:
    if got.timestep != want.timestep:
        return f"timestep: batched {got.timestep}, scalar {want.timestep}"
    for i, (a, b) in enumerate(zip(got.players, want.players)):
        for field in ("position", "orientation", "held"):
            if getattr(a, field) != getattr(b, field):
                return f"players[{i}].{field}: batched {getattr(a, field)}, scalar {getattr(b, field)}"
    for pos in sorted(set(got.objects) | set(want.objects)):
        if got.objects.get(pos) != want.objects.get(pos):
            return f"objects[{pos}]: batched {got.objects.get(pos)}, scalar {want.objects.get(pos)}"
    return f"orders: batched {got.all_orders}/{got.bonus_orders}, scalar {want.all_orders}/{want.bonus_orders}"
