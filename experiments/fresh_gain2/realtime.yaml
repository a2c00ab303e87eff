# The mode check on the 12 fresh kitchens of config.yaml under the real-time clock (6.67 ticks a
# second; every module call's measured wall time costs ticks, the forward games included: the
# robot keeps playing its mode while they run, and a switch lands when they finish). The same
# teams and seeds as config.yaml, run once after it.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain2/realtime.yaml
#   overcooked-pz report runs/fresh_gain2_realtime/results.jsonl --gain --ablation MonTA-check+GA=MonTA-modes-pick+GA \
#     --ablation MonTA-modes+GA=MonTA-modes-pick+GA
name: fresh_gain2_realtime
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                 switch_from: 10, max_switches: 3}
      - {name: greedy}
  - name: MonTA-modes+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}}
      - {name: greedy}
  - name: MonTA-modes-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28403, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain3_low}
    - {seed: 28404, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain3_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain2_realtime/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check+GA: MonTA-modes-pick+GA, MonTA-modes+GA: MonTA-modes-pick+GA}
