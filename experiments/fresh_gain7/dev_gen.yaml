# DEVELOPMENT ONLY (the seventh stop's design round): 12 kitchens generated from seeds recorded as dev-only in the sixth stop
# (28613: 8 cramped, fluency 0.23-0.40, 9x7; 28614: 4 open, 0.50-0.67, 8x6; never a headline), greedy partner, 2 seeds,
# paused. No learned module has these kitchens in a split, so the run carries no development flag; it is dev-only by
# this declaration (and docs/results/adaptation_gain.md).
# check6 = MonTA-check6 (the sixth stop's frozen team, here named MonTA-check6gi as in its dev records);
# Added in the round: check7d = check7 + check_draws: 4 (four forward games per mode against every random member).
# check7 = check6 + check_modes: [work, park, solo] (the check plays a third mode: greedy play planned as if the
# partner held and claimed nothing). GA-solo = that play all game (a script: a trivial team). work-pick-i = the
# strategy-only ablation of both (work all game, still_partner_items: 20). The GA, park, check6gi and work-pick-i
# episodes are the sixth stop's records (same specs, kitchens, seeds; paused play is deterministic), copied first:
#
#   grep -v '"MonTA-check\(5\|6t\|6i\|6it\|6g\|6m\|6a\|6at\)+\|"MonTA-work-pick+' /work/wt/gain6/runs/fresh_gain6_dev_gen/results.jsonl \
#     | sed 's#runs/fresh_gain6_dev_gen/kitchens/#runs/fresh_gain7_dev_gen/kitchens/#g' > runs/fresh_gain7_dev_gen/results.jsonl
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/dev_gen.yaml --quiet
name: fresh_gain7_dev_gen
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
  - name: MonTA-check7+GA
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo]}
      - {name: greedy}
  - name: MonTA-check7d+GA
    partners:
      - name: monta
        params: {<<: *c6, check_modes: [work, park, solo], check_draws: 4}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28613, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: dev6_low}
    - {seed: 28614, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: dev6_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain7_dev_gen/results.jsonl
