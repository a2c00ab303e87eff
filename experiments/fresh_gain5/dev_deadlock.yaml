# DEVELOPMENT ONLY (the fifth stop's design round): 8 cramped kitchens generated from seeds 28611 and 28612 (8 each), seeds
# recorded here as dev-only (never a headline), the low band of the fresh sets (fluency 0.23-0.40, 9x7),
# to find kitchens where two greedy scripts deadlock and see why working first loses there.
# check4 = the fourth stop's MonTA-check4; check5 = check4 + park_hands: set_down; check5y = check5 + park_yield: true.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/dev_deadlock.yaml --quiet
name: fresh_gain5_dev_deadlock
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check4+GA
    partners:
      - name: monta
        params: &c4 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot}
      - {name: greedy}
  - name: MonTA-check5+GA
    partners:
      - name: monta
        params: {<<: *c4, park_hands: set_down}
      - {name: greedy}
  - name: MonTA-check5y+GA
    partners:
      - name: monta
        params: {<<: *c4, park_hands: set_down, park_yield: true}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28611, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: dev5_low}
    - {seed: 28612, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: dev5_more}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain5_dev_deadlock/results.jsonl
