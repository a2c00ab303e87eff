# overcooked-pz evaluate-modules configs/modules_oracle.yaml
# The planning-tool oracles (must score 100%) and the never-adapt baseline (fails every conflict)
# on the curated sets and a small generated set on the seed-0 test layouts (never seen in training).
# A model's module is {kind: oracle | never | package.module:factory, ...keyword arguments}.
out: runs/modules_oracle
sets:
  - {name: path_adaptation, path: scenarios/path_adaptation}
  - {name: subtask_adaptation, path: scenarios/subtask_adaptation}
  - {name: generated_test, generate: {n: 70, seed: 0, layouts: [monta_18, monta_24]}}
models:
  - {name: oracle, monitor: {kind: oracle}, subtask_adapter: {kind: oracle}, path_adapter: {kind: oracle}}
  - {name: never, monitor: {kind: never}}
