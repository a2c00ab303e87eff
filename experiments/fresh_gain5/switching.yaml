# Fifth stop, the switching population, 4 members that change behaviour at tick 200, on the 12 fresh kitchens of config.yaml, paused, 2 seeds.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/switching.yaml
#   overcooked-pz report runs/fresh_gain5_switching/results.jsonl --gain --pool-population \
#     --fluency-rule park+SW,GA+SW --ablation MonTA-check5+SW=MonTA-work-pick+SW
# MonTA-check5: the fourth stop's MonTA-check4 (first_pick: work, stay member, check_partner: posterior,
# check_margin: 10, check_horizon: 150, check_state: snapshot) + park_hands: set_down: a park (live, after a switch,
# and in the check's forward games) first sets down what the robot holds on a free counter, since the greedy rules
# count an item another player holds as on its way (parking with the pot's last onion froze a greedy partner).
# Its strategy-only ablation is MonTA-work-pick (work all game).
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml, development data) and dev-only generated kitchens (dev_deadlock.yaml, seeds 28611/28612), then run once.
name: fresh_gain5_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: MonTA-check5+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down}
      - {population: switching}
  - name: MonTA-work-pick+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {population: switching}
layouts:
  generate:
    - {seed: 28409, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh5_low}
    - {seed: 28410, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh5_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain5_switching/results.jsonl
