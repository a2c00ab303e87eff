# Seventh stop's fresh-kitchen evaluation (run in the eighth stop, by the lead): the frozen MonTA-check7 (87178c3) and the
# frozen MonTA-check6 (97cd095), both unchanged, on 12 kitchens generated when this config is loaded from generator seeds
# 28413 (8 cramped, fluency 0.23-0.40, 9x7) and 28414 (4 open, 0.50-0.67, 8x6), reserved unused since the seventh stop
# (grep of the repository and every helper's experiments/); nothing was tuned on them. The sweep refuses a twin of any
# shipped kitchen or of one the mode model learned from.
# MonTA-check6: first_pick: work, stay member, check_partner: posterior, check_margin: 10, check_horizon: 150,
# check_state: snapshot, park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20.
# MonTA-check7: MonTA-check6 + check_modes: [work, park, solo] + check_draws: 4.
# Both teams' strategy-only ablation is MonTA-work-pick-i (work all game, same executor, still_partner_items: 20).
# GA-solo (the greedy play planned as if the partner held nothing) is a trivial team.
#
#   The joint planner (both seats planned together), the ceiling, real time (it scores as paused: no module is timed), 2 seeds.
#   taskset -c 0 nice -n 5 overcooked-pz sweep experiments/fresh_gain7_eval/joint_realtime.yaml
name: fresh_gain7_eval_joint_realtime
teams:
- name: joint
  partners:
  - name: joint
  - name: joint
layouts:
  generate:
  - seed: 28413
    count: 8
    fluency: 0.23:0.40
    size:
    - 9
    - 7
    prefix: fresh7_low
  - seed: 28414
    count: 4
    fluency: 0.50:0.67
    size:
    - 8
    - 6
    prefix: fresh7_high
seeds:
  n: 2
clocks:
- mode: realtime
  tick_hz: 6.67
  latency: measured
horizon: 400
output: runs/fresh_gain7_eval_joint_realtime/results.jsonl
