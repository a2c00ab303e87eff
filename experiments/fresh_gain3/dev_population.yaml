# DEVELOPMENT ONLY (see dev.yaml): the humanlike (7 members) and switching (4 members) partner
# populations on the mode model's 7 val kitchens, 1 seed.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/dev_population.yaml --quiet
name: fresh_gain3_dev_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike}]
  - name: MonTA-modes-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {population: humanlike}
  - name: MonTA-work-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: humanlike}
  - name: MonTA-check+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3}
      - {population: humanlike}
  - name: MonTA-post+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay], check_partner: posterior, check_margin: 10}
      - {population: humanlike}
  - name: MonTA-post150+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay], check_partner: posterior, check_margin: 10, check_horizon: 150}
      - {population: humanlike}
  - name: MonTA-post0+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay], check_partner: posterior, check_horizon: 150}
      - {population: humanlike}
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: MonTA-modes-pick+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {population: switching}
  - name: MonTA-work-pick+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: switching}
  - name: MonTA-check+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3}
      - {population: switching}
  - name: MonTA-post+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay], check_partner: posterior, check_margin: 10}
      - {population: switching}
  - name: MonTA-post150+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay], check_partner: posterior, check_margin: 10, check_horizon: 150}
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
development: true  # the val kitchens only (checked); every record stamped; reports say development
output: runs/fresh_gain3_dev_population/results.jsonl
