# The switching partners as evaluation rows for the planners: on the fresh kitchens of
# experiments/fresh_ceiling/config.yaml (generator seeds 28201 and 28202), the joint planner's
# player, MonTA-plan-oracle and MonTA-oracle beside a partner that stops working at tick 200
# (greedy, then idle) and one that starts at tick 200 (idle, then greedy); the trivial teams with
# these partners are in experiments/fresh_population/config.yaml (same kitchens, same seeds).
# MonTA-oracle's partner model is the switching partner itself (it knows the partner's policy and
# its random draws), so its first-tick check plays every strategy against the switch. Paused clock,
# 400 ticks, 2 seeds (MonTA-oracle 15-30 s an episode on a shared 2-core machine, joint 5-15 s).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_population/switching.yaml
#   python experiments/ceiling/table.py runs/fresh_population/results.jsonl
name: fresh_population_switching
teams:
  - name: joint@switching.greedy_then_idle
    partners: [{name: joint}, {name: switching, params: {before: greedy, after: stay, at: 200}}]
  - name: MonTA-plan-oracle+GA@switching.greedy_then_idle
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: false}
      - {name: switching, params: {before: greedy, after: stay, at: 200}}
  - name: MonTA-oracle+GA@switching.greedy_then_idle
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: {horizon: 100, partner: {name: switching, params: {before: greedy, after: stay, at: 200}}},
           strategy_check: {partner_draws: known}}
      - {name: switching, params: {before: greedy, after: stay, at: 200}}
  - name: joint@switching.idle_then_greedy
    partners: [{name: joint}, {name: switching, params: {before: stay, after: greedy, at: 200}}]
  - name: MonTA-plan-oracle+GA@switching.idle_then_greedy
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: false}
      - {name: switching, params: {before: stay, after: greedy, at: 200}}
  - name: MonTA-oracle+GA@switching.idle_then_greedy
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: {horizon: 100, partner: {name: switching, params: {before: stay, after: greedy, at: 200}}},
           strategy_check: {partner_draws: known}}
      - {name: switching, params: {before: stay, after: greedy, at: 200}}
layouts:
  generate:
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_population/results.jsonl
