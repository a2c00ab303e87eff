# Seventh stop, the switching population, 4 members that change behaviour at tick 200, on the 12 fresh kitchens of config.yaml, paused, 2 seeds.
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/switching.yaml
#   overcooked-pz report runs/fresh_gain7_switching/results.jsonl --gain --pool-population \
#     --fluency-rule park+SW,GA+SW --ablation MonTA-check7+SW=MonTA-work-pick-i+SW
# MonTA-check7: the sixth stop's MonTA-check6 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot, park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20)
# + check_modes: [work, park, solo] (the check plays a third mode forward and may switch to it: the executor's greedy
# play planned as if the partner held and claimed nothing). Its strategy-only ablation is MonTA-work-pick-i (work all
# game with the same executor, still_partner_items: 20). GA-solo: solo all game (a script, a trivial team).
# Frozen on development data only (experiments/fresh_gain7/dev*.yaml: the mode model's val kitchens beside greedy, the
# humanlike and switching members; bc on the classic layouts), commit FREEZE_HASH, then run once.
name: fresh_gain7_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: GA-solo+SW
    partners: [{name: greedy, params: {solo: true}}, {population: switching}]
  - name: MonTA-check7+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20,
                 check_modes: [work, park, solo]}
      - {population: switching}
  - name: MonTA-work-pick-i+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {population: switching}
layouts:
  generate:
    - {seed: 28413, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh7_low}
    - {seed: 28414, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh7_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain7_switching/results.jsonl
