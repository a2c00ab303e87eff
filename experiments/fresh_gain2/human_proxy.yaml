# The mode check with the human proxies (behaviour-cloned from the 2019 *test* games, baselines/bc)
# on the five classic layouts, the 2019 rules (old_dynamics: true). The check's library holds the
# greedy script, the humanlike members and, on these layouts, the bc model learned from the *train*
# games (never the proxies' games). The layouts are the paper's, not fresh; the mode model never
# learned from them (the held-out guard checks its provenance). joint+HP: the joint planner in the
# robot's seat beside the same proxy. 6 seeds: 5 layouts x 6 seeds = 30 pairs.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain2/human_proxy.yaml
#   overcooked-pz report runs/fresh_gain2_human_proxy/results.jsonl --gain --fluency-rule park+HP,GA+HP \
#     --ablation MonTA-check+HP=MonTA-modes-pick+HP --paired-over-layouts MonTA-check+HP GA+HP \
#     --paired-over-layouts MonTA-check+HP joint+HP
name: fresh_gain2_human_proxy
teams:
  - name: GA+HP
    partners: [{name: greedy}, {name: human_proxy}]
  - name: stay+HP
    partners: [{name: stay}, {name: human_proxy}]
  - name: park+HP
    partners: [{name: park}, {name: human_proxy}]
  - name: joint+HP
    partners: [{name: joint}, {name: human_proxy}]
  - name: MonTA-check+HP
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                 switch_from: 10, max_switches: 3}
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
output: runs/fresh_gain2_human_proxy/results.jsonl
report:
  gain:
    fluency_rule: {below: park+HP, otherwise: GA+HP, threshold: 0.45}
    ablations: {MonTA-check+HP: MonTA-modes-pick+HP}
