"""Behaviour cloning on the human games (torch): ``overcooked-pz train-bc``.

Per layout and role (``bc``: the train games; ``human_proxy``: the test games), a small ReLU MLP
learns the people's actions from their ``featurized`` (or ``vector``) observations by
cross-entropy (Adam), stopping
at the best log-likelihood on one game of the same split kept out of the fit; the weights are
saved for numpy inference (:mod:`baselines.bc.model`) with what the model was built on: layout,
role, split, every game id it learned from, old dynamics, and its held-out scores.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from baselines.bc.data import HORIZON, ROLE_SPLITS, game_pairs, marginal, score_games
from baselines.bc.model import OBS_TYPES, BCModel, save_model
from overcooked_pz.constants import ACTION_STAY
from overcooked_pz.errors import UserError
from overcooked_pz.human_data import HumanGame, load_games
from overcooked_pz.progress import Progress

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class TrainSettings:
    hidden: tuple[int, ...] = (64, 64)
    epochs: int = 40
    patience: int = 5
    batch: int = 512
    threads: int = 1
    lr: float = 1e-3
    weight_decay: float = 1e-4
    seed: int = 0
    unstuck_ticks: int = 3
    obs_type: str = "featurized"
    """The observation (:data:`~baselines.bc.model.OBS_TYPES`)."""
    clip: float = 3.0
    """Standardised inputs are clipped to ``[-clip, clip]`` (in training and, via ``meta``, in play)."""
    ticks: str = "all"
    """``all``: learn from every tick; ``moves``: only the ticks where the person did not stay."""


TICKS = ("all", "moves")
MIN_STD = 0.25
"""The smallest spread a feature is standardised by: a rare flag (a soup on a counter, seen a few
times in training) would otherwise be scaled by 1/std to values of 30 to 70 on held-out games,
where the network's answer is arbitrary (measured on asymmetric_advantages' human proxy: held-out
NLL 1.34 without the floor, 1.13 with it, 1.03 with the floor and the clip)."""
Encoded = Callable[[HumanGame], tuple[np.ndarray, np.ndarray]]


def _standardiser(x: np.ndarray, obs_type: str) -> tuple[np.ndarray, np.ndarray]:
    mean = x.mean(axis=0)
    std = x.std(axis=0)
    scale = np.where(std > 1e-6, 1.0 / np.maximum(std, MIN_STD), 0.0)
    if obs_type == "vector":
        scale[-1] = 0.0  # the remaining-time value: the games run far past any training horizon
    return mean.astype(np.float32), scale.astype(np.float32)


def encoder(obs_type: str) -> Encoded:
    """``game -> (observations, actions)``, each game encoded once however often it is asked for."""
    done: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def encoded(game: HumanGame) -> tuple[np.ndarray, np.ndarray]:
        if game.game_id not in done:
            done[game.game_id] = game_pairs(game, HORIZON, obs_type)
        return done[game.game_id]

    return encoded


def _stack(games: Sequence[HumanGame], encoded: Encoded, ticks: str) -> tuple[np.ndarray, np.ndarray]:
    parts = [encoded(g) for g in games]
    x, y = np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    keep = y != ACTION_STAY if ticks == "moves" else np.ones(len(y), dtype=bool)
    return x[keep], y[keep]


def fit(
    x: np.ndarray, y: np.ndarray, x_val: np.ndarray, y_val: np.ndarray, settings: TrainSettings, bar: Progress
) -> BCModel:
    """Train the MLP; the weights of the epoch with the best validation log-likelihood."""
    try:
        import torch
        from torch import nn
    except ImportError:
        raise UserError('train-bc needs torch: pip install "overcooked-pz[llm]" (or torch alone)') from None
    torch.manual_seed(settings.seed)
    torch.set_num_threads(settings.threads)  # a small MLP: more threads only contend
    mean, scale = _standardiser(x, settings.obs_type)
    sizes = [x.shape[1], *settings.hidden]
    layers: list[nn.Module] = []
    for a, b in zip(sizes[:-1], sizes[1:]):
        layers += [nn.Linear(a, b), nn.ReLU()]
    layers.append(nn.Linear(sizes[-1], 6))
    net = nn.Sequential(*layers)
    opt = torch.optim.Adam(net.parameters(), lr=settings.lr, weight_decay=settings.weight_decay)
    tx = torch.as_tensor(np.clip((x - mean) * scale, -settings.clip, settings.clip))
    ty = torch.as_tensor(y)
    vx = torch.as_tensor(np.clip((x_val - mean) * scale, -settings.clip, settings.clip))
    vy = torch.as_tensor(y_val)
    gen = torch.Generator().manual_seed(settings.seed)
    best, best_state, since = float("inf"), None, 0
    loss_fn = nn.CrossEntropyLoss()
    for epoch in range(settings.epochs):
        net.train()
        order = torch.randperm(len(tx), generator=gen)
        for start in range(0, len(order), settings.batch):
            idx = order[start : start + settings.batch]
            opt.zero_grad()
            loss = loss_fn(net(tx[idx]), ty[idx])
            loss.backward()
            opt.step()
        net.eval()
        with torch.no_grad():
            val = float(loss_fn(net(vx), vy))
        bar.update(1, postfix=f"val nll {val:.3f}")
        if val < best - 1e-4:
            best, since = val, 0
            best_state = {k: v.detach().clone() for k, v in net.state_dict().items()}
        else:
            since += 1
            if since >= settings.patience:
                bar.update(settings.epochs - epoch - 1)  # the bar ends full
                break
    assert best_state is not None
    net.load_state_dict(best_state)
    linears = [m for m in net if isinstance(m, nn.Linear)]
    weights: list[np.ndarray] = []
    for m in linears:
        weights += [m.weight.detach().numpy().T.copy(), m.bias.detach().numpy().copy()]
    return BCModel(tuple(weights), mean, scale, {"validation_nll": best, "clip": settings.clip})


def train_bc(
    layout: str,
    role: str,
    out: str | Path,
    *,
    settings: TrainSettings = TrainSettings(),
    data: str | Path | None = None,
    progress: TextIO | None = None,
    encoded: Encoded | None = None,
) -> dict[str, Any]:
    """Train, score on the other split's games, save to ``out``; returns the saved metadata
    (``encoded``: a shared :func:`encoder` of ``settings.obs_type``, so games are encoded once)."""
    if role not in ROLE_SPLITS:
        raise UserError(f"--role: expected one of {', '.join(ROLE_SPLITS)}, got {role!r}")
    if settings.obs_type not in OBS_TYPES:
        raise UserError(f"--obs: expected one of {', '.join(OBS_TYPES)}, got {settings.obs_type!r}")
    if settings.ticks not in TICKS:
        raise UserError(f"--ticks: expected one of {', '.join(TICKS)}, got {settings.ticks!r}")
    encoded = encoded or encoder(settings.obs_type)
    split = ROLE_SPLITS[role]
    other = next(s for s in ROLE_SPLITS.values() if s != split)
    games = load_games(layout, split, folder=data)
    held = load_games(layout, other, folder=data)
    if len(games) < 2:
        raise UserError(f"{layout}: {len(games)} {split} game(s); behaviour cloning needs at least 2 (one validates)")
    fit_games, val_games = games[:-1], games[-1:]
    x, y = _stack(fit_games, encoded, settings.ticks)
    x_val, y_val = _stack(val_games, encoded, settings.ticks)
    bar = Progress(settings.epochs, progress, unit="epochs")
    model = fit(x, y, x_val, y_val, settings, bar)
    bar.close()
    base = marginal(np.concatenate([y, y_val]))
    meta = {
        "kind": role,
        "layout": games[0].layout,
        "obs_type": settings.obs_type,
        "ticks": settings.ticks,
        "horizon": HORIZON,
        "old_dynamics": True,
        "hidden": list(settings.hidden),
        "clip": settings.clip,
        "sample": True,
        "unstuck_ticks": settings.unstuck_ticks,
        "trained_on": {
            "dataset": "overcooked_pz.human_data (Carroll et al. 2019)",
            "split": split,
            "games": [g.game_id for g in games],
            "validation_games": [g.game_id for g in val_games],
            "pairs": int(len(y) + len(y_val)),
        },
        "settings": {k: v for k, v in settings.__dict__.items() if k != "hidden"},
        "validation_nll": model.meta["validation_nll"],
        "held_out": {
            "split": other,
            "model": score_games(
                lambda o: BCModel(model.weights, model.mean, model.scale, {"clip": settings.clip}).probabilities(o),
                held,
                encoded=encoded,
            ).to_dict(),
            "always_stay": score_games(lambda o: np.tile(base, (len(o), 1)), held, encoded=encoded).to_dict(),
        },
    }
    saved = BCModel(model.weights, model.mean, model.scale, meta)
    save_model(saved, out)
    return {**meta, "obs_size": saved.obs_size}


def train_all(
    layouts: Sequence[str], roles: Sequence[str], out: str | Path, settings: TrainSettings, progress: TextIO | None
) -> list[dict[str, Any]]:
    """Every (layout, role) model into ``out/<layout>/<role>/`` (each game encoded once)."""
    encoded = encoder(settings.obs_type)
    return [
        train_bc(layout, role, Path(out) / layout / role, settings=settings, progress=progress, encoded=encoded)
        for layout in layouts
        for role in roles
    ]
