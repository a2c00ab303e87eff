# DEVELOPMENT ONLY (ninth stop): what the mode check's latency costs MonTA-check7 in real time, on the 12 dev-only
# kitchens of generator seeds 28613/28614 (never an evaluation kitchen), greedy partner, 5 seeds. Four clocks: paused;
# real time with every module's latency measured (the headline's clock); and real time with the mode check's latency
# fixed at 0.1 s (its verdict lands 1 tick after it was asked) or 0.4 s (3 ticks), the other modules measured. The
# check's work is the same in all four; only when its verdict lands differs.
#   overcooked-pz sweep experiments/fresh_gain9/dev_latency.yaml --workers 2
#   overcooked-pz report runs/fresh_gain9_dev_latency/results.jsonl
name: fresh_gain9_dev_latency
teams:
- name: MonTA-check7+GA
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      switch_check: simulate
      switch_from: 10
      max_switches: 3
      first_pick: work
      partner_library:
      - greedy
      - paced
      - slow
      - fast
      - bc
      - stay
      check_partner: posterior
      check_margin: 10
      check_horizon: 150
      check_state: snapshot
      park_hands: set_down
      check_greedy_draws: 3
      still_partner_items: 20
      check_modes:
      - work
      - park
      - solo
      check_draws: 4
  - name: greedy
layouts:
  generate:
  - seed: 28613
    count: 8
    fluency: 0.23:0.40
    size:
    - 9
    - 7
    prefix: dev6_low
  - seed: 28614
    count: 4
    fluency: 0.50:0.67
    size:
    - 8
    - 6
    prefix: dev6_high
seeds:
  n: 5
clocks:
- mode: paused
- mode: realtime
  tick_hz: 6.67
  latency: measured
  name: rt-measured
- mode: realtime
  tick_hz: 6.67
  latency:
    default: measured
    modules:
      mode_check:
        fixed: 0.1
  name: rt-check-1tick
- mode: realtime
  tick_hz: 6.67
  latency:
    default: measured
    modules:
      mode_check:
        fixed: 0.4
  name: rt-check-3ticks
horizon: 400
output: runs/fresh_gain9_dev_latency/results.jsonl
