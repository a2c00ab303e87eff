# DEVELOPMENT ONLY (eighth stop): experiments/fresh_gain7/dev_population.yaml with MonTA-check7 (= check7d) and a variant whose first check comes earlier
# (switch_from: 3 instead of 10). The other teams' records are copied from the seventh stop's run (paused play is deterministic):
#   overcooked-pz copy-episodes runs/fresh_gain7_dev_population/results.jsonl --config experiments/fresh_gain8_start/dev_population.yaml
#   overcooked-pz sweep experiments/fresh_gain8_start/dev_population.yaml --quiet
name: fresh_gain8_start_dev_population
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
- name: MonTA-check7d+HL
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
- name: MonTA-check7s3+HL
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
layouts:
- monta/models/modes/kitchens/modes_low_004.yaml
- monta/models/modes/kitchens/modes_low_008.yaml
- monta/models/modes/kitchens/modes_low_012.yaml
- monta/models/modes/kitchens/modes_low_016.yaml
- monta/models/modes/kitchens/modes_mid_004.yaml
- monta/models/modes/kitchens/modes_high_004.yaml
- monta/models/modes/kitchens/modes_high_008.yaml
seeds:
  n: 1
clocks:
- mode: paused
horizon: 400
development: true
output: runs/fresh_gain8_start_dev_population/results.jsonl
