# The learned chooser trained only on the 90 generated kitchens of configs/generated_kitchens: the
# 30 of experiments/paper_fluency_chooser_gen/config.yaml and 60 more written by
#   overcooked-pz layouts generate --fluency 0:0.5 --size 9x5 --n 15 --seed 2 --prefix gen9x5 --out configs/generated_kitchens
#   overcooked-pz layouts generate --fluency 0:0.5 --size 9x7 --n 15 --seed 3 --prefix gen9x7 --out configs/generated_kitchens
#   overcooked-pz layouts generate --fluency 0:0.5 --size 6x6 --n 15 --seed 4 --prefix gen6x6 --out configs/generated_kitchens
#   overcooked-pz layouts generate --fluency 0:0.5 --size 7x7 --n 15 --seed 5 --prefix gen7x7 --out configs/generated_kitchens
# so every benchmark and classic kitchen is held out. Same output as experiments/paper_fluency/config.yaml.
#   overcooked-pz sweep experiments/paper_fluency_chooser_gen90/config.yaml
# The chooser is trained on first use (about 20 minutes on one core), then 220 episodes of about 1 s.
name: paper_fluency_chooser_gen90
teams:
- name: chooser-gen90+GA
  partners:
  - name: monta
    params:
      monitor: never
      chooser:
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
  - name: greedy
layouts:
  fluency: 0.0:1.0
seeds:
  n: 10
clocks:
- mode: paused
horizon: 400
output: runs/paper_fluency/results.jsonl
