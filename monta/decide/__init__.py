"""How MonTA decides at a moment: three parts with one interface, ``reset(seat)`` and ``step(state)``.

| ``decide`` | module | what decides |
|---|---|---|
| ``adapters`` | :mod:`monta.decide.adapters` | the paper: the monitor's "adapt", then a language-model (or oracle) adapter's proposal |
| ``simulate`` | :mod:`monta.decide.simulate` | counterfactual play: every candidate simulated with the partner model (MonTA-oracle) |
| ``learned`` | :mod:`monta.decide.learned` | the learned chooser scores the same candidates without simulating |

``simulate`` and ``learned`` share the candidate loop of :mod:`monta.decide.loop`.
"""
