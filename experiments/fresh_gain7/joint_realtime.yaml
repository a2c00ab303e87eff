# Seventh stop: the joint planner (both seats planned together) on the 12 fresh kitchens of config.yaml,
# {mode: realtime, tick_hz: 6.67, latency: measured}: the ceiling "within 10%" is measured against. 2 seeds.
#
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/joint_realtime.yaml
# MonTA-check7: the sixth stop's MonTA-check6 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot, park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20)
# + check_modes: [work, park, solo] (the check plays a third mode forward and may switch to it: the executor's greedy
# play planned as if the partner held and claimed nothing). Its strategy-only ablation is MonTA-work-pick-i (work all
# game with the same executor, still_partner_items: 20). GA-solo: solo all game (a script, a trivial team).
# Frozen on development data only (experiments/fresh_gain7/dev*.yaml: the mode model's val kitchens beside greedy, the
# humanlike and switching members; bc on the classic layouts), commit FREEZE_HASH, then run once.
name: fresh_gain7_joint_realtime
teams:
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts:
  generate:
    - {seed: 28413, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh7_low}
    - {seed: 28414, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh7_high}
seeds: {n: 2}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain7_joint_realtime/results.jsonl
