# overcooked-pz evaluate-modules configs/modules_oracle.yaml
# The planning-tool oracle (must score 100%), the never-adapt baseline and the trivial choosers
# every model must beat (first / last / random listed candidate, the candidate nearest its agent,
# always the robot, always the human), on the curated sets and a generated set on the seed-0
# test layouts. The headline table holds the frames on held_out_layouts only; curated frames on
# training layouts are reported apart. A model's module is {kind: ..., ...keyword arguments}.
# Expected wall time on 2 CPU cores: about 1 minute.
out: runs/modules_oracle
held_out_layouts: [monta_18, monta_24]
margin: 0        # a plan succeeds only at the oracle's best estimated cost
step_slack: 2    # closed-loop steps beyond the oracle's own makespan
sets:
  - {name: path_adaptation, path: scenarios/path_adaptation}
  - {name: subtask_adaptation, path: scenarios/subtask_adaptation}
  - {name: generated_test, generate: {n: 140, seed: 0, layouts: [monta_18, monta_24]}}
  - {name: live_test, path: scenarios/live/test}   # harvested from games: reported apart (kind: live)
models:
  - {name: oracle, monitor: {kind: oracle}, subtask_adapter: {kind: oracle}, path_adapter: {kind: oracle}}
  - {name: never, monitor: {kind: never}, subtask_adapter: {kind: never}, path_adapter: {kind: never}}
  - {name: first-listed, subtask_adapter: {kind: first}, path_adapter: {kind: first}}
  - {name: last-listed, subtask_adapter: {kind: last}, path_adapter: {kind: last}}
  - {name: random-listed, subtask_adapter: {kind: random, seed: 0}, path_adapter: {kind: random, seed: 0}}
  - {name: nearest-cell, subtask_adapter: {kind: nearest}, path_adapter: {kind: nearest}}
  - {name: always-self, subtask_adapter: {kind: self}, path_adapter: {kind: self}}
  - {name: always-other, subtask_adapter: {kind: other}, path_adapter: {kind: other}}
