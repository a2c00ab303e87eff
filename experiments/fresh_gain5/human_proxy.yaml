# Fifth stop, the human proxies (behaviour-cloned from the 2019 *test* games) on the five classic
# layouts, the 2019 rules, paused, 6 seeds (as fresh_gain3/human_proxy.yaml: the layouts are the paper's,
# not fresh). The check's library holds bc (learned from the *train* games) there; no member is the proxy;
# the design was chosen beside bc, never the proxies (dev_bc.yaml).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain5/human_proxy.yaml
#   overcooked-pz report runs/fresh_gain5_human_proxy/results.jsonl --gain --fluency-rule park+HP,GA+HP \
#     --ablation MonTA-check5+HP=MonTA-work-pick+HP --paired-over-layouts MonTA-check5+HP joint+HP
# MonTA-check5: the fourth stop's MonTA-check4 (first_pick: work, stay member, check_partner: posterior,
# check_margin: 10, check_horizon: 150, check_state: snapshot) + park_hands: set_down: a park (live, after a switch,
# and in the check's forward games) first sets down what the robot holds on a free counter, since the greedy rules
# count an item another player holds as on its way (parking with the pot's last onion froze a greedy partner).
# Its strategy-only ablation is MonTA-work-pick (work all game).
# Frozen on the mode model's val kitchens and the bc stand-in (dev*.yaml, development data) and dev-only generated kitchens (dev_deadlock.yaml, seeds 28611/28612), then run once.
name: fresh_gain5_human_proxy
teams:
  - name: GA+HP
    partners: [{name: greedy}, {name: human_proxy}]
  - name: stay+HP
    partners: [{name: stay}, {name: human_proxy}]
  - name: park+HP
    partners: [{name: park}, {name: human_proxy}]
  - name: joint+HP
    partners: [{name: joint}, {name: human_proxy}]
  - name: MonTA-check5+HP
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down}
      - {name: human_proxy}
  - name: MonTA-work-pick+HP
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work}
      - {name: human_proxy}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 6}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain5_human_proxy/results.jsonl
report:
  gain:
    fluency_rule: {below: park+HP, otherwise: GA+HP, threshold: 0.45}
    ablations: {MonTA-check5+HP: MonTA-work-pick+HP}
