# DEVELOPMENT ONLY: the third stop's design was chosen on these runs: the 7 val kitchens of the mode
# model (the `val` split of monta/models/modes/provenance.json, generator seeds 28901-28903), never
# an evaluation kitchen. Greedy partner, 2 seeds. MonTA-check+GA is the second stop's team as it ran;
# the others change one named part at a time (see docs/results/adaptation_gain.md, third stop).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/dev.yaml --quiet
#   overcooked-pz report runs/fresh_gain3_dev/results.jsonl --gain --ablation MonTA-check+GA=MonTA-modes-pick+GA \
#     --ablation MonTA-work+GA=MonTA-work-pick+GA --ablation MonTA-post+GA=MonTA-work-pick+GA \
#     --ablation MonTA-post150+GA=MonTA-work-pick+GA --ablation MonTA-post0+GA=MonTA-work-pick+GA
name: fresh_gain3_dev
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-modes-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: greedy}
  - name: MonTA-work-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {name: greedy}
  - name: MonTA-check+GA
    partners:
      - name: monta
        params: &check {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                        switch_from: 10, max_switches: 3}
      - {name: greedy}
  - name: MonTA-work+GA
    partners:
      - name: monta
        params: {<<: *check, first_pick: work, partner_library: &library [greedy, paced, slow, fast, bc, stay]}
      - {name: greedy}
  - name: MonTA-post+GA
    partners:
      - name: monta
        params: {<<: *check, first_pick: work, partner_library: *library, check_partner: posterior, check_margin: 10}
      - {name: greedy}
  - name: MonTA-post150+GA
    partners:
      - name: monta
        params: {<<: *check, first_pick: work, partner_library: *library, check_partner: posterior, check_margin: 10,
                 check_horizon: 150}
      - {name: greedy}
  - name: MonTA-post0+GA
    partners:
      - name: monta
        params: {<<: *check, first_pick: work, partner_library: *library, check_partner: posterior, check_horizon: 150}
      - {name: greedy}
  # after the evaluation run, dev only: an earlier first look (docs: 'Not done at the third stop')
  - name: MonTA-post150-from5+GA
    partners:
      - name: monta
        params: {<<: *check, first_pick: work, partner_library: *library, check_partner: posterior, check_margin: 10,
                 check_horizon: 150, switch_from: 5}
      - {name: greedy}
  - name: MonTA-post150-from2+GA
    partners:
      - name: monta
        params: {<<: *check, first_pick: work, partner_library: *library, check_partner: posterior, check_margin: 10,
                 check_horizon: 150, switch_from: 2}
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
output: runs/fresh_gain3_dev/results.jsonl
