# overcooked-pz evaluate-modules configs/modules_human.yaml
# The modules on the moments of the 2019 human-human games (scenarios/human: blocked moves and
# stalls, each person's goal the subtask they completed next, labelled by the planning oracle;
# rebuilt by 'overcooked-pz human-data frames'). A 'human' set is reported in its own table,
# never pooled with the synthetic or live frames; nothing trains on it. The oracle must score
# 100%; never-adapt and the trivial choosers are the baselines every model must beat.
out: runs/modules_human
held_out_layouts: [monta_18, monta_24]
sets:
  - {name: human, path: scenarios/human}   # kind: human (its manifest)
models:
  - {name: oracle, monitor: {kind: oracle}, subtask_adapter: {kind: oracle}, path_adapter: {kind: oracle}}
  - {name: never, monitor: {kind: never}, subtask_adapter: {kind: never}, path_adapter: {kind: never}}
  - {name: default monitor, monitor: {kind: combined, path: monta/monitors/shipped/default}}
  - {name: first-listed, subtask_adapter: {kind: first}, path_adapter: {kind: first}}
  - {name: random-listed, subtask_adapter: {kind: random, seed: 0}, path_adapter: {kind: random, seed: 0}}
  - {name: nearest-cell, subtask_adapter: {kind: nearest}, path_adapter: {kind: nearest}}
  - {name: always-self, subtask_adapter: {kind: self}, path_adapter: {kind: self}}
  - {name: always-other, subtask_adapter: {kind: other}, path_adapter: {kind: other}}
