# DEVELOPMENT ONLY (the seventh stop's design round): the mode model's 7 val kitchens beside the switching population (4 members), 1 seed.
# check6 = MonTA-check6 (the sixth stop's frozen team, here named MonTA-check6gi as in its dev records);
# Added in the round: check7d = check7 + check_draws: 4 (four forward games per mode against every random member).
# check7 = check6 + check_modes: [work, park, solo] (the check plays a third mode: greedy play planned as if the
# partner held and claimed nothing). GA-solo = that play all game (a script: a trivial team). work-pick-i = the
# strategy-only ablation of both (work all game, still_partner_items: 20). The GA, park, check6gi and work-pick-i
# episodes are the sixth stop's records (same specs, kitchens, seeds; paused play is deterministic), copied first:
#
#   grep -v '"MonTA-check\(5\|6t\|6i\|6it\|6g\|6m\)+\|"MonTA-work-pick+' /work/wt/gain6/runs/fresh_gain6_dev_switching/results.jsonl > runs/fresh_gain7_dev_switching/results.jsonl
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/dev_switching.yaml --quiet
name: fresh_gain7_dev_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: GA-solo+SW
    partners: [{name: greedy, params: {solo: true}}, {population: switching}]
  - name: MonTA-work-pick-i+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {population: switching}
  - name: MonTA-check6gi+SW
    partners:
      - name: monta
        params: &c6 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     check_greedy_draws: 3, still_partner_items: 20}
      - {population: switching}
  - name: MonTA-check7+SW
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo]}
      - {population: switching}
  - name: MonTA-check7d+SW
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo], check_draws: 4}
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
output: runs/fresh_gain7_dev_switching/results.jsonl
