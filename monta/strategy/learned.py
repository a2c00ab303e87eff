"""``strategy: learned``: the whole-game strategy predicted from the start instead of played forward.

The strategy model (:mod:`monta.training.strategy_model`, stored beside the learned chooser) predicts each
strategy's score advantage over adaptive play from the start features; the robot plays the best
predicted (adaptive wins ties). It is asked through the clock as module ``strategy_model``. A
prediction can be wrong where a check would not be, so :class:`~monta.strategy.play.StrategyPlay`
watches the game and drops it (see there).
"""

from __future__ import annotations

from monta.training.chooser import LearnedChooser
from overcooked_pz.layout import Layout
from overcooked_pz.rollout import StrategyScores
from overcooked_pz.state import OvercookedState


class LearnedStrategy:
    """Predicts with ``source`` (a :class:`~monta.training.chooser.LearnedChooser` holding a strategy model,
    loaded when the episode starts)."""

    module = "strategy_model"
    predicted = True

    def __init__(self, source: LearnedChooser) -> None:
        self.source = source

    def pick(self, layout: Layout, state: OvercookedState, robot: int, listens: bool) -> StrategyScores:
        return self.source.pick_strategy(layout, state, robot, listens)


__all__ = ["LearnedStrategy"]
