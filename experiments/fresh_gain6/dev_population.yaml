# DEVELOPMENT ONLY (the sixth stop's design round): the humanlike population (7 members) on the 7 val kitchens, 1 seed.
# check6i = check5 + still_partner_items: 20 (a partner still 20 ticks: plan as if its hands were empty), work-pick-i
# its ablation (work all game, the same executor).
# check5 = the fifth stop's MonTA-check5; check6t = check5 + trigger_idle: 20 (a check at once when the partner
# has stood still 20 ticks, reading the partner over those ticks). work-pick = the strategy-only ablation.
# The check5, trivial and work-pick episodes are the fifth stop's records (same specs, kitchens and seeds; paused
# play is deterministic), copied in before the run so the sweep plays only check6t:
#
#   cp /work/wt/gain5/runs/fresh_gain5_dev_population/results.jsonl runs/fresh_gain6_dev_population/results.jsonl  (check5y lines dropped)
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6/dev_population.yaml --quiet
# Added in the round: check6gi = check5 + check_greedy_draws: 3 + still_partner_items: 20.
name: fresh_gain6_dev_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike}]
  - name: MonTA-check5+HL
    partners:
      - name: monta
        params: &c5 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down}
      - {population: humanlike}
  - name: MonTA-check6t+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     trigger_idle: 20}
      - {population: humanlike}
  - name: MonTA-check6i+HL
    partners:
      - name: monta
        params: {<<: *c5, still_partner_items: 20}
      - {population: humanlike}
  - name: MonTA-work-pick-i+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {population: humanlike}
  - name: MonTA-check6gi+HL
    partners:
      - name: monta
        params: {<<: *c5, check_greedy_draws: 3, still_partner_items: 20}
      - {population: humanlike}
  - name: MonTA-work-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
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
development: true
output: runs/fresh_gain6_dev_population/results.jsonl
