# DEVELOPMENT ONLY (the fourth stop's design round): the mode model's 7 val kitchens beside the greedy script, 2 seeds.
# Variants (docs/results/adaptation_gain.md, fourth stop): check3s = the third stop's MonTA-check3 with
# check_state: snapshot; mc3 = check3s with the mode model's first pick (first_pick: model); fc3 = check3s
# with the first pick from forward games at tick 0 over the library (first_pick: forward); *-pick = the
# strategy-only ablations (the same first pick, mode_switch: false).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain4/dev.yaml --quiet
name: fresh_gain4_dev
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check3s+GA
    partners:
      - name: monta
        params: &c3 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot}
      - {name: greedy}
  - name: MonTA-mc3+GA
    partners:
      - name: monta
        params: {<<: *c3, first_pick: model}
      - {name: greedy}
  - name: MonTA-fc3+GA
    partners:
      - name: monta
        params: {<<: *c3, first_pick: forward}
      - {name: greedy}
  - name: MonTA-modes-pick+GA
    partners:
      - name: monta
        params: &pick {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: greedy}
  - name: MonTA-work-pick+GA
    partners:
      - name: monta
        params: {<<: *pick, first_pick: work}
      - {name: greedy}
  - name: MonTA-fwd-pick+GA
    partners:
      - name: monta
        params: {<<: *c3, first_pick: forward, mode_switch: false}
      - {name: greedy}
layouts:
  - monta/models/modes/kitchens/modes_low_004.yaml
  - monta/models/modes/kitchens/modes_low_008.yaml
  - monta/models/modes/kitchens/modes_low_012.yaml
  - monta/models/modes/kitchens/modes_low_016.yaml
  - monta/models/modes/kitchens/modes_mid_004.yaml
  - monta/models/modes/kitchens/modes_high_004.yaml
  - monta/models/modes/kitchens/modes_high_008.yaml
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
development: true  # the val kitchens only (checked); every record stamped; reports say development
output: runs/fresh_gain4_dev/results.jsonl
