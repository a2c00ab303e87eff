# The paper's speed-accuracy trade-off, measured: MonTA with each monitor kind, the same oracle
# adapters (so only the monitor differs), an instruction-following greedy partner, on the two
# held-out kitchens (no monitor trained or calibrated on them), in real time (every monitor call
# costs the game ticks it really took at the paper's 6.67 Hz).
#
#   overcooked-pz sweep configs/monitor_tradeoff.yaml --workers 1
#   python scripts/bench_monitor.py                       # SR_m and Hz per kind (runs/bench_monitor.json)
#   python scripts/monitor_tradeoff.py                    # joins both: table + runs/monitor_tradeoff.png
#
# The feature and embedding-head monitors train on first use (saved under runs/monitors/); the
# LoRA team needs runs/monitor_lora_cpu (overcooked-pz train-monitor configs/monitor_lora_cpu.yaml).
# Use --workers 1 for latencies that are the monitor's own, not a neighbour's.
name: monitor_tradeoff
teams:
  - name: oracle
    partners:
      - {name: monta, params: {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true}}
      - {name: instructable}
  - name: features
    partners:
      - name: monta
        params:
          monitor: {kind: monta.monitors.feature_monitor:FeatureMonitor, path: runs/monitors/features_n1400_s0.json, build: {n: 1400, val: 300, seed: 0}}
          subtask_adapter: oracle
          path_adapter: oracle
          allow_oracle: true
      - {name: instructable}
  - name: features-no-flags
    partners:
      - name: monta
        params:
          monitor: {kind: monta.monitors.feature_monitor:FeatureMonitor, path: runs/monitors/features_noflags_n1400_s0.json, build: {n: 1400, val: 300, seed: 0}, exclude: [conflict, collision]}
          subtask_adapter: oracle
          path_adapter: oracle
          allow_oracle: true
      - {name: instructable}
  - name: never
    partners:
      - {name: monta, params: {monitor: never, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true}}
      - {name: instructable}
  - name: minilm-nearest
    partners:
      - name: monta
        params:
          monitor: {kind: embedding, backend: {kind: embedding, model: all-minilm-l6-v2, threads: 1, use_cache: false}, path: runs/monitors/minilm_n420_s0, build: {n: 420, seed: 0}}
          subtask_adapter: oracle
          path_adapter: oracle
          allow_oracle: true
      - {name: instructable}
  - name: minilm-head
    partners:
      - name: monta
        params:
          monitor: {kind: monta.monitors.embedding_head:EmbeddingHeadMonitor, backend: {kind: embedding, model: all-minilm-l6-v2, threads: 1, use_cache: false}, path: runs/monitors/minilm_head_n1400_s0.json, build: {n: 1400, val: 300, seed: 0}}
          subtask_adapter: oracle
          path_adapter: oracle
          allow_oracle: true
      - {name: instructable}
  - name: smollm2-lora
    partners:
      - name: monta
        params:
          monitor: {kind: lora, adapter: runs/monitor_lora_cpu, threads: 1}
          subtask_adapter: oracle
          path_adapter: oracle
          allow_oracle: true
      - {name: instructable}
layouts: [monta_18, monta_24]
seeds: {n: 3}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/monitor_tradeoff/results.jsonl
