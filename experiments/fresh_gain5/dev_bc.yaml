# DEVELOPMENT ONLY (the fifth stop's design round): beside bc (learned from the 2019 train games) on the five classic layouts, 2 seeds; never the proxies.
# check5 = the fourth stop's MonTA-check4 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot) + park_hands: set_down (a park first sets down what the robot holds,
# in its forward games and live); check5y = check5 + park_yield: true (a park steps off the partner's
# route while its cell is out of reach). work-pick = its strategy-only ablation (work all game).
# check4's dev figures are the fourth stop's runs (fresh_gain4_dev*.yaml, the same kitchens and seeds).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/dev_bc.yaml --quiet
name: fresh_gain5_dev_bc
teams:
  - name: GA+BC
    partners: [{name: greedy}, {name: bc}]
  - name: park+BC
    partners: [{name: park}, {name: bc}]
  - name: MonTA-check5+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down}
      - {name: bc}
  - name: MonTA-check5y+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     park_yield: true}
      - {name: bc}
  - name: MonTA-work-pick+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {name: bc}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain5_dev_bc/results.jsonl
