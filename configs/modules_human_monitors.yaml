# overcooked-pz evaluate-modules configs/modules_human_monitors.yaml
# The monitors alone on the moments of the 2019 human-human games (scenarios/human: 610 moments,
# labelled by the planning oracle; 418 none, 18 subtask, 174 path): MonTA's default monitor
# (chosen on validation kitchens, docs/results/monitors.md), the oracle, and the trivial monitors
# (never = always none, which is the majority class here; always subtask; random). Nothing trains
# on these games; the kitchens are the classic ones, which no learned monitor here trained on.
# configs/modules_human.yaml has the adapters' rows on the same moments.
# Expected wall time on 2 shared CPU cores: about a minute.
out: runs/modules_human_monitors
held_out_layouts: [monta_18, monta_24]
sets:
  - {name: human, path: scenarios/human}   # kind: human (its manifest)
models:
  - {name: default (combined), monitor: {kind: combined, path: monta/monitors/shipped/default}}
  - {name: oracle, monitor: {kind: oracle}}
  - {name: never, monitor: {kind: never}}
  - {name: always-subtask, monitor: {kind: always, answer: subtask}}
  - {name: always-path, monitor: {kind: always, answer: path}}
  - {name: random, monitor: {kind: random, seed: 0}}
