# DEVELOPMENT ONLY (the sixth stop's design round): the mode model's 7 val kitchens beside the greedy script, 2 seeds.
# check6i = check5 + still_partner_items: 20 (a partner still 20 ticks: plan as if its hands were empty), work-pick-i
# its ablation (work all game, the same executor); check6g = check5 + check_greedy_draws: 3.
# check5 = the fifth stop's MonTA-check5; check6t = check5 + trigger_idle: 20. The check5, trivial and work-pick
# episodes are the fifth stop's records (same specs, kitchens, seeds; paused play is deterministic), copied first:
#
#   cp /work/wt/gain5/runs/fresh_gain5_dev/results.jsonl runs/fresh_gain6_dev/results.jsonl  (check5y lines dropped)
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6/dev.yaml --quiet
# Added in the round: check6gi = check6g + still_partner_items: 20.
name: fresh_gain6_dev
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check5+GA
    partners:
      - name: monta
        params: &c5 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down}
      - {name: greedy}
  - name: MonTA-check6t+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     trigger_idle: 20}
      - {name: greedy}
  - name: MonTA-check6i+GA
    partners:
      - name: monta
        params: {<<: *c5, still_partner_items: 20}
      - {name: greedy}
  - name: MonTA-check6g+GA
    partners:
      - name: monta
        params: {<<: *c5, check_greedy_draws: 3}
      - {name: greedy}
  - name: MonTA-work-pick-i+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {name: greedy}
  - name: MonTA-check6gi+GA
    partners:
      - name: monta
        params: {<<: *c5, check_greedy_draws: 3, still_partner_items: 20}
      - {name: greedy}
  - name: MonTA-work-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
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
output: runs/fresh_gain6_dev/results.jsonl
