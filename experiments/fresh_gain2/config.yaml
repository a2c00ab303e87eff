# Adaptation gain of learned MonTA with the mode check, greedy partner, on 12 kitchens generated
# when this config is loaded from generator seeds no one had used (28403: 8 cramped, fluency
# 0.23-0.40, 9x7; 28404: 4 open, 0.50-0.67, 8x6; the bands of experiments/fresh_gain, whose
# kitchens were evaluated before and are no longer fresh). The sweep refuses any kitchen that is a
# twin of a shipped one or of one the mode model learned from (monta/models/modes/provenance.json).
# Run once, after the design was frozen on the mode model's training and val kitchens. The first
# frozen design (commit efd20fa) ran once on seeds 28401/28402 (--kitchen-seeds 28401 28402); it
# showed a bug (a parked robot's forward game picked its park cell again), fixed in cc1925d, so
# those kitchens are no longer fresh either: docs/results/adaptation_gain.md reports both.
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain2/config.yaml
#   nice -n 10 overcooked-pz sweep experiments/fresh_gain2/joint.yaml    # the ceiling (see joint.yaml)
#   cat runs/fresh_gain2/results.jsonl runs/fresh_gain2_joint/results.jsonl > runs/fresh_gain2_with_joint.jsonl
#   overcooked-pz report runs/fresh_gain2_with_joint.jsonl --gain --ablation MonTA-check+GA=MonTA-modes-pick+GA \
#     --ablation MonTA-modes+GA=MonTA-modes-pick+GA --paired-over-layouts MonTA-check+GA joint
#
# MonTA-check+GA: the mode model's first-tick pick (work or park), then from tick 10 every 20 ticks
# the mode check (monta/mode_check.py): the partner's type inferred from its last 40 ticks among a
# library (greedy; humanlike paced, slow, fast), and the rest of the game played forward once
# working and once parking against it (2 partner draws, 1 for the deterministic greedy member);
# it switches when the other mode scores more, at most 3 times a game, 40 ticks apart.
# MonTA-modes+GA: the earlier mode switch (the model alone decides, from tick 40, once).
# MonTA-modes-pick+GA: the strategy-only ablation of both (the same first pick, mode_switch: false).
name: fresh_gain2
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-check+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                 switch_from: 10, max_switches: 3}
      - {name: greedy}
  - name: MonTA-modes+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}}
      - {name: greedy}
  - name: MonTA-modes-pick+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28403, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: gain3_low}
    - {seed: 28404, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: gain3_high}
seeds: {n: 5}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_gain2/results.jsonl
report:
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
    ablations: {MonTA-check+GA: MonTA-modes-pick+GA, MonTA-modes+GA: MonTA-modes-pick+GA}
