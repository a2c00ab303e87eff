# The mode check with 4 members of the humanlike partner population on the 12 fresh kitchens of
# config.yaml: paced (its fitted pace), slow (half tempo), fast (double) and switching (slow until
# tick 200, then fast and random among equal subtasks). The check's library holds paced, slow and
# fast (the members' families, not their seeds; no switching member: the last 40 ticks are read),
# so this measures inference within a known family; the human proxies (human_proxy.yaml) are the
# partner the library does not hold. 1 seed: 12 kitchens x 4 members = 48 pairs.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain2/population.yaml
#   overcooked-pz report runs/fresh_gain2_population/results.jsonl --gain --pool-population \
#     --fluency-rule park+HL,GA+HL --ablation MonTA-check+HL=MonTA-modes-pick+HL
name: fresh_gain2_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike, members: [paced, slow, fast, switching]}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike, members: [paced, slow, fast, switching]}]
  - name: MonTA-check+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                 switch_from: 10, max_switches: 3}
      - {population: humanlike, members: [paced, slow, fast, switching]}
  - name: MonTA-modes-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {population: humanlike, members: [paced, slow, fast, switching]}
layouts:
  generate:
    - {seed: 28403, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain3_low}
    - {seed: 28404, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain3_high}
seeds: {n: 1}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain2_population/results.jsonl
report:
  gain:
    fluency_rule: {below: park+HL@humanlike.paced, otherwise: GA+HL@humanlike.paced, threshold: 0.45}
    ablations:
      MonTA-check+HL@humanlike.paced: MonTA-modes-pick+HL@humanlike.paced
      MonTA-check+HL@humanlike.slow: MonTA-modes-pick+HL@humanlike.slow
      MonTA-check+HL@humanlike.fast: MonTA-modes-pick+HL@humanlike.fast
      MonTA-check+HL@humanlike.switching: MonTA-modes-pick+HL@humanlike.switching
