# DEVELOPMENT ONLY: the human-proxy setting's stand-in: the `bc` partner (behaviour-cloned from the
# 2019 *train* games, never the proxies' test games) on the five classic layouts, the 2019 rules, 2 seeds.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/dev_bc.yaml --quiet   (bc is built for these layouts: the guard lets it)
name: fresh_gain3_dev_bc
teams:
  - name: GA+BC
    partners: [{name: greedy}, {name: bc}]
  - name: park+BC
    partners: [{name: park}, {name: bc}]
  - name: MonTA-modes-pick+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: bc}
  - name: MonTA-work-pick+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {name: bc}
  - name: MonTA-check+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3}
      - {name: bc}
  - name: MonTA-post+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay], check_partner: posterior, check_margin: 10}
      - {name: bc}
  - name: MonTA-post150+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay], check_partner: posterior, check_margin: 10, check_horizon: 150}
      - {name: bc}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain3_dev_bc/results.jsonl
