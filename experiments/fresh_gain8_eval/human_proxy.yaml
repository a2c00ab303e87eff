# Eighth stop's evaluation (lead): the frozen MonTA-check7e (= MonTA-check7 + switch_from: 3: the mode check's first look
# at tick 3 instead of 10; picked on development data only, experiments/fresh_gain8_start/) beside the frozen MonTA-check7,
# beside the human proxies (behaviour-cloned from the 2019 *test* games) on the five classic layouts, the 2019 rules,
# paused, 6 seeds (the layouts are the paper's, not fresh; the design was checked beside bc, never the proxies). The
# other teams' episodes are the seventh stop's records (same specs and seeds; paused play is deterministic), copied first.
# MonTA-check7: first_pick: work, stay member, check_partner: posterior, check_margin: 10, check_horizon: 150,
# check_state: snapshot, park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20,
# check_modes: [work, park, solo], check_draws: 4, switch_from: 10. MonTA-check7e: the same with switch_from: 3.
# Both teams' strategy-only ablation is MonTA-work-pick-i (work all game, same executor, still_partner_items: 20).
# GA-solo (the greedy play planned as if the partner held nothing) is a trivial team.
#
#   overcooked-pz copy-episodes runs/fresh_gain7_human_proxy/results.jsonl --config experiments/fresh_gain8_eval/human_proxy.yaml
#   taskset -c 0 overcooked-pz sweep experiments/fresh_gain8_eval/human_proxy.yaml
name: fresh_gain8_eval_human_proxy
teams:
- name: GA+HP
  partners:
  - name: greedy
  - name: human_proxy
- name: stay+HP
  partners:
  - name: stay
  - name: human_proxy
- name: park+HP
  partners:
  - name: park
  - name: human_proxy
- name: GA-solo+HP
  partners:
  - name: greedy
    params:
      solo: true
  - name: human_proxy
- name: joint+HP
  partners:
  - name: joint
  - name: human_proxy
- name: MonTA-check7+HP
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
  - name: human_proxy
- name: MonTA-check7e+HP
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      switch_check: simulate
      switch_from: 3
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
  - name: human_proxy
- name: MonTA-work-pick-i+HP
  partners:
  - name: monta
    params:
      strategy: modes
      mode_model:
        kind: modes
        path: monta/models/modes
      mode_switch: false
      first_pick: work
      still_partner_items: 20
  - name: human_proxy
layouts:
  names:
  - cramped_room
  - asymmetric_advantages
  - coordination_ring
  - forced_coordination
  - counter_circuit_o_1order
seeds:
  n: 6
clocks:
- mode: paused
horizon: 400
old_dynamics: true
output: runs/fresh_gain8_eval_human_proxy/results.jsonl
report:
  gain:
    fluency_rule:
      below: park+HP
      otherwise: GA+HP
      threshold: 0.45
    ablations:
      MonTA-check7e+HP: MonTA-work-pick-i+HP
      MonTA-check7+HP: MonTA-work-pick-i+HP
