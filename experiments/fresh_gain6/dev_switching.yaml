# DEVELOPMENT ONLY (the sixth stop's design round): the mode model's 7 val kitchens beside the 4 switching members, 1 seed.
# check5 = the fifth stop's MonTA-check5; check6t = check5 + trigger_idle: 20 (a check at once when the partner has
# stood still 20 ticks, reading the partner over those ticks); check6i = check5 + still_partner_items: 20 (once the partner has stood still 20 ticks, the robot's
# greedy play, live and in the forward games, plans as if its hands were empty); check6it = check6i + trigger_idle: 20;
# work-pick-i = work all game with still_partner_items: 20 (check6i's strategy-only ablation);
# work-pick = the strategy-only ablation. The check5, trivial
# and work-pick episodes are the fifth stop's records (same specs, kitchens, seeds; paused play is deterministic):
#
#   cp /work/wt/gain5/runs/fresh_gain5_dev_switching/results.jsonl runs/fresh_gain6_dev_switching/results.jsonl  (check5y lines dropped)
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6/dev_switching.yaml --quiet
# Added in the round: check6gi = check5 + check_greedy_draws: 3 + still_partner_items: 20.
name: fresh_gain6_dev_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: MonTA-check5+SW
    partners:
      - name: monta
        params: &c5 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down}
      - {population: switching}
  - name: MonTA-check6t+SW
    partners:
      - name: monta
        params: {<<: *c5, trigger_idle: 20}
      - {population: switching}
  - name: MonTA-check6i+SW
    partners:
      - name: monta
        params: {<<: *c5, still_partner_items: 20}
      - {population: switching}
  - name: MonTA-check6it+SW
    partners:
      - name: monta
        params: {<<: *c5, still_partner_items: 20, trigger_idle: 20}
      - {population: switching}
  - name: MonTA-check6gi+SW
    partners:
      - name: monta
        params: {<<: *c5, check_greedy_draws: 3, still_partner_items: 20}
      - {population: switching}
  - name: MonTA-work-pick+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: switching}
  - name: MonTA-work-pick-i+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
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
output: runs/fresh_gain6_dev_switching/results.jsonl
