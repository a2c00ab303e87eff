"""Counterfactual outcomes of working and parking, harvested on training kitchens only.

A data game puts a robot that plays one mode at a time (``work``: the greedy agent; ``park``:
the park agent, whose cell is picked from the state it starts in) beside a partner drawn from
the training partners. Every :data:`DECIDE_EVERY` ticks the game is forked: the rest of the game
is played once with the robot working and once with it parking, from the same state, with the
same partner (rebuilt with the same seed and fed the game's states so far, which brings every
partner's inner state, its pace and its mid-game switch included, to where it is: policies are
not copyable). The label is ``park - work``, the points parking wins over the rest of the game;
the features (:func:`~monta.features.modes.mode_features`) are what the robot saw at the fork.
Then the game goes on in its mode, switching at random now and then (so the data holds games
in either mode at every point).
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from monta.features.modes import HORIZON, Kitchen, mode_features
from overcooked_pz.layout import Layout
from overcooked_pz.plugins import make_policy
from overcooked_pz.policy import Policy
from overcooked_pz.rollout import rollout
from overcooked_pz.rules import initial_state
from overcooked_pz.state import OvercookedState

MODES = ("work", "park")
"""The robot's modes; the model predicts ``park - work``."""
DECIDE_EVERY = 40
"""Ticks between forks in a data game."""
SWITCH_CHANCE = 0.25
"""Chance the data game's robot switches mode after a fork."""
TRAIN_PARTNERS: Mapping[str, Mapping[str, Any]] = {
    "greedy": {"name": "greedy"},
    "paced": {"name": "humanlike"},
    "slow": {"name": "humanlike", "params": {"tempo": 0.5}},
    "fast": {"name": "humanlike", "params": {"tempo": 2.0}},
    "noisy": {"name": "humanlike", "params": {"noise": 0.3}},
    "switching": {"name": "humanlike", "params": {"tempo": 0.5, "switch_at": 200, "then": {"tempo": 2.0, "prefer": "random"}}},
}
"""The partners data games are played with (the greedy script and the humanlike members)."""


def mode_player(mode: str) -> Policy:
    """A fresh robot playing ``mode`` (the players :mod:`monta.mode_switch` plays at evaluation)."""
    return make_policy("greedy" if mode == "work" else "park")


def _partner(spec: Mapping[str, Any]) -> Policy:
    return make_policy(str(spec["name"]), **dict(spec.get("params") or {}))


def replayed(
    build: Callable[[], Policy], layout: Layout, index: int, seed: int, history: Sequence[OvercookedState]
) -> Policy:
    """A partner rebuilt and fed ``history`` (its actions dropped): where the game's partner is now."""
    partner = build()
    partner.reset(layout, index, seed)
    for state in history:
        partner.act(state, None)
    return partner


@dataclass(frozen=True)
class Fork:
    """One labelled moment: the features, the robot's mode then, and each mode's rest-of-game score."""

    layout: str
    partner: str
    timestep: int
    mode: str
    features: tuple[float, ...]
    scores: tuple[float, float]

    @property
    def label(self) -> float:
        """Points parking wins over working for the rest of the game."""
        return self.scores[1] - self.scores[0]

    def to_dict(self) -> dict[str, Any]:
        return {**self.__dict__, "features": list(self.features), "scores": list(self.scores)}


def _players(robot: Policy, partner: Policy, robot_index: int) -> list[Policy]:
    return [robot, partner] if robot_index == 0 else [partner, robot]


def data_game(
    layout: Layout, partner_name: str, seed: int, robot_index: int = 0, horizon: int = HORIZON
) -> Iterator[Fork]:
    """The forks of one data game (see the module docstring)."""
    spec = TRAIN_PARTNERS[partner_name]
    rng = random.Random(f"{layout.name}:{partner_name}:{seed}")
    kitchen = Kitchen.of(layout)
    human = 1 - robot_index
    partner = _partner(spec)
    partner.reset(layout, human, seed)
    mode = rng.choice(MODES)
    state = initial_state(layout)
    history: list[OvercookedState] = []
    while state.timestep < horizon:
        t = state.timestep
        rest = horizon - t
        scores = []
        for option in MODES:
            robot = mode_player(option)
            robot.reset(layout, robot_index, seed)
            twin = replayed(lambda: _partner(spec), layout, human, seed, history)
            scores.append(rollout(layout, state, _players(robot, twin, robot_index), rest).score)
        features = mode_features(layout, kitchen, [*history, state], robot_index)
        yield Fork(layout.name, partner_name, t, mode, tuple(float(x) for x in features), (scores[0], scores[1]))
        if t > 0 and rng.random() < SWITCH_CHANCE:
            mode = MODES[1 - MODES.index(mode)]
        robot = mode_player(mode)
        robot.reset(layout, robot_index, seed)
        played = rollout(layout, state, _players(robot, partner, robot_index), min(DECIDE_EVERY, rest), record=True)
        history.extend(played.states)
        state = played.final


def as_arrays(forks: Sequence[Fork]) -> tuple[np.ndarray, np.ndarray]:
    """Features (n x d) and labels (n) of ``forks``."""
    x = np.asarray([f.features for f in forks], dtype=np.float64)
    y = np.asarray([f.label for f in forks], dtype=np.float64)
    return x, y


__all__ = ["DECIDE_EVERY", "MODES", "TRAIN_PARTNERS", "Fork", "as_arrays", "data_game", "mode_player", "replayed"]
