# Third stop, greedy partner, the real-time clock (6.67 ticks a second; every module call's measured
# wall time costs ticks, the forward games included): the kitchens, teams and seeds of config.yaml.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/realtime.yaml
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain3/joint_realtime.yaml
#   { cat runs/fresh_gain3_realtime/results.jsonl; sed 's#runs/fresh_gain3_joint_realtime/kitchens/#runs/fresh_gain3_realtime/kitchens/#g' runs/fresh_gain3_joint_realtime/results.jsonl; } > runs/fresh_gain3_realtime_with_joint.jsonl
#   overcooked-pz report runs/fresh_gain3_realtime_with_joint.jsonl --gain --ablation MonTA-check3+GA=MonTA-work-pick+GA \
#     --ablation MonTA-check+GA=MonTA-modes-pick+GA --paired-over-layouts MonTA-check3+GA joint
# MonTA-check3: the second stop's MonTA-check with four parts changed, each a named param (docs/monta.md):
# first_pick: work (works until the partner has been seen: no partner assumed at tick 0), a `stay`
# member in the partner library (a partner that idles or stops), check_partner: posterior (forward
# games against every member the window cannot tell apart, weighted by its posterior), check_margin: 10
# (hysteresis: the other mode must win by more than 10 points) and check_horizon: 150 (a cheaper check).
# Its strategy-only ablation is MonTA-work-pick (first_pick: work, mode_switch: false: work all game).
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml), then run once.
name: fresh_gain3_realtime
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check3+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150}
      - {name: greedy}
  - name: MonTA-work-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {name: greedy}
  - name: MonTA-check+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3}
      - {name: greedy}
  - name: MonTA-modes-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28405, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain4_low}
    - {seed: 28406, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain4_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain3_realtime/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check3+GA: MonTA-work-pick+GA, MonTA-check+GA: MonTA-modes-pick+GA}
