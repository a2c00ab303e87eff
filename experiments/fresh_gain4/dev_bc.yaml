# DEVELOPMENT ONLY (the fourth stop's design round): the human-proxy setting's stand-in: bc (cloned from the 2019 train games, never the
# proxies' test games) on the five classic layouts, 2019 rules, 2 seeds (held out from the mode model: no development flag).
# No fc3 here: beside greedy it played check3s's game on every val kitchen (its first pick: work), so it
# was dropped for the simpler check3s. No mc3 either: run after the humanlike dev, where it fell below GA+HL
# (fresh_gain4_dev_population), so only check3s was left to check beside bc.
# Variants (docs/results/adaptation_gain.md, fourth stop): check3s = the third stop's MonTA-check3 with
# check_state: snapshot; mc3 = check3s with the mode model's first pick (first_pick: model); fc3 = check3s
# with the first pick from forward games at tick 0 over the library (first_pick: forward); *-pick = the
# strategy-only ablations (the same first pick, mode_switch: false).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain4/dev_bc.yaml --quiet
name: fresh_gain4_dev_bc
teams:
  - name: GA+BC
    partners: [{name: greedy}, {name: bc}]
  - name: park+BC
    partners: [{name: park}, {name: bc}]
  - name: MonTA-check3s+BC
    partners:
      - name: monta
        params: &c3 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot}
      - {name: bc}
  - name: MonTA-modes-pick+BC
    partners:
      - name: monta
        params: &pick {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: bc}
  - name: MonTA-work-pick+BC
    partners:
      - name: monta
        params: {<<: *pick, first_pick: work}
      - {name: bc}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain4_dev_bc/results.jsonl
