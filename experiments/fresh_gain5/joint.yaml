# Fifth stop: the joint planner (both seats planned together) on the 12 fresh kitchens of config.yaml,
# {mode: paused}: the ceiling "within 10%" is measured against. 2 seeds.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/joint.yaml
name: fresh_gain5_joint
teams:
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts:
  generate:
    - {seed: 28409, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh5_low}
    - {seed: 28410, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh5_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain5_joint/results.jsonl
