# Two greedy agents on every benchmark layout and the classic Overcooked-AI kitchens: do scores fall
# as teaming fluency falls? (The paper: yes, down to zero on the tightest kitchens.)
#
#   overcooked-pz sweep configs/ga_benchmark.yaml --workers 2
name: ga_benchmark
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
  fluency: "0.0:1.0"
seeds: {n: 3}
clocks:
  - {mode: paused}
horizon: 400
output: runs/ga_benchmark/results.jsonl
