"""What the mode model sees: the kitchen, the clock, and the partner's last ticks.

The mode switch (:mod:`monta.mode_switch`) asks, every few ticks, whether the robot should work
(the greedy agent's play) or park (stand out of the partner's work routes) for the rest of the
game. The answer depends on the kitchen (cramped kitchens punish a robot in the way), on how
much game is left, and on what kind of partner it plays with, which the robot only sees in what
the partner did lately: moving or standing, picking up and putting down, on the robot's way or
not. :func:`mode_features` turns those into one fixed-length vector (:data:`FEATURES` names
them), the same at play and in training (:mod:`monta.training.mode_data`), so the inference of
the partner's type is learned with the value of each mode, from counterfactual outcomes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from overcooked_pz.adaptation.candidates import greedy_route
from overcooked_pz.analysis import teaming_fluency
from overcooked_pz.layout import Layout
from overcooked_pz.state import OvercookedState

PLAYED = {"work": "greedy", "park": "park", "solo": "solo"}
"""A mode -> the whole-game strategy that plays it (:class:`~monta.strategy.play.StrategyPlay`'s names)."""
WINDOW = 40
"""Ticks of history the partner's type is read from."""
HORIZON = 400
"""The game length the clock features are scaled by."""

FEATURES = (
    "fluency",
    "free_cells",
    "collision_share",
    "time_left",
    "history",
    "partner_moves",
    "partner_still",
    "partner_handles",
    "robot_moves",
    "robot_still",
    "robot_handles",
    "distance",
    "robot_on_partner_route",
    "partner_holds",
    "robot_holds",
    "partner_idle_x_cramped",
    "still_x_cramped",
)
"""The mode model's inputs, in order (``partner_*``: over the last :data:`WINDOW` ticks)."""


@dataclass(frozen=True)
class Kitchen:
    """What never changes in a game: the kitchen's fluency and size (computed once per episode)."""

    fluency: float
    free_cells: int
    collision_share: float

    @classmethod
    def of(cls, layout: Layout) -> Kitchen:
        report = teaming_fluency(layout)
        free = max(1, report.num_free)
        return cls(float(report.fluency), report.num_free, report.num_collision / free)


def _rates(states: Sequence[OvercookedState], who: int) -> tuple[float, float, float]:
    """Share of ticks ``who`` changed cell, stood still (same cell and facing), and changed what it held."""
    moves = still = handles = 0
    for a, b in zip(states, states[1:]):
        pa, pb = a.players[who], b.players[who]
        moves += pa.position != pb.position
        still += pa.position == pb.position and pa.orientation == pb.orientation
        handles += (pa.held is None) != (pb.held is None)
    n = max(1, len(states) - 1)
    return moves / n, still / n, handles / n


def mode_features(
    layout: Layout, kitchen: Kitchen, recent: Sequence[OvercookedState], robot: int, old_dynamics: bool = False
) -> np.ndarray:
    """The vector of :data:`FEATURES` for the last state of ``recent`` (the states of the last
    :data:`WINDOW` ticks, oldest first; one state on the first tick)."""
    state = recent[-1]
    partner = 1 - robot
    window = list(recent[-(WINDOW + 1):])
    history = (len(window) - 1) / WINDOW
    p_moves, p_still, p_handles = _rates(window, partner) if history else (0.0, 0.0, 0.0)
    r_moves, r_still, r_handles = _rates(window, robot) if history else (0.0, 0.0, 0.0)
    me, them = state.players[robot], state.players[partner]
    distance = abs(me.position[0] - them.position[0]) + abs(me.position[1] - them.position[1])
    on_route = me.position in greedy_route(layout, state, partner, old_dynamics)
    cramped = 1.0 - kitchen.fluency
    values = (
        kitchen.fluency,
        kitchen.free_cells / 40.0,
        kitchen.collision_share,
        max(0, HORIZON - state.timestep) / HORIZON,
        history,
        p_moves,
        p_still,
        p_handles * 10.0,
        r_moves,
        r_still,
        r_handles * 10.0,
        distance / max(1, layout.width + layout.height),
        float(on_route),
        float(them.held is not None),
        float(me.held is not None),
        p_still * cramped * history,
        r_still * cramped * history,
    )
    return np.asarray(values, dtype=np.float64)


DESIGN = (
    "left",
    "left*fluency",
    "left*history",
    "left*history*fluency",
    "left*partner_still",
    "left*partner_still*fluency",
    "left*partner_moves",
    "left*partner_moves*fluency",
    "left*on_route",
    "left*collision_share",
    "left*robot_still",
)
"""The mode model's terms: every one scaled by the share of the game left (what parking wins is
a sum over the ticks left, nothing when none are), the partner's terms by the history seen (on
the first tick the model falls back on the kitchen alone)."""


def design(x: np.ndarray) -> np.ndarray:
    """The :data:`DESIGN` terms of feature rows ``x`` (n x len(FEATURES)), n x len(DESIGN)."""
    x = np.atleast_2d(x)
    f = {name: x[:, i] for i, name in enumerate(FEATURES)}
    left, seen, fluency = f["time_left"], f["history"], f["fluency"]
    still, moves = f["partner_still"] * seen, f["partner_moves"] * seen
    terms = (
        left,
        left * fluency,
        left * seen,
        left * seen * fluency,
        left * still,
        left * still * fluency,
        left * moves,
        left * moves * fluency,
        left * f["robot_on_partner_route"],
        left * f["collision_share"],
        left * f["robot_still"] * seen,
    )
    return np.stack(terms, axis=1)


__all__ = ["DESIGN", "FEATURES", "HORIZON", "PLAYED", "WINDOW", "Kitchen", "design", "mode_features"]
