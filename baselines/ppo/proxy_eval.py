"""Carroll et al. 2019's evaluation (their Figure 4): an agent beside the layout's held-out human
proxy (the BC model of the test split's games), in both seats, on the batched kitchen.

An agent is named by a short spec: ``ppo:FOLDER`` (a trained PPO policy), ``bc`` (the layout's
shipped BC model, from the train split), or any registered policy (``greedy``, ``stay``,
``random``, ``monta``...; ``params`` go to its constructor), which runs per kitchen beside the
batch on the kitchens' own states (:class:`baselines.ppo.partners.PolicyPartner`). Game ``i`` of a
seed puts the proxy in seat ``i % 2``, so an even number of games splits the seats evenly. Each
seed seeds the proxy's and the agent's generators, so two agents evaluated with the same seeds
meet the same proxy streams (the pairing of :func:`paired_difference`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from baselines.ppo.partners import BCPartner, PolicyPartner, bc_folder, load_bc, vector_size
from overcooked_pz.errors import UserError
from overcooked_pz.harness.intervals import bootstrap_interval, compare
from overcooked_pz.vector import BatchedKitchen

PROXY = "human_proxy"


@dataclass(frozen=True)
class SeedResult:
    """One evaluation seed: every game's team score and the agent's seat in it."""

    seed: int
    scores: tuple[float, ...]
    agent_seats: tuple[int, ...]

    @property
    def mean(self) -> float:
        return float(np.mean(self.scores))

    def seat_mean(self, seat: int) -> float:
        return float(np.mean([s for s, k in zip(self.scores, self.agent_seats) if k == seat]))


@dataclass(frozen=True)
class Summary:
    """Mean over seeds (each seed: the mean of its games) with its 95% bootstrap interval."""

    mean: float
    low: float
    high: float
    n: int
    per_seed: tuple[float, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        return {"mean": round(self.mean, 2), "ci95": [round(self.low, 2), round(self.high, 2)], "n": self.n,
                "per_seed": [round(v, 3) for v in self.per_seed]}  # fmt: skip


def summarise(values: Sequence[float]) -> Summary:
    """The mean of ``values`` (one per seed, or per game) with the project's bootstrap interval."""
    low, high = bootstrap_interval(list(values))
    return Summary(float(np.mean(values)), low, high, len(values), tuple(float(v) for v in values))


class _PPOActor:
    """A trained PPO policy in given seats of every kitchen, actions sampled with its own generator."""

    def __init__(self, folder: str, layout: str, seats: np.ndarray, seed: int) -> None:
        import torch

        from baselines.ppo.model import load_policy

        self.model, self.meta = load_policy(folder)
        if self.meta.get("layout") != layout:
            raise UserError(f"{folder}: a PPO policy of {self.meta.get('layout')!r}, evaluated on {layout!r}")
        self.obs_kind = self.meta.get("obs", "grid")
        self.seats = seats
        self.generator = torch.Generator().manual_seed(seed)

    def act(self, kitchens: BatchedKitchen, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        import torch

        mine = obs[self.obs_kind][np.arange(kitchens.num_envs), self.seats]
        x = torch.from_numpy(mine.reshape(kitchens.num_envs, -1)).float()
        with torch.no_grad():
            probs = torch.softmax(self.model(x)[0], dim=-1)
        return torch.multinomial(probs, 1, generator=self.generator).squeeze(-1).numpy()


class _BCActor:
    """A batched BC model (:class:`BCPartner`) held in given seats."""

    def __init__(self, role: str, layout: str, horizon: int, seats: np.ndarray, seed: int, salt: int) -> None:
        model = load_bc(bc_folder(role, None, layout), layout, vector_size(layout, horizon))
        self.partner = BCPartner(model, len(seats), "alternate", np.random.default_rng([seed, salt]))
        self.partner.seats = seats.copy()
        self.seats = seats

    def act(self, kitchens: BatchedKitchen, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        return self.partner.act(kitchens, obs["vector"])


class _PolicyActor:
    """A registered scalar policy, one per kitchen, on the kitchens' states."""

    def __init__(self, name: str, params: Mapping[str, Any], old_dynamics: bool, seats: np.ndarray, seed: int) -> None:
        rng = np.random.default_rng([seed, 3])
        self.partner = PolicyPartner(name, len(seats), "alternate", rng, old_dynamics, dict(params))
        self.partner.seats = seats.copy()
        self.seats = seats

    def act(self, kitchens: BatchedKitchen, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        return self.partner.act(kitchens, None)


def make_actor(spec: str, params: Mapping[str, Any], layout: str, horizon: int, old_dynamics: bool,
               seats: np.ndarray, seed: int) -> Any:  # fmt: skip
    """The agent a spec names, in ``seats`` (see the module docstring)."""
    if spec.startswith("ppo:"):
        return _PPOActor(spec[4:], layout, seats, seed)
    if spec in ("bc", PROXY):
        return _BCActor(spec, layout, horizon, seats, seed, salt=2)
    from overcooked_pz.plugins import POLICIES

    if spec not in POLICIES:
        raise UserError(f"agent: {spec!r} is not ppo:FOLDER, bc or a policy ({', '.join(sorted(POLICIES))})")
    return _PolicyActor(spec, params, old_dynamics, seats, seed)


def play_with_proxy(
    spec: str, layout: str, seed: int, games: int = 32, *, params: Mapping[str, Any] | None = None,
    horizon: int = 400, old_dynamics: bool = True, on_tick: Callable[[], None] | None = None,
) -> SeedResult:  # fmt: skip
    """``games`` full games of the agent ``spec`` beside the layout's human proxy, the proxy in
    seat ``i % 2`` of game ``i``: every game's team score (sparse reward)."""
    proxy_seats = np.arange(games) % 2
    agent_seats = 1 - proxy_seats
    proxy = _BCActor(PROXY, layout, horizon, proxy_seats, seed, salt=1)
    agent = make_actor(spec, params or {}, layout, horizon, old_dynamics, agent_seats, seed)
    kitchens = BatchedKitchen(layout, games, horizon=horizon, old_dynamics=old_dynamics, obs_type="both")
    obs = kitchens.reset()
    totals = np.zeros(games)
    rows = np.arange(games)
    for _ in range(horizon):
        joint = np.zeros((games, 2), dtype=np.int64)
        joint[rows, proxy_seats] = proxy.act(kitchens, obs)
        joint[rows, agent_seats] = agent.act(kitchens, obs)
        out = kitchens.step(joint)
        totals += out.sparse.sum(axis=1)
        obs = out.obs
        if on_tick is not None:
            on_tick()
    return SeedResult(seed, tuple(float(t) for t in totals), tuple(int(s) for s in agent_seats))


def evaluate_agent(
    spec: str, layout: str, seeds: Sequence[int], games: int = 32, *, params: Mapping[str, Any] | None = None,
    horizon: int = 400, old_dynamics: bool = True, on_tick: Callable[[], None] | None = None,
) -> dict[str, Any]:  # fmt: skip
    """An agent beside the proxy over ``seeds``: both seats and each seat, summarised over seeds."""
    runs = [play_with_proxy(spec, layout, s, games, params=params, horizon=horizon, old_dynamics=old_dynamics,
                            on_tick=on_tick) for s in seeds]  # fmt: skip
    return {
        "agent": spec, "params": dict(params or {}), "layout": layout, "seeds": list(seeds), "games_per_seed": games,
        "horizon": horizon, "old_dynamics": old_dynamics,
        "both": summarise([r.mean for r in runs]).to_dict(),
        "agent_seat0": summarise([r.seat_mean(0) for r in runs]).to_dict(),
        "agent_seat1": summarise([r.seat_mean(1) for r in runs]).to_dict(),
    }  # fmt: skip


def paired_difference(a: Mapping[str, Any], b: Mapping[str, Any]) -> dict[str, Any]:
    """``a - b`` of two :func:`evaluate_agent` results on the same seeds: the mean per-seed
    difference, its 95% bootstrap interval and the paired permutation test's p-value."""
    if a["seeds"] != b["seeds"]:
        raise UserError(f"paired difference: the seeds differ ({a['seeds']} vs {b['seeds']})")
    diffs = [x - y for x, y in zip(a["both"]["per_seed"], b["both"]["per_seed"])]
    low, high = bootstrap_interval(diffs)
    test = compare(dict(enumerate(a["both"]["per_seed"])), dict(enumerate(b["both"]["per_seed"])))
    return {"a": a["agent"], "b": b["agent"], "mean": round(float(np.mean(diffs)), 2),
            "ci95": [round(low, 2), round(high, 2)], "p_value": round(test.p_value, 4), "n": len(diffs)}  # fmt: skip


def human_pairs(layout: str, split: str = "test", ticks: int = 400) -> dict[str, Any]:
    """The recorded human pairs' own score in their first ``ticks`` ticks (one value per game)."""
    from overcooked_pz.human_data import load_games

    scores = [float(g.score_until(ticks)) for g in load_games(layout, split)]
    if not scores:
        raise UserError(f"human data: no {split} games of {layout}")
    out = summarise(scores).to_dict()
    out["per_seed"] = []
    out["per_game"] = scores
    return {"agent": "human pairs", "layout": layout, "split": split, "ticks": ticks, "both": out}


def policy_folder(path: str | Path) -> str:
    """``ppo:FOLDER`` for a trained policy folder."""
    return f"ppo:{path}"
