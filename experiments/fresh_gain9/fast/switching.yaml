# Ninth stop, after the faster greedy rules (1377f15: the same decisions, one check-laden game 3.5 s -> 2.3 s): the frozen
# MonTA-check7 (87178c3) on 12 more kitchens generated when this config is loaded from generator seeds 28421 (8 cramped,
# fluency 0.23-0.40, 9x7) and 28422 (4 open, 0.50-0.67, 8x6), used nowhere before (grep of the repository and every
# helper's experiments/); nothing was tuned on them. The question: with a check that costs less wall time, does real time
# lose less against paused play? (On the dev kitchens a check landing in 1 tick instead of 2 recovered all of it:
# experiments/fresh_gain9/dev_latency.yaml.) Teams, seeds and clocks as experiments/fresh_gain9/config.yaml.
#
#   Beside the switching population, 4 members that change at tick 200, paused, 2 seeds; joint+SW: the joint planner in the robot seat.
#   overcooked-pz sweep experiments/fresh_gain9/fast/switching.yaml
name: fresh_gain9_fast_switching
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
- mode: paused
horizon: 400
output: runs/fresh_gain9_fast_switching/results.jsonl
report:
  gain:
    fluency_rule:
      below: park+SW
      otherwise: GA+SW
      threshold: 0.45
    ablations:
      MonTA-check7+SW: MonTA-work-pick-i+SW
