# DEVELOPMENT ONLY (the fourth stop's design round): the humanlike population (7 members) on the 7 val kitchens, 1 seed
# (the switching population is left to the evaluation: CPU). No fc3 / fwd-pick here: the forward first
# pick works on all 7 val kitchens at seed 0 (fresh_gain4_dev: fwd-pick == work-pick on every kitchen and
# seed), so beside any partner fc3 plays check3s's game.
# Variants (docs/results/adaptation_gain.md, fourth stop): check3s = the third stop's MonTA-check3 with
# check_state: snapshot; mc3 = check3s with the mode model's first pick (first_pick: model); fc3 = check3s
# with the first pick from forward games at tick 0 over the library (first_pick: forward); *-pick = the
# strategy-only ablations (the same first pick, mode_switch: false).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain4/dev_population.yaml --quiet
name: fresh_gain4_dev_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike}]
  - name: MonTA-check3s+HL
    partners:
      - name: monta
        params: &c3 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot}
      - {population: humanlike}
  - name: MonTA-mc3+HL
    partners:
      - name: monta
        params: {<<: *c3, first_pick: model}
      - {population: humanlike}
  - name: MonTA-modes-pick+HL
    partners:
      - name: monta
        params: &pick {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {population: humanlike}
  - name: MonTA-work-pick+HL
    partners:
      - name: monta
        params: {<<: *pick, first_pick: work}
      - {population: humanlike}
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
output: runs/fresh_gain4_dev_population/results.jsonl
