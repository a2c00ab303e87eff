# overcooked-pz evaluate-modules configs/modules_fresh_lora_fast.yaml
# The fast LoRA monitor (configs/monitor_lora_fast_cpu.yaml: SmolLM2-135M cut to its first 10
# decoder layers, prompt lora_monitor_v4; the kept adapter of the step with the best validation
# SR_m, validation kitchens only) on frames of kitchens nobody shipped: configs/modules_fresh.yaml's
# 12 kitchens generated when this config is loaded (seeds 31001/31002; a kitchen that twins one the
# adapter learned from or was validated on, its provenance.json, is refused) and the same 420
# oracle-labelled frames (seed 31000: 60 none, 180 subtask, 180 path), with the trivial monitors on
# the same frames. Latency: real calls on a cold situation (the planner's caches emptied), 1 thread,
# no result cache; the rules' prefix KV cache is kept (computed once).
# The adapter ships (monta/models/monitor_lora_fast_v4, step 100 of that run); to retrain it:
#   nohup nice -n 10 overcooked-pz train-monitor configs/monitor_lora_fast_cpu.yaml > runs/monitor_lora_fast_cpu.log 2>&1 &
# Expected wall time on 2 shared CPU cores: a few minutes.
out: runs/modules_fresh_lora_fast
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
  - {name: "lora-fast (10 layers, v4)", monitor: {kind: lora, adapter: monta/models/monitor_lora_fast_v4, threads: 1}}
  - {name: oracle, monitor: {kind: oracle}}
  - {name: never, monitor: {kind: never}}
  - {name: always-subtask, monitor: {kind: always, answer: subtask}}
  - {name: always-path, monitor: {kind: always, answer: path}}
  - {name: random, monitor: {kind: random, seed: 0}}
