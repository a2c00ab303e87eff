"""Behaviour cloning of the 2019 human games: the ``bc`` and ``human_proxy`` partners (numpy
inference, :mod:`baselines.bc.policy`), their model (:mod:`baselines.bc.model`) and training
(:mod:`baselines.bc.train`, torch). See docs/human-data.md."""
