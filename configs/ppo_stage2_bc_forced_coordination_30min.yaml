# Stage 2 of the Carroll et al. reproduction on forced_coordination, run to its plateau inside the 30-minute one-core budget
# (docs/results/carroll.md#plateau-within-30-minutes): the recipe of configs/ppo_stage2_bc_forced_coordination.yaml with three times
# the kitchen-steps (5.4M instead of 1.8M; no other setting changed, none chosen on the proxy: the budget is what this
# session's CPU share allowed). Stage 1 (8.5 min) + this stage's safety stop (21.5 min) = the 30-minute budget.
# `overcooked-pz train-ppo configs/ppo_stage2_bc_forced_coordination_30min.yaml`
layout: forced_coordination
out: runs/ppo_stage2_bc_forced_coordination_30min
seed: 0
init_policy: forced_coordination_sp    # the shipped self-play policy (stage 1: configs/ppo_sp_forced_coordination.yaml)
partner: bc                # the layout's shipped BC model (train split of the human games)
partner_seat: random       # the partner's seat is drawn at every episode start
old_dynamics: true         # the human games' rules: a full pot starts cooking by itself
total_env_steps: 5400000   # kitchen-steps on top of stage 1's: the binding budget (3x the shipped stage 2)
time_limit_min: 21.5       # 30 minutes minus stage 1's 8.5: the one-core budget, if it binds first
num_envs: 64               # kitchens
rollout_steps: 128
horizon: 400
obs: grid                  # the learner's observation: the lossless encoding, flattened
hidden: [64, 64]
lr: 0.00025                # half of stage 1's: fine-tuning a trained policy
anneal_lr: true
epochs: 4
minibatches: 4
gamma: 0.99
gae_lambda: 0.95
clip: 0.2
ent_coef: 0.01
vf_coef: 0.5
max_grad_norm: 0.5
shaped_coef: 0.5           # shaped-reward weight at the start of stage 2 ...
shaping_horizon: 900000    # ... falling linearly to 0 over the first half of its kitchen-steps
device: cpu
threads: 1
checkpoint_every: 10       # updates
snapshot_every: 30         # updates: kept policies, evaluated with the human proxy for the learning curve
eval_episodes: 16          # with the training partner, half in each seat (the proxy evaluation is separate)
