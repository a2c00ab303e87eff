# Adaptation gain of learned MonTA (the mode switch) on fresh kitchens, greedy partner.
# 12 kitchens generated when this config is loaded from generator seeds no module was built from
# (8 cramped, fluency 0.23-0.40, 9x7; 4 open, 0.50-0.67, 8x6); the sweep refuses any that is a twin
# of a shipped kitchen or of a kitchen the mode model learned from (monta/models/modes/provenance.json,
# its training kitchens are monta/models/modes/kitchens/, seeds 28901-28903).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain/config.yaml
#   overcooked-pz report runs/fresh_gain/results.jsonl --gain
#
# MonTA-modes+GA: the first-tick pick (work or park) from the mode model, then every 20 ticks the
# monitor reads the partner's last 40 ticks and the mode model predicts what the other mode would
# win for the rest of the game; it switches when that passes the gate learned on val kitchens.
# MonTA-modes-pick+GA: its strategy-only ablation (the same first-tick pick, mode_switch: false).
# Paused clock, 400 ticks, 5 seeds: 300 episodes, about 7 minutes on a shared 2-core machine. A
# real-time clock ({mode: realtime, tick_hz: 6.67, latency: measured}) was not run: the monitor and
# the mode model take about 0.2 ms a call, well inside a tick.
name: fresh_gain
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
  - {mode: paused}
horizon: 400
output: runs/fresh_gain/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-modes+GA: MonTA-modes-pick+GA}
