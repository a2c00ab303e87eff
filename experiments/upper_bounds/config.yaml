# The upper bound, checked: MonTA with the planning-tool oracle modules (MonTA-oracle, deciding by
# counterfactual simulation: overcooked_pz/adaptation/labels/counterfactual.py, after a strategy check
# that plays whole games forward: monta/strategy/simulate.py) against every trivial team with the
# same partner, and the centralized joint planner (policy `joint` in both seats) as each layout's
# ceiling, on the 22 benchmark kitchens and the 5 classic ones, 10 seeds, paused.
#
#   overcooked-pz sweep experiments/upper_bounds/config.yaml --workers 2
#   overcooked-pz report runs/upper_bounds/results.jsonl --ceiling joint
#
# The bound holds on a layout when MonTA-oracle+GA >= max(GA+GA, stay+GA, park+GA) and
# MonTA-oracle+IG >= max(GA+GA, stay+GA, park+GA, GA+stay), each within 5% or 10 points (park: the
# robot walks out of the partner's work routes and stands there all game). MonTA-oracle's simulation horizon is
# 100 ticks, re-decided every 16 ticks when there is trouble; its partner model is the partner it
# plays with (greedy ignores instructions, instructable follows them). Wall time on 2 idle cores
# with --workers 2: trivial teams about 0.1 s an episode, MonTA-oracle 3-10 s (the strategy check
# plays 3 seeds of each strategy), joint 3-10 s; the 2700 episodes take about 35 minutes. Check the
# bound per layout with
#   overcooked-pz report runs/upper_bounds/results.jsonl --upper-bounds
name: upper_bounds
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: GA+stay
    partners: [{name: greedy}, {name: stay}]
  - name: GA+IG
    partners: [{name: greedy}, {name: instructable}]
  - name: stay+IG
    partners: [{name: stay}, {name: instructable}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: park+IG
    partners: [{name: park}, {name: instructable}]
  - name: MonTA-oracle+GA
    partners:
      - name: monta
        params:
          monitor: oracle
          subtask_adapter: oracle
          path_adapter: oracle
          allow_oracle: true
          decide_every: 16
          counterfactual: {horizon: 100, partner: greedy}
      - {name: greedy}
  - name: MonTA-oracle+IG
    partners:
      - name: monta
        params:
          monitor: oracle
          subtask_adapter: oracle
          path_adapter: oracle
          allow_oracle: true
          decide_every: 16
          counterfactual: {horizon: 100, partner: instructable}
      - {name: instructable}
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
  fluency: "0.0:1.0"
seeds: {n: 10}
clocks:
  - {mode: paused}
horizon: 400
output: runs/upper_bounds/results.jsonl
report: {ceiling: joint}
