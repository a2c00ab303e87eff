# overcooked-pz evaluate-modules configs/modules_fresh_more.yaml
# configs/modules_fresh.yaml on more kitchens nobody shipped, for a tighter interval on the default
# monitor's SR_m: 24 kitchens generated when this config is loaded from NEW generator seeds 35101
# and 35102 (sizes and fluency as modules_fresh.yaml; none used by any other config or by any
# learned module), each refused if it twins a shipped kitchen or one a model below learned from;
# 1,680 oracle-labelled frames on them (seed 35100; balanced by label type: 240 none, 720 subtask,
# 720 path). Nothing is tuned on these frames. Monitor latencies: real calls on a cold situation,
# 1 thread. Expected time: a few CPU-minutes.
out: runs/modules_fresh_more
held_out_layouts: []
sets:
  - name: fresh_more
    generate:
      n: 1680
      seed: 35100
      kitchens:
        - {seed: 35101, count: 16, fluency: "0:0.5", size: [9, 7], prefix: fresh_more_a}
        - {seed: 35102, count: 8, fluency: "0:0.5", size: [8, 6], prefix: fresh_more_b}
models:
  - {name: default (combined), monitor: {kind: combined, path: monta/monitors/shipped/default}}
  - {name: oracle, monitor: {kind: oracle}}
  - {name: never, monitor: {kind: never}}
  - {name: always-subtask, monitor: {kind: always, answer: subtask}}
  - {name: always-path, monitor: {kind: always, answer: path}}
  - {name: random, monitor: {kind: random, seed: 0}}
