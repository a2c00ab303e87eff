# overcooked-pz evaluate-modules configs/modules_fresh_llm.yaml
# The untuned SmolLM2-135M adapters (free text, constrained decoding, the latency prompts v3) beside
# the oracle and the trivial choosers, on the frames of configs/modules_fresh.yaml: 12 kitchens
# generated when this config is loaded (generator seeds 31001 and 31002, refused if they twin a
# shipped kitchen or one a model here learned from), 420 oracle-labelled frames (seed 31000: 60
# none, 180 subtask, 180 path). Every frame is on a generated kitchen, so every frame is held out.
# The subtask rows answer the 180 subtask frames, the path rows the 180 path frames (closed loop).
# Latency is real work: no result cache (use_cache: false); the prompt prefix KV cache is kept.
# The tuned adapters on the same frames: configs/modules_fresh_llm_tuned.yaml. The free-text chance
# level: python scripts/free_text_chance.py configs/modules_fresh_llm.yaml
# Expected wall time on 2 shared CPU cores: 25-40 minutes (about 1,000 model calls).
out: runs/modules_fresh_llm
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
  - name: smollm2-untuned-v3
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      prompt: free_subtask_adapter_v3
      backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}
    path_adapter:
      kind: llm
      protocol: free_text
      mode: score
      prompt: free_path_adapter_v3
      backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}
  - name: smollm2-untuned-v3-int8
    path_adapter:
      kind: llm
      protocol: free_text
      mode: score
      prompt: free_path_adapter_v3
      backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false, quantize: int8}
  - {name: oracle, subtask_adapter: {kind: oracle}, path_adapter: {kind: oracle}}
  - {name: never, subtask_adapter: {kind: never}, path_adapter: {kind: never}}
  - {name: first-listed, subtask_adapter: {kind: first}, path_adapter: {kind: first}}
  - {name: random-listed, subtask_adapter: {kind: random, seed: 0}, path_adapter: {kind: random, seed: 0}}
  - {name: nearest-cell, path_adapter: {kind: nearest}}
