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

``first_pick: forward`` (:class:`ForwardFirst`) asks the game instead of the model: at tick 0 both
modes are played forward against every library member at the same weight (no partner seen yet:
the library's uniform prior), as the mode check plays them (:func:`~monta.mode_check.check_modes`,
its horizon, draws and margin), and the robot parks only when parking wins by more than the margin.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from monta.features.modes import PLAYED, Kitchen, mode_features
from monta.mode_check import CheckConfig, check_modes
from monta.partner_inference import ForwardPartners, PartnerTracker, available
from monta.training.modes import ModeModel
from overcooked_pz.layout import Layout
from overcooked_pz.policy import Policy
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


class ForwardFirst:
    """Work or park from the first tick, whichever wins in forward games against the whole library
    at the same weight (see the module docstring); ``seed``: the episode's, set by the agent."""

    module = "first_pick"
    predicted = False

    def __init__(self, check: CheckConfig, work: Callable[[], Policy], old_dynamics: bool = False) -> None:
        self.check = replace(check, partner="posterior")  # every member, weighted by the (uniform) posterior
        self.work, self.old_dynamics, self.seed = work, old_dynamics, 0

    def pick(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores:
        names = available(self.check.library, layout, self.old_dynamics)
        check = replace(self.check, library=names)
        tracker = PartnerTracker(layout, 1 - robot, names, check.window, self.seed, self.old_dynamics)
        forward = ForwardPartners(layout, 1 - robot, self.old_dynamics)
        verdict = check_modes(layout, [state], robot, "work", check, tracker, self.work, self.seed,
                              self.old_dynamics, forward=forward)
        best = PLAYED[verdict.switch_to] if verdict.gain > check.margin else PLAYED["work"]
        return StrategyScores(best, {PLAYED[mode]: score for mode, score in verdict.scores.items()})


__all__ = ["PLAYED", "ForwardFirst", "ModeStrategy", "WorkFirst"]
