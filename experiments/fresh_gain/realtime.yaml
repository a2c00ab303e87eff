# The learned mode switch on the 12 fresh kitchens of config.yaml under the real-time clock
# (6.67 ticks a second, the measured latency of every module call costs ticks): the same teams,
# seeds and report as the paused config. About 7 minutes on a shared 2-core machine.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain/realtime.yaml
#   overcooked-pz report runs/fresh_gain_realtime/results.jsonl --gain --ablation MonTA-modes+GA=MonTA-modes-pick+GA
name: fresh_gain_realtime
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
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
    - {seed: 28201, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain_low}
    - {seed: 28202, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain_realtime/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-modes+GA: MonTA-modes-pick+GA}
