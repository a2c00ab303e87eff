# Fifth stop, greedy partner, the real-time clock (6.67 ticks a second; every module call's measured
# wall time costs ticks, the forward games included): the kitchens, teams and seeds of config.yaml.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/realtime.yaml
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/joint_realtime.yaml
#   { cat runs/fresh_gain5_realtime/results.jsonl; sed 's#runs/fresh_gain5_joint_realtime/kitchens/#runs/fresh_gain5_realtime/kitchens/#g' runs/fresh_gain5_joint_realtime/results.jsonl; } > runs/fresh_gain5_realtime_with_joint.jsonl
#   overcooked-pz report runs/fresh_gain5_realtime_with_joint.jsonl --gain --ablation MonTA-check5+GA=MonTA-work-pick+GA \
#     --paired-over-layouts MonTA-check5+GA joint
# MonTA-check5: the fourth stop's MonTA-check4 (first_pick: work, stay member, check_partner: posterior,
# check_margin: 10, check_horizon: 150, check_state: snapshot) + park_hands: set_down: a park (live, after a switch,
# and in the check's forward games) first sets down what the robot holds on a free counter, since the greedy rules
# count an item another player holds as on its way (parking with the pot's last onion froze a greedy partner).
# Its strategy-only ablation is MonTA-work-pick (work all game).
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml, development data) and dev-only generated kitchens (dev_deadlock.yaml, seeds 28611/28612), then run once.
name: fresh_gain5_realtime
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check5+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down}
      - {name: greedy}
  - name: MonTA-work-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28409, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh5_low}
    - {seed: 28410, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh5_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain5_realtime/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check5+GA: MonTA-work-pick+GA}
