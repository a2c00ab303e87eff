# Ninth stop's evaluation (lead): the frozen MonTA-check7 (87178c3, the team of record since the seventh stop; nothing
# changed in what it decides: paused episodes replay exactly), on 12 more kitchens generated when this config is loaded
# from generator seeds 28418 (8 cramped, fluency 0.23-0.40, 9x7) and 28420 (4 open, 0.50-0.67, 8x6), used nowhere
# before (grep of the repository and every helper's experiments/); nothing was tuned on them. The sweep refuses a twin
# of any shipped kitchen or of one the mode model learned from. With the 24 kitchens of seeds 28413/28414 and
# 28417/28419 it gives MonTA-check7 36 fresh kitchens.
# MonTA-check7: first_pick: work, stay member, check_partner: posterior, check_margin: 10, check_horizon: 150,
# check_state: snapshot, park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20,
# check_modes: [work, park, solo], check_draws: 4, switch_from: 10. Its strategy-only ablation is MonTA-work-pick-i
# (work all game, same executor, still_partner_items: 20). GA-solo (the greedy play planned as if the partner held
# nothing) is a trivial team.
#
#   Beside the switching population, 4 members that change at tick 200, paused, 2 seeds; joint+SW: the joint planner in the robot seat.
#   overcooked-pz sweep experiments/fresh_gain9/switching.yaml
#   overcooked-pz report runs/fresh_gain9_eval_switching/results.jsonl --gain --pool-population --fluency-rule park+SW,GA+SW --ablation MonTA-check7+SW=MonTA-work-pick-i+SW
name: fresh_gain9_eval_switching
teams:
- name: GA+SW
  partners:
  - name: greedy
  - population: switching
- name: park+SW
  partners:
  - name: park
  - population: switching
- name: GA-solo+SW
  partners:
  - name: greedy
    params:
      solo: true
  - population: switching
- name: joint+SW
  partners:
  - name: joint
  - population: switching
- name: MonTA-check7+SW
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      switch_check: simulate
      switch_from: 10
      max_switches: 3
      first_pick: work
      partner_library:
      - greedy
      - paced
      - slow
      - fast
      - bc
      - stay
      check_partner: posterior
      check_margin: 10
      check_horizon: 150
      check_state: snapshot
      park_hands: set_down
      check_greedy_draws: 3
      still_partner_items: 20
      check_modes:
      - work
      - park
      - solo
      check_draws: 4
  - population: switching
- name: MonTA-work-pick-i+SW
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      mode_switch: false
      first_pick: work
      still_partner_items: 20
  - population: switching
layouts:
  generate:
  - seed: 28418
    count: 8
    fluency: 0.23:0.40
    size:
    - 9
    - 7
    prefix: fresh9_low
  - seed: 28420
    count: 4
    fluency: 0.50:0.67
    size:
    - 8
    - 6
    prefix: fresh9_high
seeds:
  n: 2
clocks:
- mode: paused
horizon: 400
output: runs/fresh_gain9_eval_switching/results.jsonl
report:
  gain:
    fluency_rule:
      below: park+SW
      otherwise: GA+SW
      threshold: 0.45
    ablations:
      MonTA-check7+SW: MonTA-work-pick-i+SW
