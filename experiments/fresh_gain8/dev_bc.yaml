# DEVELOPMENT ONLY (the eighth stop's design round): the bc stand-in (learned from the 2019 train games) on the five classic layouts, 2 seeds.
# check7d = MonTA-check7 (the seventh stop's frozen team, named MonTA-check7d in its dev records); check6gi = MonTA-check6.
# check8 = check7d + subtask_check: true (the robot's next subtask played forward against the inferred partner,
# monta/subtask_check.py: 3 candidates, 60-tick forward games, 2 draws per random member, margin 5, shaping 1);
# added in the round: check8d = check8 + subtask_draws: 4, subtask_margin: 10; check8h = check8d + subtask_horizon: 100;
# check8c = check8 + subtask_confirm: 4 (a winning candidate played again on 4 fresh draws, committed only if it still wins).
# work-pick-i = the strategy-only ablation of all three (work all game, still_partner_items: 20).
# The GA, park, GA-solo, check6gi, check7d and work-pick-i episodes are the seventh stop's records (same specs, kitchens,
# seeds; paused play is deterministic), copied first:
#
#   grep -v '"MonTA-check7+' /work/wt/gain7/runs/fresh_gain7_dev_bc/results.jsonl > runs/fresh_gain8_dev_bc/results.jsonl
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain8/dev_bc.yaml --quiet
name: fresh_gain8_dev_bc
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
  - name: MonTA-check7d+BC
    partners:
      - name: monta
        params: &c7 {<<: *c6, check_modes: [work, park, solo], check_draws: 4}
      - {name: bc}
  - name: MonTA-check8+BC
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true}
      - {name: bc}
  - name: MonTA-check8d+BC
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_draws: 4, subtask_margin: 10}
      - {name: bc}
  - name: MonTA-check8h+BC
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_draws: 4, subtask_margin: 10, subtask_horizon: 100}
      - {name: bc}
  - name: MonTA-check8c+BC
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_confirm: 4}
      - {name: bc}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain8_dev_bc/results.jsonl
