# NOT FRESH: the 12 kitchens of experiments/fresh_gain (generator seeds 28201/28202), evaluated
# before the mode check was built (its design was then frozen on the mode model's own training and
# val kitchens, never on these), with the mode check beside the teams measured there.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain2/old_kitchens.yaml
#   overcooked-pz report runs/fresh_gain2_old_kitchens/results.jsonl --gain --ablation MonTA-check+GA=MonTA-modes-pick+GA \
#     --ablation MonTA-modes+GA=MonTA-modes-pick+GA
name: fresh_gain2_old_kitchens
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                 switch_from: 10, max_switches: 3}
      - {name: greedy}
  - name: MonTA-modes+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}}
      - {name: greedy}
  - name: MonTA-modes-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 5}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain2_old_kitchens/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check+GA: MonTA-modes-pick+GA, MonTA-modes+GA: MonTA-modes-pick+GA}
