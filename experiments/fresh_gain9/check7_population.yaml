# Ninth stop (lead): the frozen MonTA-check7 (87178c3) beside the population population on the 12 kitchens of generator
# seeds 28417/28419 (the eighth stop's evaluation kitchens), where only MonTA-check7e had played beside the populations.
# Nothing is tuned here: it separates the design from the kitchens in the eighth stop's check7e figures. The other
# teams' episodes are the eighth stop's (paused play is deterministic), copied in first:
#   overcooked-pz copy-episodes runs/fresh_gain8_eval_population/results.jsonl --config experiments/fresh_gain9/check7_population.yaml
#   overcooked-pz sweep experiments/fresh_gain9/check7_population.yaml --teams MonTA-check7+HL
#   overcooked-pz report runs/fresh_gain9_check7_population/results.jsonl --gain --pool-population --fluency-rule park+HL,GA+HL --ablation MonTA-check7+HL=MonTA-work-pick-i+HL --ablation MonTA-check7e+HL=MonTA-work-pick-i+HL
name: fresh_gain9_check7_population
teams:
- name: GA+HL
  partners:
  - name: greedy
  - population: humanlike
- name: park+HL
  partners:
  - name: park
  - population: humanlike
- name: GA-solo+HL
  partners:
  - name: greedy
    params:
      solo: true
  - population: humanlike
- name: joint+HL
  partners:
  - name: joint
  - population: humanlike
- name: MonTA-check7+HL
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
  - population: humanlike
- name: MonTA-check7e+HL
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
  - population: humanlike
- name: MonTA-work-pick-i+HL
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
  - population: humanlike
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
output: runs/fresh_gain9_check7_population/results.jsonl
report:
  gain:
    fluency_rule:
      below: park+HL
      otherwise: GA+HL
      threshold: 0.45
    ablations:
      MonTA-check7e+HL: MonTA-work-pick-i+HL
      MonTA-check7+HL: MonTA-work-pick-i+HL
