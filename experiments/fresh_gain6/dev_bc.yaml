# DEVELOPMENT ONLY (the sixth stop's design round): the bc stand-in (learned from the 2019 train games) on the five classic layouts, 2 seeds.
# check6i = check5 + still_partner_items: 20 (a partner still 20 ticks: plan as if its hands were empty), work-pick-i
# its ablation (work all game, the same executor).
# check5 = the fifth stop's MonTA-check5; check6t = check5 + trigger_idle: 20 (a check at once when the partner
# has stood still 20 ticks, reading the partner over those ticks). work-pick = the strategy-only ablation.
# The check5, trivial and work-pick episodes are the fifth stop's records (same specs, kitchens and seeds; paused
# play is deterministic), copied in before the run so the sweep plays only check6t:
#
#   cp /work/wt/gain5/runs/fresh_gain5_dev_bc/results.jsonl runs/fresh_gain6_dev_bc/results.jsonl  (check5y lines dropped)
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6/dev_bc.yaml --quiet
# Added in the round: check6gi = check5 + check_greedy_draws: 3 + still_partner_items: 20.
name: fresh_gain6_dev_bc
teams:
  - name: GA+BC
    partners: [{name: greedy}, {name: bc}]
  - name: park+BC
    partners: [{name: park}, {name: bc}]
  - name: MonTA-check5+BC
    partners:
      - name: monta
        params: &c5 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down}
      - {name: bc}
  - name: MonTA-check6t+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     trigger_idle: 20}
      - {name: bc}
  - name: MonTA-check6i+BC
    partners:
      - name: monta
        params: {<<: *c5, still_partner_items: 20}
      - {name: bc}
  - name: MonTA-work-pick-i+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {name: bc}
  - name: MonTA-check6gi+BC
    partners:
      - name: monta
        params: {<<: *c5, check_greedy_draws: 3, still_partner_items: 20}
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
output: runs/fresh_gain6_dev_bc/results.jsonl
