"""``strategy: modes``: the first tick's pick between working and parking, from the mode model.

The mode model (:mod:`monta.training.modes`, trained on generated kitchens by ``overcooked-pz
train-modes``) predicts the points parking wins over working for the rest of the game; on the
first tick it sees the kitchen and no partner history yet (the training partners' mix is its
prior), and the robot parks when parking first is predicted to win, a mistaken park counted at
the small share of the game the switch takes to correct it
(:data:`~monta.training.modes.CORRECTED_SHARE`). Later ticks belong to the mode
switch (:mod:`monta.mode_switch`); with it off this pick is played all game: the strategy-only
ablation. Asked through the clock as module ``strategy_model``.

``first_pick: work`` (:class:`WorkFirst`) works until the partner has been seen instead: parking
first assumes a partner that finishes orders alone (the greedy script the model learned beside
most), which a partner who idles, dawdles or needs the robot's hands does not (beside the humanlike
population the model's first park cost the check its first 10 ticks on most kitchens). The mode
switch then decides from what the partner showed.
"""

from __future__ import annotations

from monta.features.modes import PLAYED, Kitchen, mode_features
from monta.training.modes import ModeModel
from overcooked_pz.layout import Layout
from overcooked_pz.rollout import StrategyScores
from overcooked_pz.state import OvercookedState


class ModeStrategy:
    """Work (``greedy``) or park, whichever the model predicts scores more from the start."""

    module = "strategy_model"
    predicted = False  # the mode switch, not the prediction check, corrects it

    def __init__(self, model: ModeModel) -> None:
        self.model = model

    def pick(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores:
        park_gain = self.model.first_value(mode_features(layout, Kitchen.of(layout), [state], robot))
        best = PLAYED["park"] if park_gain > 0 else PLAYED["work"]
        return StrategyScores(best, {PLAYED["work"]: 0.0, PLAYED["park"]: park_gain})


class WorkFirst:
    """Work from the first tick, whatever the kitchen: no partner assumed before it is seen."""

    module = "first_pick"
    predicted = False

    def pick(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores:
        return StrategyScores(PLAYED["work"], {PLAYED["work"]: 0.0})


__all__ = ["PLAYED", "ModeStrategy", "WorkFirst"]
