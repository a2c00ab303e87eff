# The ceiling on fresh kitchens (experiments/ceiling/kitchens: 6 of fluency 0.23-0.40, 9x7, from
#   overcooked-pz layouts generate --fluency 0.23:0.40 --size 9x7 --n 6 --seed 2811 --prefix ceiling_low
# and 2 of 0.50-0.67, 8x6, from
#   overcooked-pz layouts generate --fluency 0.50:0.67 --size 8x6 --n 2 --seed 2812 --prefix ceiling_high
# none a twin of a shipped or generated kitchen): MonTA-oracle (decide: simulate, strategy: simulate,
# whose strategy check also plays MonTA-plan-oracle's and the joint planner's moves for its seat, and
# knows the partner's random draws: strategy_check: {partner_draws: known})
# against every trivial team, MonTA-plan-oracle and the joint planner; greedy partner, paused,
# 400 ticks, 2 seeds. The fluency rule is park+GA below fluency 0.45, else GA+GA.
#   nice -n 10 overcooked-pz sweep experiments/ceiling/config.yaml
name: ceiling
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: joint
    partners: [{name: joint}, {name: joint}]
  - name: MonTA-plan-oracle+GA
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: false}
      - {name: greedy}
  - name: MonTA-oracle+GA
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: {horizon: 100, partner: greedy}, strategy_check: {partner_draws: known}}
      - {name: greedy}
layouts:
  - experiments/ceiling/kitchens/ceiling_high_001.yaml
  - experiments/ceiling/kitchens/ceiling_high_002.yaml
  - experiments/ceiling/kitchens/ceiling_low_001.yaml
  - experiments/ceiling/kitchens/ceiling_low_002.yaml
  - experiments/ceiling/kitchens/ceiling_low_003.yaml
  - experiments/ceiling/kitchens/ceiling_low_004.yaml
  - experiments/ceiling/kitchens/ceiling_low_005.yaml
  - experiments/ceiling/kitchens/ceiling_low_006.yaml
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/ceiling/results.jsonl
report: {ceiling: joint}
