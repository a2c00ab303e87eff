# overcooked-pz evaluate-modules configs/modules_fresh_deciders.yaml
# The cheap deciders on the frames of configs/modules_fresh.yaml (the same 12 kitchens generated
# when the config is loaded, generator seeds 31001 and 31002, and the same 420 oracle-labelled
# frames): SR_sa and SR_pa (closed loop) of the oracle (upper bound), never adapt, the first listed
# option and a random listed option. No language model runs.
# Expected wall time on 2 shared CPU cores: several minutes (the path choosers' closed loops).
out: runs/modules_fresh_deciders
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
  - {name: oracle, subtask_adapter: {kind: oracle}, path_adapter: {kind: oracle}}
  - {name: never, subtask_adapter: {kind: never}, path_adapter: {kind: never}}
  - {name: first-listed, subtask_adapter: {kind: first}, path_adapter: {kind: first}}
  - {name: random-listed, subtask_adapter: {kind: random, seed: 0}, path_adapter: {kind: random, seed: 0}}
