# The cheap teams of experiments/fresh_ceiling/config.yaml under a real-time clock (6.67 ticks a
# second, each module's measured wall time costs ticks): the trivial teams (they never think, so
# their games equal the paused ones, a check of the clock) and MonTA-plan-oracle. Same 12 fresh
# kitchens (generator seeds 28201 and 28202), greedy partner, 400 ticks, 5 seeds. MonTA-oracle is
# left out: its first-tick check takes seconds of wall time, so under a real-time clock it lands
# dozens of ticks late and is no longer the game it played forward (it is the paused ceiling).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_ceiling/realtime.yaml
#   python experiments/ceiling/table.py runs/fresh_ceiling/results.jsonl
name: fresh_ceiling_realtime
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
layouts:
  generate:
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_ceiling/results.jsonl
