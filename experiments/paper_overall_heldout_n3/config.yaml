# The first three seeds of experiments/paper_overall_heldout/config.yaml (same teams, output and episode
# keys), for a run that must fit in about half an hour with --workers 2; see that file.
name: paper_overall_heldout_n3
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: MonTA-oracle+GA
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: {horizon: 100, partner: greedy}}
      - {name: greedy}
  - name: MonTA-oracle+IG
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: {horizon: 100, partner: instructable}}
      - {name: instructable}
  - name: MonTA+GA
    partners:
      - name: monta
        params: &monta
          monitor:
            kind: embedding
            backend: {kind: embedding, model: all-minilm-l6-v2, threads: 1}
            path: runs/monitors/minilm_logistic_n2000_s0_heldout_live
            build: {n: 2000, seed: 0, exclude_layouts: [monta_07, monta_19, monta_27], live: scenarios/live}
            classifier: logistic
          subtask_adapter: {kind: llm, backend: {kind: local, model: smollm2-135m, threads: 1}}
          path_adapter: {kind: llm, backend: {kind: local, model: smollm2-135m, threads: 1}}
      - {name: greedy}
  - name: MonTA+IG
    partners:
      - {name: monta, params: *monta}
      - {name: instructable}
  - name: SAA+GA
    partners:
      - name: saa
        params: {backend: {kind: local, model: smollm2-135m, threads: 1}}
      - {name: greedy}
layouts: [monta_07, monta_19, monta_27]
seeds: {n: 3}
clocks:
  - {mode: paused}
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/paper_overall_heldout/results.jsonl
