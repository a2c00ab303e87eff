# The learned chooser trained only on 30 generated kitchens (configs/generated_kitchens, written by
#   overcooked-pz layouts generate --fluency 0:0.5 --size 7x5 --n 15 --seed 0 --prefix gen7x5 --out configs/generated_kitchens
#   overcooked-pz layouts generate --fluency 0:0.5 --size 8x6 --n 15 --seed 1 --prefix gen8x6 --out configs/generated_kitchens
# ), so every benchmark and classic kitchen is held out (train-chooser refuses a generated kitchen
# that is one of them, mirrored or not). Same output as experiments/paper_fluency/config.yaml.
#   overcooked-pz sweep experiments/paper_fluency_chooser_gen/config.yaml
# The chooser is trained on first use (about 9 minutes on one core), then 220 episodes of about 1 s.
name: paper_fluency_chooser_gen
teams:
  - name: chooser-gen30+GA
    partners:
      - name: monta
        params:
          monitor: never
          chooser:
            kind: learned
            path: runs/choosers/gen30
            build:
              layouts: [configs/generated_kitchens/gen7x5_001.yaml, configs/generated_kitchens/gen7x5_002.yaml,
                        configs/generated_kitchens/gen7x5_003.yaml, configs/generated_kitchens/gen7x5_004.yaml,
                        configs/generated_kitchens/gen7x5_005.yaml, configs/generated_kitchens/gen7x5_006.yaml,
                        configs/generated_kitchens/gen7x5_007.yaml, configs/generated_kitchens/gen7x5_008.yaml,
                        configs/generated_kitchens/gen7x5_009.yaml, configs/generated_kitchens/gen7x5_010.yaml,
                        configs/generated_kitchens/gen7x5_011.yaml, configs/generated_kitchens/gen7x5_012.yaml,
                        configs/generated_kitchens/gen7x5_013.yaml, configs/generated_kitchens/gen7x5_014.yaml,
                        configs/generated_kitchens/gen7x5_015.yaml, configs/generated_kitchens/gen8x6_001.yaml,
                        configs/generated_kitchens/gen8x6_002.yaml, configs/generated_kitchens/gen8x6_003.yaml,
                        configs/generated_kitchens/gen8x6_004.yaml, configs/generated_kitchens/gen8x6_005.yaml,
                        configs/generated_kitchens/gen8x6_006.yaml, configs/generated_kitchens/gen8x6_007.yaml,
                        configs/generated_kitchens/gen8x6_008.yaml, configs/generated_kitchens/gen8x6_009.yaml,
                        configs/generated_kitchens/gen8x6_010.yaml, configs/generated_kitchens/gen8x6_011.yaml,
                        configs/generated_kitchens/gen8x6_012.yaml, configs/generated_kitchens/gen8x6_013.yaml,
                        configs/generated_kitchens/gen8x6_014.yaml, configs/generated_kitchens/gen8x6_015.yaml]
              exclude: [monta_01, monta_02, monta_05, monta_06, monta_07, monta_08, monta_10, monta_11,
                        monta_14, monta_15, monta_16, monta_17, monta_18, monta_19, monta_20, monta_21,
                        monta_22, monta_23, monta_24, monta_25, monta_26, monta_27, cramped_room,
                        asymmetric_advantages, coordination_ring, forced_coordination,
                        counter_circuit_o_1order]
              val: [configs/generated_kitchens/gen7x5_003.yaml, configs/generated_kitchens/gen7x5_009.yaml,
                        configs/generated_kitchens/gen8x6_004.yaml, configs/generated_kitchens/gen8x6_011.yaml,
                        configs/generated_kitchens/gen8x6_015.yaml]
      - {name: greedy}
layouts: {fluency: "0.0:1.0"}
seeds: {n: 10}
clocks: [{mode: paused}]
horizon: 400
output: runs/paper_fluency/results.jsonl
