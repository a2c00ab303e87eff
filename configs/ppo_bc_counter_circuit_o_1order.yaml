# PPO_BC on counter_circuit_o_1order (Carroll et al. 2019): PPO beside the layout's shipped BC model, learned from the
# train split of the human games, under their rules (old dynamics). Evaluated with the human proxy (the
# test split's model) in docs/results/carroll.md. `overcooked-pz train-ppo configs/ppo_bc_counter_circuit_o_1order.yaml`
layout: counter_circuit_o_1order
out: runs/ppo_bc_counter_circuit_o_1order
seed: 0
partner: bc                # baselines/bc/checkpoints/counter_circuit_o_1order/bc (partner_checkpoint: DIR for another)
partner_seat: random       # the partner's seat is drawn at every episode start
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
