# Sixth stop, REPLICATION (run after the sixth stop's headline, lead): the frozen MonTA-check6 (97cd095) unchanged, on 12 more
# kitchens from generator seeds 28415/28416, used nowhere before; nothing was tuned on them. The rest is fresh_gain6's config.
# Sixth stop, the switching population, 4 members that change behaviour at tick 200, on the 12 fresh kitchens of config.yaml, paused, 2 seeds.
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6_rep/switching.yaml
#   overcooked-pz report runs/fresh_gain6_rep_switching/results.jsonl --gain --pool-population \
#     --fluency-rule park+SW,GA+SW --ablation MonTA-check6+SW=MonTA-work-pick-i+SW
# MonTA-check6: the fifth stop's MonTA-check5 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot, park_hands: set_down) + check_greedy_draws: 3 (three forward games per mode
# against the greedy member: its unstuck rule draws random moves the robot cannot know) + still_partner_items: 20 (once the
# partner has stood still 20 ticks, the robot's greedy play, live and in the forward games, plans as if its hands were
# empty: the greedy rules count a held item as on its way). Its strategy-only ablation is MonTA-work-pick-i (work all
# game with the same executor, still_partner_items: 20).
# Frozen on development data only (experiments/fresh_gain6_rep/dev*.yaml: the mode model's val kitchens, dev-only generated
# kitchens from seeds 28613/28614, bc on the classic layouts, the humanlike and switching members on the val kitchens), then run once.
name: fresh_gain6_rep_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: MonTA-check6+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20}
      - {population: switching}
  - name: MonTA-work-pick-i+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {population: switching}
layouts:
  generate:
    - {seed: 28415, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh6r_low}
    - {seed: 28416, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh6r_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain6_rep_switching/results.jsonl
