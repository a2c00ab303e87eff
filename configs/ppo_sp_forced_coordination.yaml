# PPO_SP on forced_coordination (Carroll et al. 2019): self-play PPO (both players share the network) with the same
# observation, network, rules (old dynamics) and hyper-parameters as configs/ppo_bc_forced_coordination.yaml; evaluated
# with the human proxy in docs/results/carroll.md. `overcooked-pz train-ppo configs/ppo_sp_forced_coordination.yaml`
layout: forced_coordination
out: runs/ppo_sp_forced_coordination
seed: 0
partner: self              # self-play
old_dynamics: true         # the human games' rules: a full pot starts cooking by itself
total_env_steps: 2400000   # kitchen-steps (each moves both players): the reproduction's budget (docs/results/carroll.md)
time_limit_min: 8.5        # stop and save after this long, whatever the step count (one core, shared machine)
num_envs: 64               # kitchens
rollout_steps: 128
horizon: 400
obs: grid                  # the learner's observation: the lossless encoding, flattened
hidden: [64, 64]
lr: 0.0005
anneal_lr: true
epochs: 4
minibatches: 4
gamma: 0.99
gae_lambda: 0.95
clip: 0.2
ent_coef: 0.01
vf_coef: 0.5
max_grad_norm: 0.5
shaped_coef: 1.0           # shaped-reward weight at the start ...
shaping_horizon: 1200000   # ... falling linearly to 0 over this many kitchen-steps (half the budget)
device: cpu
threads: 1
checkpoint_every: 10       # updates
snapshot_every: 30         # updates: kept policies, evaluated with the human proxy for the learning curve
eval_episodes: 16          # with the training partner, half in each seat (the proxy evaluation is separate)
