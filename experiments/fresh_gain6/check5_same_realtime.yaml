# Sixth stop, after the freeze and the headline run: the fifth stop's frozen MonTA-check5 on the same 12 fresh kitchens
# and seeds as realtime.yaml
# (real time, partner {name: greedy}), so the two frozen designs compare on one set (nothing was tuned on it).
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain6/check5_same_realtime.yaml
#   { cat runs/fresh_gain6_realtime/results.jsonl; sed 's#runs/fresh_gain6_check5_same_realtime/kitchens/#runs/fresh_gain6_realtime/kitchens/#g' runs/fresh_gain6_check5_same_realtime/results.jsonl; } > runs/fresh_gain6_realtime_with_check5.jsonl
#   overcooked-pz report runs/fresh_gain6_realtime_with_check5.jsonl --paired-over-layouts MonTA-check6+GA MonTA-check5+GA
name: fresh_gain6_check5_same_realtime
teams:
  - name: MonTA-check5+GA
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down}
      - {name: greedy}
layouts:
  generate:
    - {seed: 28411, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh6_low}
    - {seed: 28412, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh6_high}
seeds: {n: 5}
clocks:
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/fresh_gain6_check5_same_realtime/results.jsonl
