# Kitchens that need both players (configs/generated_kitchens_needboth: 12 kitchens of
# `overcooked-pz layouts generate --need-both all --n 12 --seed 2801 --size 9x7 --prefix needboth`):
# the trivial teams and the joint planner, greedy partner, paused, 400 ticks, 2 seeds. Standing aside
# and parking must score 0 here by construction (no region can finish an order alone).
#   nice -n 10 overcooked-pz sweep experiments/needboth/config.yaml
name: needboth
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts:
  - configs/generated_kitchens_needboth/needboth_001.yaml
  - configs/generated_kitchens_needboth/needboth_002.yaml
  - configs/generated_kitchens_needboth/needboth_003.yaml
  - configs/generated_kitchens_needboth/needboth_004.yaml
  - configs/generated_kitchens_needboth/needboth_005.yaml
  - configs/generated_kitchens_needboth/needboth_006.yaml
  - configs/generated_kitchens_needboth/needboth_007.yaml
  - configs/generated_kitchens_needboth/needboth_008.yaml
  - configs/generated_kitchens_needboth/needboth_009.yaml
  - configs/generated_kitchens_needboth/needboth_010.yaml
  - configs/generated_kitchens_needboth/needboth_011.yaml
  - configs/generated_kitchens_needboth/needboth_012.yaml

seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/needboth/results.jsonl
report: {ceiling: joint}
