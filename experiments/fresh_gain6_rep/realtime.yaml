# Sixth stop, REPLICATION (run after the sixth stop's headline, lead): the frozen MonTA-check6 (97cd095) unchanged, on 12 more
# kitchens from generator seeds 28415/28416, used nowhere before; nothing was tuned on them. The rest is fresh_gain6's config.
# Sixth stop, greedy partner, the real-time clock (6.67 ticks a second; every module call's measured
# wall time costs ticks, the forward games included): the kitchens, teams and seeds of config.yaml.
#
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6_rep/realtime.yaml
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6_rep/joint_realtime.yaml
#   { cat runs/fresh_gain6_rep_realtime/results.jsonl; sed 's#runs/fresh_gain6_rep_joint_realtime/kitchens/#runs/fresh_gain6_rep_realtime/kitchens/#g' runs/fresh_gain6_rep_joint_realtime/results.jsonl; } > runs/fresh_gain6_rep_realtime_with_joint.jsonl
#   overcooked-pz report runs/fresh_gain6_rep_realtime_with_joint.jsonl --gain --ablation MonTA-check6+GA=MonTA-work-pick-i+GA \
#     --paired-over-layouts MonTA-check6+GA joint
# MonTA-check6: the fifth stop's MonTA-check5 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot, park_hands: set_down) + check_greedy_draws: 3 (three forward games per mode
# against the greedy member: its unstuck rule draws random moves the robot cannot know) + still_partner_items: 20 (once the
# partner has stood still 20 ticks, the robot's greedy play, live and in the forward games, plans as if its hands were
# empty: the greedy rules count a held item as on its way). Its strategy-only ablation is MonTA-work-pick-i (work all
# game with the same executor, still_partner_items: 20).
# Frozen on development data only (experiments/fresh_gain6_rep/dev*.yaml: the mode model's val kitchens, dev-only generated
# kitchens from seeds 28613/28614, bc on the classic layouts, the humanlike and switching members on the val kitchens), then run once.
name: fresh_gain6_rep_realtime
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check6+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20}
      - {name: greedy}
  - name: MonTA-work-pick-i+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28415, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh6r_low}
    - {seed: 28416, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh6r_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain6_rep_realtime/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check6+GA: MonTA-work-pick-i+GA}
