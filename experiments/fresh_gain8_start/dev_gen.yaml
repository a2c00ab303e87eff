# DEVELOPMENT ONLY (eighth stop): experiments/fresh_gain7/dev_gen.yaml with MonTA-check7 (= check7d) and three variants whose first check comes earlier
# (switch_from: 1 / 3 / 5 instead of 10). The other teams' records are copied from the seventh stop's run (paused play is deterministic):
#   overcooked-pz copy-episodes runs/fresh_gain7_dev_gen/results.jsonl --config experiments/fresh_gain8_start/dev_gen.yaml
#   overcooked-pz sweep experiments/fresh_gain8_start/dev_gen.yaml --quiet
name: fresh_gain8_start_dev_gen
teams:
- name: GA+GA
  partners:
  - name: greedy
  - name: greedy
- name: park+GA
  partners:
  - name: park
  - name: greedy
- name: GA-solo+GA
  partners:
  - name: greedy
    params:
      solo: true
  - name: greedy
- name: MonTA-work-pick-i+GA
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
  - name: greedy
- name: MonTA-check7d+GA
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
  - name: greedy
- name: MonTA-check7s3+GA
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
  - name: greedy
- name: MonTA-check7s5+GA
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      switch_check: simulate
      switch_from: 5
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
  - name: greedy
- name: MonTA-check7s1+GA
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      switch_check: simulate
      switch_from: 1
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
  - name: greedy
layouts:
  generate:
  - seed: 28613
    count: 8
    fluency: 0.23:0.40
    size:
    - 9
    - 7
    prefix: dev6_low
  - seed: 28614
    count: 4
    fluency: 0.50:0.67
    size:
    - 8
    - 6
    prefix: dev6_high
seeds:
  n: 2
clocks:
- mode: paused
horizon: 400
output: runs/fresh_gain8_start_dev_gen/results.jsonl
