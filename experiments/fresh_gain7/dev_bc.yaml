# DEVELOPMENT ONLY (the seventh stop's design round): the bc stand-in (learned from the 2019 train games) on the five classic layouts, 2 seeds.
# check6 = MonTA-check6 (the sixth stop's frozen team, here named MonTA-check6gi as in its dev records);
# Added in the round: check7d = check7 + check_draws: 4 (four forward games per mode against every random member).
# check7 = check6 + check_modes: [work, park, solo] (the check plays a third mode: greedy play planned as if the
# partner held and claimed nothing). GA-solo = that play all game (a script: a trivial team). work-pick-i = the
# strategy-only ablation of both (work all game, still_partner_items: 20). The GA, park, check6gi and work-pick-i
# episodes are the sixth stop's records (same specs, kitchens, seeds; paused play is deterministic), copied first:
#
#   grep -v '"MonTA-check\(5\|6t\|6i\|6it\|6g\|6m\)+\|"MonTA-work-pick+' /work/wt/gain6/runs/fresh_gain6_dev_bc/results.jsonl > runs/fresh_gain7_dev_bc/results.jsonl
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/dev_bc.yaml --quiet
name: fresh_gain7_dev_bc
teams:
  - name: GA+BC
    partners: [{name: greedy}, {name: bc}]
  - name: park+BC
    partners: [{name: park}, {name: bc}]
  - name: GA-solo+BC
    partners: [{name: greedy, params: {solo: true}}, {name: bc}]
  - name: MonTA-work-pick-i+BC
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {name: bc}
  - name: MonTA-check6gi+BC
    partners:
      - name: monta
        params: &c6 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     check_greedy_draws: 3, still_partner_items: 20}
      - {name: bc}
  - name: MonTA-check7+BC
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo]}
      - {name: bc}
  - name: MonTA-check7d+BC
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo], check_draws: 4}
      - {name: bc}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain7_dev_bc/results.jsonl
