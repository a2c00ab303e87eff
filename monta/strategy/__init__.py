"""MonTA's whole-game strategy: on the first tick, pick how to play the whole game.

| ``strategy`` | module | how the strategy is picked |
|---|---|---|
| ``none`` | - | always adaptive play (the ``decide`` part) |
| ``simulate`` | :mod:`monta.strategy.simulate` | every strategy played forward with the partner model (MonTA-oracle) |
| ``learned`` | :mod:`monta.strategy.learned` | predicted from the start by the strategy model |

The strategies (:data:`~monta.strategy.simulate.STRATEGIES`): adaptive play, greedy work that
never adapts, standing aside, parking out of the partner's way, and greedy work while the human
is asked to wait. :mod:`monta.strategy.play` plays the chosen one.
"""
