# The joint planner (both seats planned together) on the 12 fresh kitchens of config.yaml: the
# ceiling "within 10%" is measured against. 2 seeds (the planner is 5-15 s an episode here). Its
# results go beside config.yaml's; one report of both files pairs MonTA-check+GA with it per kitchen.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain2/joint.yaml
#   cat runs/fresh_gain2/results.jsonl runs/fresh_gain2_joint/results.jsonl > runs/fresh_gain2_with_joint.jsonl
#   overcooked-pz report runs/fresh_gain2_with_joint.jsonl --gain --ablation MonTA-check+GA=MonTA-modes-pick+GA \
#     --paired-over-layouts MonTA-check+GA joint
name: fresh_gain2_joint
teams:
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts:
  generate:
    - {seed: 28403, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain3_low}
    - {seed: 28404, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain3_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain2_joint/results.jsonl
