# The shipped PPO policy (baselines/ppo/checkpoints/cramped_room, trained by
#   overcooked-pz train-ppo configs/ppo_cramped.yaml
# ) through the harness on the scalar game: self-play, with the scripted greedy partner it was not
# trained with, beside the greedy pair and the trivial random pair. cramped_room, 10 seeds, paused,
# sampled actions. 40 episodes, about a minute on one core.
#   overcooked-pz sweep experiments/ppo_partners/config.yaml
name: ppo_partners
teams:
  - name: PPO+PPO
    partners: [{name: ppo}, {name: ppo}]
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: GA+PPO
    partners: [{name: greedy}, {name: ppo}]
  - name: random+random
    partners: [{name: random}, {name: random}]
layouts: [cramped_room]
seeds: {n: 10}
clocks:
  - {mode: paused}
horizon: 400
output: runs/ppo_partners/results.jsonl
