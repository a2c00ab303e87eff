# The joint planner (both seats planned together) on the 12 fresh kitchens of config.yaml, {mode: paused}:
# the ceiling "within 10%" is measured against. 2 seeds (the planner is seconds an episode here).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/joint.yaml
name: fresh_gain3_joint
teams:
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts:
  generate:
    - {seed: 28405, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain4_low}
    - {seed: 28406, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain4_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain3_joint/results.jsonl
