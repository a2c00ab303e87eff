# The ceiling on fresh kitchens: 12 kitchens generated when this config is loaded, from generator
# seeds no module of the project was built from and the ceiling was never tuned on (28201: 8 of
# fluency 0.23-0.40, 9x7; 28202: 4 of 0.50-0.67, 8x6; the same kitchens as
# experiments/fresh_gain/config.yaml), each refused if it is a twin of a shipped kitchen.
# MonTA-oracle+GA (decide: simulate, strategy: simulate; its first-tick check plays every trivial
# strategy, MonTA-plan-oracle's moves and the joint planner's moves for its seat, knowing the
# partner's random draws) against every trivial team, the fluency rule (park+GA below fluency
# 0.45, else GA+GA), MonTA-plan-oracle and the joint planner's team. Greedy partner, paused clock,
# 400 ticks, 5 seeds. Cost on the shared 2-core machine (nice -n 10, one worker): the trivial
# teams 0.1 s an episode, MonTA-plan-oracle 1-3 s, joint 5-15 s, MonTA-oracle 15-30 s.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_ceiling/config.yaml
#   python experiments/ceiling/table.py runs/fresh_ceiling/results.jsonl
name: fresh_ceiling
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-plan-oracle+GA
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: false}
      - {name: greedy}
  - name: joint
    partners: [{name: joint}, {name: joint}]
  - name: MonTA-oracle+GA
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: {horizon: 100, partner: greedy}, strategy_check: {partner_draws: known}}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 5}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_ceiling/results.jsonl
report:
  ceiling: joint
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
