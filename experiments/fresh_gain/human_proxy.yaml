# Adaptation gain of learned MonTA (the mode switch) with the human proxies (behaviour-cloned from
# the 2019 test games, baselines/bc) on the five classic layouts, under the 2019 rules
# (old_dynamics: true, as the proxies were fitted). The mode model never learned from these
# kitchens (the sweep's held-out guard checks its provenance).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain/human_proxy.yaml
#   overcooked-pz report runs/fresh_gain_human_proxy/results.jsonl --gain
name: fresh_gain_human_proxy
teams:
  - name: GA+HP
    partners: [{name: greedy}, {name: human_proxy}]
  - name: stay+HP
    partners: [{name: stay}, {name: human_proxy}]
  - name: park+HP
    partners: [{name: park}, {name: human_proxy}]
  - name: MonTA-modes+HP
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}}
      - {name: human_proxy}
  - name: MonTA-modes-pick+HP
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: human_proxy}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 6}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain_human_proxy/results.jsonl
report:
  gain:
    fluency_rule: {below: park+HP, otherwise: GA+HP, threshold: 0.45}
    ablations: {MonTA-modes+HP: MonTA-modes-pick+HP}
