# The paper's overall result on held-out kitchens: every learned module is built on layouts
# disjoint from the evaluated ones (monta_07, monta_19, monta_27), and the sweep refuses to load
# otherwise (overcooked_pz/harness/heldout.py). Ten seeds, paused and real time (each decision
# lands after the wall time it really took: measured latencies).
#
#   overcooked-pz sweep experiments/paper_overall_heldout/config.yaml --workers 2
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
# The trivial teams stay+GA (the robot stands aside all game), park+GA and park+IG (it walks out of
# the partner's work routes and stands there all game) and GA+stay (the partner does: what asking
# the instructable partner to wait amounts to) show what never adapting can reach.
# MonTA-chooser: the MiniLM monitor with the learned chooser in place of the SmolLM2 adapters
# (monta/training/chooser.py; trained on first use, about 9 minutes, or beforehand with
#   overcooked-pz train-chooser --out runs/choosers/heldout_7_19_27
# ); MonTA-chooser-gen: the same, its chooser also trained on the 30 generated kitchens of
# configs/generated_kitchens (a second measurement, made after the first); chooser-no-monitor and
# chooser-gen-no-monitor: the choosers with no monitor (an ablation); MonTA-chooser-gen90: the MiniLM
# monitor with the chooser of experiments/paper_fluency_chooser_gen90/config.yaml, learned only on the 90
# generated kitchens (no benchmark kitchen at all; about 25 minutes to train on first use).
# MonTA+strategy: learned MonTA (the MiniLM monitor and the SmolLM2 adapters) with that chooser's
# strategy model alone predicting the whole-game strategy on the first tick (strategy_model:
# adaptive play stays the adapters').
# Size: 24 teams x 3 layouts x 10 seeds x 2 clocks = 1440 episodes, 540 of them with models (5-80 s
# each on 2 idle CPU cores, about 100 minutes with --workers 2, plus about 45 minutes to train the three
# choosers); the greedy, trivial and chooser-only teams take 0.1-1 s an episode, the oracle teams 2-7 s.
# experiments/paper_overall_heldout_n3/config.yaml is the first three seeds of its GA+GA, MonTA-oracle, MonTA
# and SAA teams (same output and episode keys: running it first, then this file, runs nothing twice).
name: paper_overall_heldout
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: GA+stay
    partners: [{name: greedy}, {name: stay}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: park+IG
    partners: [{name: park}, {name: instructable}]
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
  - name: chooser-gen-no-monitor+GA
    partners:
      - name: monta
        params: &chooser_gen_only
          monitor: never
          chooser: &chooser_gen
            kind: learned
            path: runs/choosers/heldout_7_19_27_gen
            build:
              layouts: [monta_01, monta_02, monta_05, monta_06, monta_08, monta_10, monta_11, monta_14,
                        monta_15, monta_16, monta_17, monta_18, monta_20, monta_21, monta_22, monta_23,
                        monta_24, monta_25, monta_26, cramped_room, asymmetric_advantages, coordination_ring,
                        forced_coordination, counter_circuit_o_1order, configs/generated_kitchens/gen7x5_001.yaml,
                        configs/generated_kitchens/gen7x5_002.yaml, configs/generated_kitchens/gen7x5_003.yaml,
                        configs/generated_kitchens/gen7x5_004.yaml, configs/generated_kitchens/gen7x5_005.yaml,
                        configs/generated_kitchens/gen7x5_006.yaml, configs/generated_kitchens/gen7x5_007.yaml,
                        configs/generated_kitchens/gen7x5_008.yaml, configs/generated_kitchens/gen7x5_009.yaml,
                        configs/generated_kitchens/gen7x5_010.yaml, configs/generated_kitchens/gen7x5_011.yaml,
                        configs/generated_kitchens/gen7x5_012.yaml, configs/generated_kitchens/gen7x5_013.yaml,
                        configs/generated_kitchens/gen7x5_014.yaml, configs/generated_kitchens/gen7x5_015.yaml,
                        configs/generated_kitchens/gen8x6_001.yaml, configs/generated_kitchens/gen8x6_002.yaml,
                        configs/generated_kitchens/gen8x6_003.yaml, configs/generated_kitchens/gen8x6_004.yaml,
                        configs/generated_kitchens/gen8x6_005.yaml, configs/generated_kitchens/gen8x6_006.yaml,
                        configs/generated_kitchens/gen8x6_007.yaml, configs/generated_kitchens/gen8x6_008.yaml,
                        configs/generated_kitchens/gen8x6_009.yaml, configs/generated_kitchens/gen8x6_010.yaml,
                        configs/generated_kitchens/gen8x6_011.yaml, configs/generated_kitchens/gen8x6_012.yaml,
                        configs/generated_kitchens/gen8x6_013.yaml, configs/generated_kitchens/gen8x6_014.yaml,
                        configs/generated_kitchens/gen8x6_015.yaml]
              exclude: [monta_07, monta_19, monta_27]
      - {name: greedy}
  - name: chooser-gen-no-monitor+IG
    partners:
      - {name: monta, params: *chooser_gen_only}
      - {name: instructable}
  - name: MonTA-chooser-gen+GA
    partners:
      - name: monta
        params: &monta_chooser_gen
          monitor: *minilm
          chooser: *chooser_gen
      - {name: greedy}
  - name: MonTA-chooser-gen+IG
    partners:
      - {name: monta, params: *monta_chooser_gen}
      - {name: instructable}
  - name: MonTA-chooser-gen90+GA
    partners:
      - name: monta
        params: &monta_chooser_gen90
          monitor: *minilm
          chooser: &chooser_gen90
            kind: learned
            path: runs/choosers/gen90
            build:
              layouts: [configs/generated_kitchens]
              exclude: [monta_01, monta_02, monta_05, monta_06, monta_07, monta_08, monta_10, monta_11, monta_14,
                monta_15, monta_16, monta_17, monta_18, monta_19, monta_20, monta_21, monta_22, monta_23, monta_24,
                monta_25, monta_26, monta_27, cramped_room, asymmetric_advantages, coordination_ring,
                forced_coordination, counter_circuit_o_1order]
              val: [configs/generated_kitchens/gen7x5_003.yaml, configs/generated_kitchens/gen7x5_009.yaml,
                configs/generated_kitchens/gen8x6_004.yaml, configs/generated_kitchens/gen8x6_011.yaml,
                configs/generated_kitchens/gen8x6_015.yaml, configs/generated_kitchens/gen9x5_003.yaml,
                configs/generated_kitchens/gen9x7_004.yaml, configs/generated_kitchens/gen6x6_005.yaml,
                configs/generated_kitchens/gen7x7_006.yaml]
      - {name: greedy}
  - name: MonTA-chooser-gen90+IG
    partners:
      - {name: monta, params: *monta_chooser_gen90}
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
  - name: MonTA+strategy+GA
    partners:
      - name: monta
        params: &monta_strategy
          monitor: *minilm
          subtask_adapter: {kind: llm, backend: {kind: local, model: smollm2-135m, threads: 1}}
          path_adapter: {kind: llm, backend: {kind: local, model: smollm2-135m, threads: 1}}
          strategy_model: *chooser_gen90
      - {name: greedy}
  - name: MonTA+strategy+IG
    partners:
      - {name: monta, params: *monta_strategy}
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
