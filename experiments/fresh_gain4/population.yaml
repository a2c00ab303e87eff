# Fourth stop, the humanlike population, all 7 members (paced, slow, fast, noisy, stubborn, compliant, switching), on the 12 fresh kitchens of config.yaml, paused, 1 seed.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain4/population.yaml
#   overcooked-pz report runs/fresh_gain4_population/results.jsonl --gain --pool-population \
#     --fluency-rule park+HL,GA+HL --ablation MonTA-check4+HL=MonTA-work-pick+HL
# MonTA-check4: the third stop's MonTA-check3 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150) with check_state: snapshot (each forward game's partner a copy of a replica fed as the
# game goes, draw seeds fixed for the game: a flat check). Its strategy-only ablation is MonTA-work-pick.
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml, development data), then run once.
name: fresh_gain4_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike}]
  - name: MonTA-check4+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot}
      - {population: humanlike}
  - name: MonTA-work-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: humanlike}
layouts:
  generate:
    - {seed: 28407, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain5_low}
    - {seed: 28408, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain5_high}
seeds: {n: 1}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain4_population/results.jsonl
