# overcooked-pz evaluate-modules configs/modules_fresh_llm_fast.yaml
# The tuned subtask adapters in their fast configurations (docs/adapter-latency.md, sections 7-8): the
# shipped v3 with prepack (no answer changes, so its row must equal the fp32 one) and with int8-mlp-in +
# prepack, and v4 (the shorter prompt; train it first:
#   nice -n 10 taskset -c 0 overcooked-pz train-monitor configs/adapter_lora_subtask_free_v4_cpu.yaml),
# on the frames of configs/modules_fresh_llm.yaml (the same 12 kitchens generated when the config is
# loaded, seeds 31001/31002, and the same 420 frames, seed 31000; a kitchen that twins one an adapter
# learned from is refused), so SR_sa compares with configs/modules_fresh_llm_tuned.yaml's rows (fp32, int8).
# Latency is real work: no result cache; the prompt prefix KV cache is kept. Each row was measured
# alone (the same config with the other rows left out; the frames are the same, drawn from the same seeds).
out: runs/modules_fresh_llm_fast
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
  - name: smollm2-tuned-v3-prepack
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: monta/models/subtask_adapter_v3
      backend: {threads: 1, use_cache: false, prepack: true}
  - name: smollm2-tuned-v4
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: runs/subtask_adapter_free_v4_cpu
      backend: {threads: 1, use_cache: false}
  - name: smollm2-tuned-v4-prepack
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: runs/subtask_adapter_free_v4_cpu
      backend: {threads: 1, use_cache: false, prepack: true}
  - name: smollm2-tuned-v3-int8-mlp-in-prepack
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: monta/models/subtask_adapter_v3
      backend: {threads: 1, use_cache: false, quantize: int8-mlp-in, prepack: true}
  - name: smollm2-tuned-v4-192-prepack
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: monta/models/subtask_adapter_v4
      backend: {threads: 1, use_cache: false, prepack: true}
