# Seventh stop, greedy partner, the real-time clock (6.67 ticks a second; every module call's measured
# wall time costs ticks, the forward games included): the kitchens, teams and seeds of config.yaml.
#
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/realtime.yaml
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/joint_realtime.yaml
#   { cat runs/fresh_gain7_realtime/results.jsonl; sed 's#runs/fresh_gain7_joint_realtime/kitchens/#runs/fresh_gain7_realtime/kitchens/#g' runs/fresh_gain7_joint_realtime/results.jsonl; } > runs/fresh_gain7_realtime_with_joint.jsonl
#   overcooked-pz report runs/fresh_gain7_realtime_with_joint.jsonl --gain --ablation MonTA-check7+GA=MonTA-work-pick-i+GA \
#     --paired-over-layouts MonTA-check7+GA joint
# MonTA-check7: the sixth stop's MonTA-check6 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot, park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20)
# + check_modes: [work, park, solo] (the check plays a third mode forward and may switch to it: the executor's greedy
# play planned as if the partner held and claimed nothing). Its strategy-only ablation is MonTA-work-pick-i (work all
# game with the same executor, still_partner_items: 20). GA-solo: solo all game (a script, a trivial team).
# Frozen on development data only (experiments/fresh_gain7/dev*.yaml: the mode model's val kitchens beside greedy, the
# humanlike and switching members; bc on the classic layouts), commit FREEZE_HASH, then run once.
name: fresh_gain7_realtime
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: GA-solo+GA
    partners: [{name: greedy, params: {solo: true}}, {name: greedy}]
  - name: MonTA-check7+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20,
                 check_modes: [work, park, solo]}
      - {name: greedy}
  - name: MonTA-work-pick-i+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28413, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh7_low}
    - {seed: 28414, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh7_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain7_realtime/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check7+GA: MonTA-work-pick-i+GA}
