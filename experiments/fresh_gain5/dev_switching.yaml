# DEVELOPMENT ONLY (the fifth stop's design round): the switching population (4 members that change at tick 200) on the 7 val kitchens, 1 seed.
# check5 = the fourth stop's MonTA-check4 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot) + park_hands: set_down (a park first sets down what the robot holds,
# in its forward games and live); check5y = check5 + park_yield: true (a park steps off the partner's
# route while its cell is out of reach). work-pick = its strategy-only ablation (work all game).
# check4's dev figures are the fourth stop's runs (fresh_gain4_dev*.yaml, the same kitchens and seeds).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/dev_switching.yaml --quiet
name: fresh_gain5_dev_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: MonTA-check5+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down}
      - {population: switching}
  - name: MonTA-check5y+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     park_yield: true}
      - {population: switching}
  - name: MonTA-work-pick+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: switching}
layouts:
  - monta/models/modes/kitchens/modes_low_004.yaml
  - monta/models/modes/kitchens/modes_low_008.yaml
  - monta/models/modes/kitchens/modes_low_012.yaml
  - monta/models/modes/kitchens/modes_low_016.yaml
  - monta/models/modes/kitchens/modes_mid_004.yaml
  - monta/models/modes/kitchens/modes_high_004.yaml
  - monta/models/modes/kitchens/modes_high_008.yaml
seeds: {n: 1}
clocks:
  - {mode: paused}
horizon: 400
development: true
output: runs/fresh_gain5_dev_switching/results.jsonl
