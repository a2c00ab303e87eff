# Ninth stop (lead): the frozen MonTA-check7 (87178c3) beside the switching population on the 12 kitchens of generator
# seeds 28417/28419 (the eighth stop's evaluation kitchens), where only MonTA-check7e had played beside the populations.
# Nothing is tuned here: it separates the design from the kitchens in the eighth stop's check7e figures. The other
# teams' episodes are the eighth stop's (paused play is deterministic), copied in first:
#   overcooked-pz copy-episodes runs/fresh_gain8_eval_switching/results.jsonl --config experiments/fresh_gain9/check7_switching.yaml
#   overcooked-pz sweep experiments/fresh_gain9/check7_switching.yaml --teams MonTA-check7+SW
#   overcooked-pz report runs/fresh_gain9_check7_switching/results.jsonl --gain --pool-population --fluency-rule park+SW,GA+SW --ablation MonTA-check7+SW=MonTA-work-pick-i+SW --ablation MonTA-check7e+SW=MonTA-work-pick-i+SW
name: fresh_gain9_check7_switching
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
- name: MonTA-check7e+SW
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      switch_check: simulate
      switch_from: 3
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
  - seed: 28417
    count: 8
    fluency: 0.23:0.40
    size:
    - 9
    - 7
    prefix: fresh8_low
  - seed: 28419
    count: 4
    fluency: 0.50:0.67
    size:
    - 8
    - 6
    prefix: fresh8_high
seeds:
  n: 2
clocks:
- mode: paused
horizon: 400
output: runs/fresh_gain9_check7_switching/results.jsonl
report:
  gain:
    fluency_rule:
      below: park+SW
      otherwise: GA+SW
      threshold: 0.45
    ablations:
      MonTA-check7e+SW: MonTA-work-pick-i+SW
      MonTA-check7+SW: MonTA-work-pick-i+SW
