# DEVELOPMENT ONLY (the eighth stop's design round): the 12 dev-only kitchens of generator seeds 28613/28614 (the sixth stop's, never a headline) beside the greedy script, 2 seeds,
# paused. No learned module has these kitchens in a split, so the run carries no development flag; it is dev-only by declaration.
# check7d = MonTA-check7 (the seventh stop's frozen team, named MonTA-check7d in its dev records); check6gi = MonTA-check6.
# check8 = check7d + subtask_check: true (the robot's next subtask played forward against the inferred partner,
# monta/subtask_check.py: 3 candidates, 60-tick forward games, 2 draws per random member, margin 5, shaping 1);
# added in the round: check8d = check8 + subtask_draws: 4, subtask_margin: 10; check8h = check8d + subtask_horizon: 100;
# check8c = check8 + subtask_confirm: 4 (a winning candidate played again on 4 fresh draws, committed only if it still wins).
# work-pick-i = the strategy-only ablation of all three (work all game, still_partner_items: 20).
# The GA, park, GA-solo, check6gi, check7d and work-pick-i episodes are the seventh stop's records (same specs, kitchens,
# seeds; paused play is deterministic), copied first:
#
#   grep -v '"MonTA-check7+' /work/wt/gain7/runs/fresh_gain7_dev_gen/results.jsonl \
#     | sed 's#runs/fresh_gain7_dev_gen/kitchens/#runs/fresh_gain8_dev_gen/kitchens/#g' > runs/fresh_gain8_dev_gen/results.jsonl
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain8/dev_gen.yaml --quiet
name: fresh_gain8_dev_gen
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: GA-solo+GA
    partners: [{name: greedy, params: {solo: true}}, {name: greedy}]
  - name: MonTA-work-pick-i+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {name: greedy}
  - name: MonTA-check6gi+GA
    partners:
      - name: monta
        params: &c6 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     check_greedy_draws: 3, still_partner_items: 20}
      - {name: greedy}
  - name: MonTA-check7d+GA
    partners:
      - name: monta
        params: &c7 {<<: *c6, check_modes: [work, park, solo], check_draws: 4}
      - {name: greedy}
  - name: MonTA-check8+GA
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true}
      - {name: greedy}
  - name: MonTA-check8d+GA
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_draws: 4, subtask_margin: 10}
      - {name: greedy}
  - name: MonTA-check8h+GA
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_draws: 4, subtask_margin: 10, subtask_horizon: 100}
      - {name: greedy}
  - name: MonTA-check8c+GA
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_confirm: 4}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28613, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: dev6_low}
    - {seed: 28614, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: dev6_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain8_dev_gen/results.jsonl
