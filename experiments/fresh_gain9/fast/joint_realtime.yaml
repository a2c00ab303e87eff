# Ninth stop, after the faster greedy rules (1377f15: the same decisions, one check-laden game 3.5 s -> 2.3 s): the frozen
# MonTA-check7 (87178c3) on 12 more kitchens generated when this config is loaded from generator seeds 28421 (8 cramped,
# fluency 0.23-0.40, 9x7) and 28422 (4 open, 0.50-0.67, 8x6), used nowhere before (grep of the repository and every
# helper's experiments/); nothing was tuned on them. The question: with a check that costs less wall time, does real time
# lose less against paused play? (On the dev kitchens a check landing in 1 tick instead of 2 recovered all of it:
# experiments/fresh_gain9/dev_latency.yaml.) Teams, seeds and clocks as experiments/fresh_gain9/config.yaml.
#
#   The joint planner, real time (it scores as paused), 2 seeds.
#   taskset -c 0 overcooked-pz sweep experiments/fresh_gain9/fast/joint_realtime.yaml
name: fresh_gain9_fast_joint_realtime
teams:
- name: joint
  partners:
  - name: joint
  - name: joint
layouts:
  generate:
  - seed: 28421
    count: 8
    fluency: 0.23:0.40
    size:
    - 9
    - 7
    prefix: fresh9f_low
  - seed: 28422
    count: 4
    fluency: 0.50:0.67
    size:
    - 8
    - 6
    prefix: fresh9f_high
seeds:
  n: 2
clocks:
- mode: realtime
  tick_hz: 6.67
  latency: measured
horizon: 400
output: runs/fresh_gain9_fast_joint_realtime/results.jsonl
