# Stage 2 of the Carroll et al. reproduction on coordination_ring (docs/results/carroll.md): both agents start from the
# shipped 8.5-minute self-play policy (baselines/ppo/checkpoints/coordination_ring_sp) and train the same kitchen-steps
# more, with the same hyper-parameters; only the partner differs (self: PPO_SP trained longer; bc: "PPO_BC
# (SP-initialised)"). Chosen before any proxy evaluation. `overcooked-pz train-ppo configs/ppo_stage2_sp_coordination_ring.yaml`
layout: coordination_ring
out: runs/ppo_stage2_sp_coordination_ring
seed: 0
init_policy: coordination_ring_sp    # the shipped self-play policy (stage 1: configs/ppo_sp_coordination_ring.yaml)
partner: self              # self-play, continued
old_dynamics: true         # the human games' rules: a full pot starts cooking by itself
total_env_steps: 1800000   # kitchen-steps on top of stage 1's: the binding budget, equal for both agents
time_limit_min: 20         # a safety stop only (one core, shared machine)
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
