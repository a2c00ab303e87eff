# DEVELOPMENT ONLY (the seventh stop's design round): the mode model's 7 val kitchens beside the humanlike population (7 members), 1 seed.
# check6 = MonTA-check6 (the sixth stop's frozen team, here named MonTA-check6gi as in its dev records);
# Added in the round: check7d = check7 + check_draws: 4 (four forward games per mode against every random member).
# check7 = check6 + check_modes: [work, park, solo] (the check plays a third mode: greedy play planned as if the
# partner held and claimed nothing). GA-solo = that play all game (a script: a trivial team). work-pick-i = the
# strategy-only ablation of both (work all game, still_partner_items: 20). The GA, park, check6gi and work-pick-i
# episodes are the sixth stop's records (same specs, kitchens, seeds; paused play is deterministic), copied first:
#
#   grep -v '"MonTA-check\(5\|6t\|6i\|6it\|6g\|6m\)+\|"MonTA-work-pick+' /work/wt/gain6/runs/fresh_gain6_dev_population/results.jsonl > runs/fresh_gain7_dev_population/results.jsonl
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/dev_population.yaml --quiet
name: fresh_gain7_dev_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike}]
  - name: GA-solo+HL
    partners: [{name: greedy, params: {solo: true}}, {population: humanlike}]
  - name: MonTA-work-pick-i+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {population: humanlike}
  - name: MonTA-check6gi+HL
    partners:
      - name: monta
        params: &c6 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     check_greedy_draws: 3, still_partner_items: 20}
      - {population: humanlike}
  - name: MonTA-check7+HL
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo]}
      - {population: humanlike}
  - name: MonTA-check7d+HL
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo], check_draws: 4}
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
output: runs/fresh_gain7_dev_population/results.jsonl
