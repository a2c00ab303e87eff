"""Self-play PPO partners trained on the batched kitchen (:mod:`overcooked_pz.vector`).

torch is imported only by :mod:`baselines.ppo.model`, :mod:`baselines.ppo.train` and the
policy's constructor, so the core install does not need it. Train with
``overcooked-pz train-ppo configs/ppo_cramped.yaml``; pair the result in a sweep as
``{name: ppo, params: {checkpoint: runs/ppo_cramped}}``.
"""
