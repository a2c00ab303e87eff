# Third stop, the humanlike population, all 7 members (paced, slow, fast, noisy, stubborn, compliant,
# switching), on the 12 fresh kitchens of config.yaml, paused. The check's library holds greedy, paced,
# slow, fast and stay (members' families, not their seeds; noisy, stubborn, compliant and switching are
# not in it).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/population.yaml
#   overcooked-pz report runs/fresh_gain3_population/results.jsonl --gain --pool-population \
#     --fluency-rule park+HL,GA+HL --ablation MonTA-check3+HL=MonTA-work-pick+HL
# MonTA-check3: the second stop's MonTA-check with four parts changed, each a named param (docs/monta.md):
# first_pick: work (works until the partner has been seen: no partner assumed at tick 0), a `stay`
# member in the partner library (a partner that idles or stops), check_partner: posterior (forward
# games against every member the window cannot tell apart, weighted by its posterior), check_margin: 10
# (hysteresis: the other mode must win by more than 10 points) and check_horizon: 150 (a cheaper check).
# Its strategy-only ablation is MonTA-work-pick (first_pick: work, mode_switch: false: work all game).
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml), then run once.
name: fresh_gain3_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike}]
  - name: MonTA-check3+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150}
      - {population: humanlike}
  - name: MonTA-work-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: humanlike}
layouts:
  generate:
    - {seed: 28405, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain4_low}
    - {seed: 28406, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain4_high}
seeds: {n: 1}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain3_population/results.jsonl
