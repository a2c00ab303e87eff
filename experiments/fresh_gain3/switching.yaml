# Third stop, the `switching` population (greedy_then_idle, idle_then_greedy, listening_then_stubborn,
# slow_then_fast: partners that change at tick 200) on the 12 fresh kitchens of config.yaml, paused.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/switching.yaml
#   overcooked-pz report runs/fresh_gain3_switching/results.jsonl --gain --pool-population \
#     --fluency-rule park+SW,GA+SW --ablation MonTA-check3+SW=MonTA-work-pick+SW
# MonTA-check3: the second stop's MonTA-check with four parts changed, each a named param (docs/monta.md):
# first_pick: work (works until the partner has been seen: no partner assumed at tick 0), a `stay`
# member in the partner library (a partner that idles or stops), check_partner: posterior (forward
# games against every member the window cannot tell apart, weighted by its posterior), check_margin: 10
# (hysteresis: the other mode must win by more than 10 points) and check_horizon: 150 (a cheaper check).
# Its strategy-only ablation is MonTA-work-pick (first_pick: work, mode_switch: false: work all game).
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml), then run once.
name: fresh_gain3_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: MonTA-check3+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150}
      - {population: switching}
  - name: MonTA-work-pick+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: switching}
layouts:
  generate:
    - {seed: 28405, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain4_low}
    - {seed: 28406, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain4_high}
seeds: {n: 1}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain3_switching/results.jsonl
