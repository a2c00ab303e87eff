# DEVELOPMENT ONLY (the sixth stop's design round): 12 kitchens generated from seeds recorded as dev-only
# (28613: 8 cramped, fluency 0.23-0.40, 9x7; 28614: 4 open, 0.50-0.67, 8x6; the bands of the fresh sets; never a
# headline), greedy partner, 2 seeds, paused (real time: dev_gen_realtime.yaml). check5 = MonTA-check5;
# check6t = check5 + trigger_idle: 20 (paused, check_alone changes
# no decision: the monitor, model and check all land on the tick they are asked); check6g = check5 +
# check_greedy_draws: 3 (three forward games per mode against the greedy member: its unstuck draws); check6m = check5 +
# check_margin: 20. No learned module has these kitchens in a split, so the
# run carries no development flag; it is dev-only by this declaration (and docs/results/adaptation_gain.md).
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6/dev_gen.yaml --quiet
# Added in the round: check6gi = check6g + still_partner_items: 20.
name: fresh_gain6_dev_gen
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
        params: {<<: *c5, trigger_idle: 20}
      - {name: greedy}
  - name: MonTA-check6g+GA
    partners:
      - name: monta
        params: {<<: *c5, check_greedy_draws: 3}
      - {name: greedy}
  - name: MonTA-check6m+GA
    partners:
      - name: monta
        params: {<<: *c5, check_margin: 20}
      - {name: greedy}
  - name: MonTA-check6i+GA
    partners:
      - name: monta
        params: {<<: *c5, still_partner_items: 20}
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
  generate:
    - {seed: 28613, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: dev6_low}
    - {seed: 28614, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: dev6_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain6_dev_gen/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check5+GA: MonTA-work-pick+GA, MonTA-check6t+GA: MonTA-work-pick+GA, MonTA-check6g+GA: MonTA-work-pick+GA,
                MonTA-check6m+GA: MonTA-work-pick+GA}
