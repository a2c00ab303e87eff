# In the game: MonTA with the LoRA-tuned free-text adapters against MonTA with the untuned ones
# and with the oracle adapters, all with the same (oracle) monitor and the instruction-following
# greedy partner, so only the adapters differ; on the HELD-OUT kitchens (monta_18/24, never
# trained on), in real time (each adapter decision lands after the wall time it really took).
#   overcooked-pz train-monitor configs/adapter_lora_subtask_free_cpu.yaml   # the two adapters first
#   overcooked-pz train-monitor configs/adapter_lora_path_free_cpu.yaml
#   overcooked-pz sweep experiments/paper_overall_tuned/config.yaml --workers 1
# Sized small for 2 shared CPU cores: 3 teams x 2 layouts x 2 seeds, horizon 200 (the two LLM
# teams load SmolLM2 once per worker, ~1-3 s per adapter call on a loaded machine).
name: paper_overall_tuned
teams:
  - name: MonTA-tuned+IG
    partners:
      - name: monta
        params:
          monitor: oracle
          allow_oracle: true
          subtask_adapter: {kind: llm, protocol: free_text, mode: score, adapter: runs/subtask_adapter_free_cpu, backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}}
          path_adapter: {kind: llm, protocol: free_text, mode: score, adapter: runs/path_adapter_free_cpu, backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}}
      - {name: instructable}
  - name: MonTA-untuned+IG
    partners:
      - name: monta
        params:
          monitor: oracle
          allow_oracle: true
          subtask_adapter: {kind: llm, protocol: free_text, mode: score, backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}}
          path_adapter: {kind: llm, protocol: free_text, mode: score, backend: {kind: local, model: smollm2-135m, threads: 1, use_cache: false}}
      - {name: instructable}
  - name: MonTA-oracle-adapters+IG
    partners:
      - name: monta
        params: {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true}
      - {name: instructable}
layouts: [monta_18, monta_24]
seeds: {n: 2}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 200
output: runs/paper_overall_tuned/results.jsonl
