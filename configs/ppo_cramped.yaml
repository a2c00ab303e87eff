# Self-play PPO on cramped_room: `overcooked-pz train-ppo configs/ppo_cramped.yaml`
# (rerun to resume; --restart starts over). The folder `out` is what the `ppo` partner loads.
layout: cramped_room
out: runs/ppo_cramped
seed: 0
total_env_steps: 6000000   # kitchen-steps (each moves both players)
time_limit_min: 30         # stop and save after this long, whatever the step count
num_envs: 64               # kitchens; 128 actors (both players share the network)
rollout_steps: 128
horizon: 400
obs: grid                  # the lossless encoding, flattened
hidden: [64, 64]
lr: 0.00025
anneal_lr: true
epochs: 4
minibatches: 8
gamma: 0.99
gae_lambda: 0.95
clip: 0.2
ent_coef: 0.01
vf_coef: 0.5
max_grad_norm: 0.5
shaped_coef: 1.0           # shaped-reward weight at the start ...
shaping_horizon: 2500000   # ... falling linearly to 0 over this many kitchen-steps
device: cpu                # or cuda, cuda:1, mps
threads: 1                 # torch threads
checkpoint_every: 10       # updates
eval_episodes: 64
