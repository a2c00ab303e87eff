# The fresh kitchens of experiments/fresh_ceiling/config.yaml (generator seeds 28201 and 28202)
# with the partner population instead of the greedy partner: the humanlike members (the human-paced
# greedy fitted to the 2019 train games, slow, fast, noisy, stubborn, compliant, and one that turns
# from slow to fast at tick 200) and the switching members (baselines/switching.py: greedy work that
# stops at tick 200, idling that turns into greedy work at tick 200, a listener that stops
# following instructions, the humanlike switcher). The trivial teams (the fluency rule is read from
# them: park+GA below fluency 0.45, else GA+GA). Paused clock, 400 ticks, 5 seeds; 1,980 episodes,
# about 6 minutes on a shared 2-core machine (nice -n 10, one worker).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_population/config.yaml
#   python experiments/ceiling/table.py runs/fresh_population/results.jsonl
name: fresh_population
teams:
  - name: GA+GA
    partners: [{name: greedy}, {population: humanlike}]
  - name: stay+GA
    partners: [{name: stay}, {population: humanlike}]
  - name: park+GA
    partners: [{name: park}, {population: humanlike}]
  - name: GA+GA
    partners: [{name: greedy}, {population: switching}]
  - name: stay+GA
    partners: [{name: stay}, {population: switching}]
  - name: park+GA
    partners: [{name: park}, {population: switching}]
layouts:
  generate:
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 5}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_population/results.jsonl
