"""Training pairs and held-out scores of behaviour cloning, in numpy (no torch).

A pair is one person's observation (an encoding of :mod:`overcooked_pz.observations` from their
seat: ``featurized`` or ``vector``) and the action they took; both seats of every tick of the
chosen games. :func:`score_games` measures a model on games
it never saw: per game, the mean log-likelihood of the people's actions and the accuracy (overall
and on the ticks where the person moved), so intervals are bootstrapped over games.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from overcooked_pz.constants import ACTION_STAY, NUM_ACTIONS
from overcooked_pz.harness.intervals import bootstrap_interval
from overcooked_pz.human_data import HumanGame
from overcooked_pz.observations import ENCODERS

HORIZON = 400
"""The horizon the observations are encoded with (its remaining-time value is ignored by the model)."""
ROLE_SPLITS = {"bc": "train", "human_proxy": "test"}
"""Carroll et al.: BC learns from the train games (the partner to train with), the human proxy
from the test games (the partner to evaluate with)."""


def game_pairs(game: HumanGame, horizon: int = HORIZON, obs_type: str = "vector") -> tuple[np.ndarray, np.ndarray]:
    """``(observations, actions)`` of both seats over every tick of ``game`` (seat 0's ticks, then seat 1's)."""
    layout = game.kitchen
    encode = ENCODERS[obs_type].encode_all
    obs = [encode(layout, s, horizon) for s in game.states[:-1]]
    x = np.stack([np.stack([o[seat] for o in obs]) for seat in range(2)]).reshape(-1, len(obs[0][0]))
    y = np.array([[joint[seat] for joint in game.actions] for seat in range(2)], dtype=np.int64).reshape(-1)
    return x.astype(np.float32), y


def pairs(
    games: Sequence[HumanGame], horizon: int = HORIZON, obs_type: str = "vector"
) -> tuple[np.ndarray, np.ndarray]:
    parts = [game_pairs(g, horizon, obs_type) for g in games]
    return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])


@dataclass(frozen=True)
class HeldOutScore:
    """A model's fit to held-out games: means over games with bootstrap intervals (n games, n pairs)."""

    games: int
    pairs: int
    nll: float
    nll_ci: tuple[float, float]
    accuracy: float
    accuracy_ci: tuple[float, float]
    move_accuracy: float
    move_accuracy_ci: tuple[float, float]

    def to_dict(self) -> dict[str, object]:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


def score_games(
    predict: Callable[[np.ndarray], np.ndarray],
    games: Sequence[HumanGame],
    horizon: int = HORIZON,
    obs_type: str = "vector",
    encoded: Callable[[HumanGame], tuple[np.ndarray, np.ndarray]] | None = None,
) -> HeldOutScore:
    """Score ``predict`` (observations -> action probabilities) on ``games`` it never learned from
    (``encoded``: a game's pairs, when the caller already has them)."""
    nll, acc, move = [], [], []
    n = 0
    for game in games:
        x, y = encoded(game) if encoded is not None else game_pairs(game, horizon, obs_type)
        p = np.clip(predict(x), 1e-12, 1.0)
        n += len(y)
        nll.append(float(-np.log(p[np.arange(len(y)), y]).mean()))
        guess = p.argmax(axis=1)
        acc.append(float((guess == y).mean()))
        moved = y < ACTION_STAY  # the four moves
        move.append(float((guess[moved] == y[moved]).mean()) if moved.any() else 0.0)
    return HeldOutScore(
        len(games),
        n,
        float(np.mean(nll)),
        bootstrap_interval(nll),
        float(np.mean(acc)),
        bootstrap_interval(acc),
        float(np.mean(move)),
        bootstrap_interval(move),
    )


def marginal(actions: np.ndarray) -> np.ndarray:
    """The action frequencies of ``actions`` (add-one smoothed): the "always stay" baseline's
    distribution (its most likely action is stay)."""
    counts = np.bincount(actions, minlength=NUM_ACTIONS).astype(np.float64) + 1.0
    return counts / counts.sum()
