# DEVELOPMENT ONLY (eighth stop): experiments/fresh_gain7/dev_bc.yaml with MonTA-check7 (= check7d) and a variant whose first check comes earlier
# (switch_from: 3 instead of 10). The other teams' records are copied from the seventh stop's run (paused play is deterministic):
#   overcooked-pz copy-episodes runs/fresh_gain7_dev_bc/results.jsonl --config experiments/fresh_gain8_start/dev_bc.yaml
#   overcooked-pz sweep experiments/fresh_gain8_start/dev_bc.yaml --quiet
name: fresh_gain8_start_dev_bc
teams:
- name: GA+BC
  partners:
  - name: greedy
  - name: bc
- name: park+BC
  partners:
  - name: park
  - name: bc
- name: GA-solo+BC
  partners:
  - name: greedy
    params:
      solo: true
  - name: bc
- name: MonTA-work-pick-i+BC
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
  - name: bc
- name: MonTA-check7d+BC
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
  - name: bc
- name: MonTA-check7s3+BC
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
  - name: bc
layouts:
  names:
  - cramped_room
  - asymmetric_advantages
  - coordination_ring
  - forced_coordination
  - counter_circuit_o_1order
seeds:
  n: 2
clocks:
- mode: paused
horizon: 400
old_dynamics: true
output: runs/fresh_gain8_start_dev_bc/results.jsonl
