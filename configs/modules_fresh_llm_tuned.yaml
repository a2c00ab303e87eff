# overcooked-pz evaluate-modules configs/modules_fresh_llm_tuned.yaml
# The LoRA-tuned SmolLM2-135M subtask adapter (configs/adapter_lora_subtask_free_v3_cpu.yaml: prompt
# free_subtask_adapter_v3, trained on frames of the shipped training kitchens only), fp32 and int8, on the
# frames of configs/modules_fresh_llm.yaml (the same 12 kitchens generated when the
# config is loaded, seeds 31001/31002, and the same 420 frames, seed 31000; a generated kitchen that
# twins one the adapter learned from is refused). That config has the untuned and trivial rows.
# Latency is real work: no result cache; the prompt prefix KV cache is kept.
#   nice -n 10 overcooked-pz train-monitor configs/adapter_lora_subtask_free_v3_cpu.yaml   # first
# Expected wall time on 2 shared CPU cores: 20-30 minutes (360 model calls).
out: runs/modules_fresh_llm_tuned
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
  - name: smollm2-tuned-v3
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: monta/models/subtask_adapter_v3
      backend: {threads: 1, use_cache: false}
  - name: smollm2-tuned-v3-int8
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: monta/models/subtask_adapter_v3
      backend: {threads: 1, use_cache: false, quantize: int8}
