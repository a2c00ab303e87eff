# Adaptation gain of learned MonTA (the mode switch) on the same 12 fresh kitchens as config.yaml,
# with 4 members of the humanlike partner population: paced (its fitted pace), slow (half tempo),
# fast (double) and `switching`, which turns from slow to fast and random among equal subtasks at
# tick 200 (noisy, stubborn and compliant are left out for time: the mode switch sends no
# instructions, so the last two play as paced). Each team expands into one team per member
# (TEAM@humanlike.MEMBER); the gain section pairs each member's MonTA with its ablation, and
# `overcooked-pz report --gain --pool-population` pools the members per kitchen (the interval is over
# kitchens). 1 seed and no stay team (a working partner makes stay no better than park here) keep it
# to 192 episodes, about 20 minutes on a loaded 2-core machine (nice -n 10, one worker).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain/population.yaml
#   overcooked-pz report runs/fresh_gain_population/results.jsonl --gain --pool-population \
#     --fluency-rule park+HL,GA+HL --ablation MonTA-modes+HL=MonTA-modes-pick+HL
name: fresh_gain_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike, members: [paced, slow, fast, switching]}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike, members: [paced, slow, fast, switching]}]
  - name: MonTA-modes+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}}
      - {population: humanlike, members: [paced, slow, fast, switching]}
  - name: MonTA-modes-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {population: humanlike, members: [paced, slow, fast, switching]}
layouts:
  generate:
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 1}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain_population/results.jsonl
report:
  gain:
    fluency_rule: {below: park+HL@humanlike.paced, otherwise: GA+HL@humanlike.paced, threshold: 0.45}
    ablations:
      MonTA-modes+HL@humanlike.paced: MonTA-modes-pick+HL@humanlike.paced
      MonTA-modes+HL@humanlike.slow: MonTA-modes-pick+HL@humanlike.slow
      MonTA-modes+HL@humanlike.fast: MonTA-modes-pick+HL@humanlike.fast
      MonTA-modes+HL@humanlike.switching: MonTA-modes-pick+HL@humanlike.switching
