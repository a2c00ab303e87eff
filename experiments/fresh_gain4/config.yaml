# Fourth stop, greedy partner, paused: 12 kitchens generated when this config is loaded from
# generator seeds no one had used (28407: 8 cramped, fluency 0.23-0.40, 9x7; 28408: 4 open, 0.50-0.67, 8x6;
# the bands of fresh_gain3), 5 seeds. The sweep refuses a twin of any shipped kitchen or of one the mode model learned from.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain4/config.yaml
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain4/joint.yaml
#   { cat runs/fresh_gain4/results.jsonl; sed 's#runs/fresh_gain4_joint/kitchens/#runs/fresh_gain4/kitchens/#g' runs/fresh_gain4_joint/results.jsonl; } > runs/fresh_gain4_with_joint.jsonl
#   overcooked-pz report runs/fresh_gain4_with_joint.jsonl --gain --ablation MonTA-check4+GA=MonTA-work-pick+GA \
#     --paired-over-layouts MonTA-check4+GA joint
# MonTA-check4: the third stop's MonTA-check3 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150) with check_state: snapshot (each forward game's partner a copy of a replica fed as the
# game goes, draw seeds fixed for the game: a flat check). Its strategy-only ablation is MonTA-work-pick.
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml, development data), then run once.
name: fresh_gain4
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check4+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot}
      - {name: greedy}
  - name: MonTA-work-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28407, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain5_low}
    - {seed: 28408, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain5_high}
seeds: {n: 5}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain4/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check4+GA: MonTA-work-pick+GA}
