# overcooked-pz evaluate-modules configs/modules_free_tuned.yaml
# The LoRA-tuned SmolLM2-135M adapters (configs/adapter_lora_{subtask,path}_free_cpu.yaml, trained
# on other kitchens) against the untuned base, both in the free-text protocol with constrained
# decoding (no list: every well-formed answer scored, monta/prompts/free_text.py), the oracle and the
# trivial choosers, on the held-out kitchens only (monta_18/24: the curated frames there and a
# generated set, the test split the training run held out). Latency is real work: no result
# cache (use_cache: false); only the fixed instructions' KV cache is reused between calls.
# The chance of a uniformly random well-formed free-text answer: scripts/free_text_chance.py.
out: runs/modules_free_tuned
held_out_layouts: [monta_18, monta_24]
sets:
  - {name: path_adaptation, path: scenarios/path_adaptation, layouts: [monta_18, monta_24]}
  - {name: subtask_adaptation, path: scenarios/subtask_adaptation, layouts: [monta_18, monta_24]}
  - {name: generated_test, generate: {n: 140, seed: 0, layouts: [monta_18, monta_24]}}
models:
  - name: smollm2-free-tuned
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: runs/subtask_adapter_free_cpu
      backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}
    path_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: runs/path_adapter_free_cpu
      backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}
  - name: smollm2-free-untuned
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}
    path_adapter:
      kind: llm
      protocol: free_text
      mode: score
      backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}
  - {name: oracle, subtask_adapter: {kind: oracle}, path_adapter: {kind: oracle}}
  - {name: first-listed, subtask_adapter: {kind: first}, path_adapter: {kind: first}}
  - {name: random-listed, subtask_adapter: {kind: random, seed: 0}, path_adapter: {kind: random, seed: 0}}
