# overcooked-pz evaluate-modules configs/modules_human_llm.yaml
# The SmolLM2-135M adapters (free text, constrained decoding, the latency prompts v3) on the moments
# of the 2019 human-human games (scenarios/human: 610 moments of 76 games, oracle-labelled; 18
# subtask and 174 path moments; rebuilt by 'overcooked-pz human-data frames'): the LoRA-tuned
# subtask adapter (configs/adapter_lora_subtask_free_v3_cpu.yaml, trained on frames of the shipped
# training kitchens only: none of these games' classic kitchens), the untuned model, the oracle and
# the trivial choosers. A 'human' set is reported in its own table; nothing trains on it.
# Latency is real work: no result cache; the prompt prefix KV cache is kept.
# The free-text chance level: python scripts/free_text_chance.py configs/modules_human_llm.yaml
# Expected wall time on 2 shared CPU cores: 10-20 minutes (about 230 model calls).
out: runs/modules_human_llm
held_out_layouts: [monta_18, monta_24]
sets:
  - {name: human, path: scenarios/human}   # kind: human (its manifest)
models:
  - name: smollm2-tuned-v3
    subtask_adapter:
      kind: llm
      protocol: free_text
      mode: score
      adapter: monta/models/subtask_adapter_v3
      backend: {threads: 1, use_cache: false}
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
  - {name: oracle, subtask_adapter: {kind: oracle}, path_adapter: {kind: oracle}}
  - {name: never, subtask_adapter: {kind: never}, path_adapter: {kind: never}}
  - {name: first-listed, subtask_adapter: {kind: first}, path_adapter: {kind: first}}
  - {name: random-listed, subtask_adapter: {kind: random, seed: 0}, path_adapter: {kind: random, seed: 0}}
  - {name: nearest-cell, path_adapter: {kind: nearest}}
