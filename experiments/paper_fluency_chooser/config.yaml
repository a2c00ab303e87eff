# The learned chooser across all 22 benchmark layouts (the score-against-fluency plot of
# experiments/paper_fluency/config.yaml, same output), held out: the chooser and its strategy model learn from
# 32 kitchens outside the benchmark and the classic five (none of them the same kitchen as an
# evaluated one, mirrored or not: train-chooser refuses that), so no evaluated layout was seen.
#   overcooked-pz sweep experiments/paper_fluency_chooser/config.yaml --workers 2
# The chooser is trained on first use (about 15 minutes on one core: run the sweep once with
# --workers 1 --limit 1 before a parallel sweep, or train-chooser with the same lists). Teams: the chooser with no monitor (its decisions
# every 16 ticks when there is trouble) and with a greedy partner.
# Size: 22 layouts x 10 seeds = 220 episodes of about 1 s each.
name: paper_fluency_chooser
teams:
  - name: chooser-no-monitor+GA
    partners:
      - name: monta
        params:
          monitor: never
          chooser:
            kind: learned
            path: runs/choosers/offbench
            build:
              layouts: [asymmetric_advantages_tomato, bottleneck, centre_objects, centre_pots, corridor,
                        counter_circuit, cramped_corridor, cramped_room_o_3orders, cramped_room_tomato,
                        five_by_five, forced_coordination_tomato, inverse_marshmallow_experiment, large_room,
                        long_cook_time, m_shaped_s, marshmallow_experiment, marshmallow_experiment_coordination,
                        pipeline, scenario2, scenario2_s, scenario3, scenario4, schelling, schelling_s, simple_o,
                        simple_tomato, small_corridor, soup_coordination, tutorial_0, tutorial_1, unident,
                        you_shall_not_pass]
              exclude: [monta_01, monta_02, monta_05, monta_06, monta_07, monta_08, monta_10, monta_11, monta_14,
                        monta_15, monta_16, monta_17, monta_18, monta_19, monta_20, monta_21, monta_22, monta_23,
                        monta_24, monta_25, monta_26, monta_27, cramped_room, asymmetric_advantages,
                        coordination_ring, forced_coordination, counter_circuit_o_1order]
              val: [cramped_corridor, small_corridor, tutorial_0, scenario4, corridor, five_by_five]
      - {name: greedy}
layouts: {fluency: "0.0:1.0"}
seeds: {n: 10}
clocks: [{mode: paused}]
horizon: 400
output: runs/paper_fluency/results.jsonl
