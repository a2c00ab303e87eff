# The model teams of the score-against-fluency plot (experiments/paper_fluency/config.yaml, same output):
# SAA (SmolLM2-135M picks each subtask) and learned MonTA (MiniLM monitor + SmolLM2 adapters), each
# with a greedy partner, on all 22 benchmark layouts, paused; MonTA+strategy is learned MonTA with
# the strategy model of experiments/paper_fluency_chooser_gen90/config.yaml (learned on generated kitchens
# only) predicting the whole-game strategy on the first tick.
#   overcooked-pz sweep experiments/paper_fluency_models/config.yaml --workers 2
# Held out: no benchmark layout can be in the monitor's training set when all 22 are evaluated, so
# its examples are generated on 12 other kitchens (none of the 22 benchmark or the 5 classic
# evaluation layouts); the sweep refuses to load otherwise.
# Size: 3 teams x 22 layouts x 1 seed = 66 episodes of 10-80 s each on 2 idle cores, about 20
# minutes with --workers 2 (plus about 5 minutes to build the monitor's examples on first use):
# 1 seed here against 10 for the cheap teams (raise seeds.n when there is time: rerunning adds
# only the new seeds).
name: paper_fluency_models
teams:
  - name: SAA+GA
    partners:
      - name: saa
        params: {backend: {kind: local, model: smollm2-135m, threads: 1}}
      - {name: greedy}
  - name: MonTA+GA
    partners:
      - name: monta
        params: &monta
          monitor:
            kind: embedding
            backend: {kind: embedding, model: all-minilm-l6-v2, threads: 1}
            path: runs/monitors/minilm_logistic_n2000_s0_offbench
            build:
              n: 2000
              seed: 0
              layouts: [corridor, bottleneck, small_corridor, cramped_corridor, centre_pots, large_room,
                        scenario2, soup_coordination, unident, pipeline, schelling, five_by_five]
            classifier: logistic
          subtask_adapter: {kind: llm, backend: {kind: local, model: smollm2-135m, threads: 1}}
          path_adapter: {kind: llm, backend: {kind: local, model: smollm2-135m, threads: 1}}
      - {name: greedy}
  - name: MonTA+strategy+GA
    partners:
      - name: monta
        params:
          <<: *monta
          strategy_model:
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
layouts: {fluency: "0.0:1.0"}
seeds: {n: 1}
clocks: [{mode: paused}]
horizon: 400
output: runs/paper_fluency/results.jsonl
