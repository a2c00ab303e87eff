# Adaptation gain of learned MonTA (the mode switch) on the same 12 fresh kitchens as config.yaml,
# with the humanlike partner population (7 members, one of which, `switching`, turns from slow to
# fast and random among equal subtasks at tick 200). Each team expands into one team per member
# (TEAM@humanlike.MEMBER); the gain section pairs each member's MonTA with its ablation, and
# `overcooked-pz report --gain --pool-population` pools the members per kitchen (the interval is over
# kitchens). 2 seeds and no stay team (a working partner makes stay no better than park here) keep it
# to 672 episodes, about 27 minutes on a shared 2-core machine (nice -n 10, one worker).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain/population.yaml
#   overcooked-pz report runs/fresh_gain_population/results.jsonl --gain --pool-population \
#     --fluency-rule park+HL,GA+HL --ablation MonTA-modes+HL=MonTA-modes-pick+HL
name: fresh_gain_population
teams:
  - name: GA+HL
    partners: [{name: greedy}, {population: humanlike}]
  - name: park+HL
    partners: [{name: park}, {population: humanlike}]
  - name: MonTA-modes+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}}
      - {population: humanlike}
  - name: MonTA-modes-pick+HL
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {population: humanlike}
layouts:
  generate:
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 2}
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
      MonTA-modes+HL@humanlike.noisy: MonTA-modes-pick+HL@humanlike.noisy
      MonTA-modes+HL@humanlike.stubborn: MonTA-modes-pick+HL@humanlike.stubborn
      MonTA-modes+HL@humanlike.compliant: MonTA-modes-pick+HL@humanlike.compliant
      MonTA-modes+HL@humanlike.switching: MonTA-modes-pick+HL@humanlike.switching
