# overcooked-pz evaluate-modules configs/modules_fresh.yaml
# The monitors and the cheap deciders on kitchens nobody shipped: 12 kitchens generated when this
# config is loaded (generator seeds 31001 and 31002, the sweep's layouts.generate groups), each
# refused if it is a twin (up to mirroring) of a shipped kitchen or of a kitchen any model below
# learned from (its provenance.json), written to runs/modules_fresh/kitchens/; then 420
# oracle-labelled frames drawn on them (balanced by label type: 60 none, 180 subtask, 180 path).
# Every frame is on a generated kitchen, so every frame is held out. Monitor latencies are real
# calls on a cold situation (the planner's caches emptied), 1 thread.
# Rows: MonTA's default monitor (chosen on validation kitchens, docs/results/monitors.md), the
# oracle (upper bound) and the trivial monitors (never = always none, always subtask = a majority
# class, random). configs/modules_fresh_deciders.yaml scores the cheap deciders on the same frames.
# Expected wall time on 2 shared CPU cores: a few minutes.
# Other kitchens: overcooked-pz evaluate-modules configs/modules_fresh.yaml --kitchen-seeds 31101 31102
out: runs/modules_fresh
held_out_layouts: []
sets:
  - name: fresh
    generate:
      n: 420
      seed: 31000
      kitchens:
        - {seed: 31001, count: 8, fluency: "0:0.5", size: [9, 7], prefix: fresh_eval_a}
        - {seed: 31002, count: 4, fluency: "0:0.5", size: [8, 6], prefix: fresh_eval_b}
models:
  - {name: default (combined), monitor: {kind: combined, path: monta/monitors/shipped/default}}
  - {name: oracle, monitor: {kind: oracle}}
  - {name: never, monitor: {kind: never}}
  - {name: always-subtask, monitor: {kind: always, answer: subtask}}
  - {name: always-path, monitor: {kind: always, answer: path}}
  - {name: random, monitor: {kind: random, seed: 0}}
