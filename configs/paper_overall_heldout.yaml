# The paper's overall result on held-out kitchens: every learned module is built on layouts
# disjoint from the evaluated ones (monta_07, monta_19, monta_27), and the sweep refuses to load
# otherwise (overcooked_pz/harness/heldout.py). Ten seeds, paused and real time (each decision
# lands after the wall time it really took: measured latencies).
#
#   overcooked-pz sweep configs/paper_overall_heldout.yaml --workers 2
#   overcooked-pz report runs/paper_overall_heldout/results.jsonl --baseline GA+GA
#
# Agents (player 0) with a greedy partner (GA) or the instruction-following greedy partner (IG):
# GA, SAA (SmolLM2-135M picks each next subtask), learned MonTA (MiniLM embedding monitor with the
# logistic classifier, every tick, its examples generated on the low-fluency benchmark layouts
# minus the evaluated ones, plus the train split of the harvested live frames scenarios/live,
# whose evaluated kitchens are pinned to test; SmolLM2-135M subtask and path adapters, prompted, so they learn
# nothing from any layout), MonTA-oracle (planning-tool oracle modules deciding by counterfactual
# simulation after a whole-game strategy check: the upper bound) and MonTA-plan-oracle (the same
# oracle modules in the architecture the learned ones fill: the monitor's verdict, then the
# planner's proposal, then hand-offs; no simulation), which splits the gap between learned MonTA
# and the upper bound into what the modules lose and what the architecture loses.
# Teams are listed fastest first, so an interrupted run (rerun the command to resume) has every
# cheap team complete. The monitor's examples (n=2000, seed 0, about 5 minutes on 2 cores) are
# built on first use and saved under runs/monitors/; build them once before a parallel sweep:
#   python -c "from monta.monitors.embedding import EmbeddingMonitor as M; M({'kind': 'embedding', 'model': 'all-minilm-l6-v2', 'threads': 1}, path='runs/monitors/minilm_logistic_n2000_s0_heldout_live', build={'n': 2000, 'seed': 0, 'exclude_layouts': ['monta_07', 'monta_19', 'monta_27'], 'live': 'scenarios/live'}, classifier='logistic')"
# The trivial teams stay+GA (the robot stands aside all game) and GA+stay (the partner does: what
# asking the instructable partner to wait amounts to) show what never adapting can reach.
# Size: 10 teams x 3 layouts x 10 seeds x 2 clocks = 600 episodes, 180 of them with models (20-80 s
# each on 2 idle CPU cores, about 50 minutes with --workers 2); the greedy and trivial teams take
# 0.1 s an episode, the oracle teams 2-7 s. configs/paper_overall_heldout_n3.yaml is the first
# three seeds of its GA+GA, MonTA-oracle, MonTA and SAA teams (same output and episode keys:
# running it first, then this file, runs nothing twice).
name: paper_overall_heldout
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: GA+stay
    partners: [{name: greedy}, {name: stay}]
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
  - name: MonTA-plan-oracle+GA
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: false}
      - {name: greedy}
  - name: MonTA-plan-oracle+IG
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           counterfactual: false}
      - {name: instructable}
  - name: chooser-no-monitor+GA
    partners:
      - name: monta
        params: &chooser_only
          monitor: never
          chooser: &chooser
            kind: learned
            path: runs/choosers/heldout_7_19_27
            build: {exclude: [monta_07, monta_19, monta_27]}
      - {name: greedy}
  - name: chooser-no-monitor+IG
    partners:
      - {name: monta, params: *chooser_only}
      - {name: instructable}
  - name: MonTA-chooser+GA
    partners:
      - name: monta
        params: &monta_chooser
          monitor: &minilm
            kind: embedding
            backend: {kind: embedding, model: all-minilm-l6-v2, threads: 1}
            path: runs/monitors/minilm_logistic_n2000_s0_heldout_live
            build: {n: 2000, seed: 0, exclude_layouts: [monta_07, monta_19, monta_27], live: scenarios/live}
            classifier: logistic
          chooser: *chooser
      - {name: greedy}
  - name: MonTA-chooser+IG
    partners:
      - {name: monta, params: *monta_chooser}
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
seeds: {n: 10}
clocks:
  - {mode: paused}
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/paper_overall_heldout/results.jsonl
