# DEVELOPMENT ONLY (the eighth stop's design round): the mode model's 7 val kitchens beside the switching population (4 members), 1 seed.
# check7d = MonTA-check7 (the seventh stop's frozen team, named MonTA-check7d in its dev records); check6gi = MonTA-check6.
# check8 = check7d + subtask_check: true (the robot's next subtask played forward against the inferred partner,
# monta/subtask_check.py: 3 candidates, 60-tick forward games, 2 draws per random member, margin 5, shaping 1);
# added in the round: check8d = check8 + subtask_draws: 4, subtask_margin: 10; check8h = check8d + subtask_horizon: 100;
# check8c = check8 + subtask_confirm: 4 (a winning candidate played again on 4 fresh draws, committed only if it still wins).
# work-pick-i = the strategy-only ablation of all three (work all game, still_partner_items: 20).
# The GA, park, GA-solo, check6gi, check7d and work-pick-i episodes are the seventh stop's records (same specs, kitchens,
# seeds; paused play is deterministic), copied first:
#
#   grep -v '"MonTA-check7+' /work/wt/gain7/runs/fresh_gain7_dev_switching/results.jsonl > runs/fresh_gain8_dev_switching/results.jsonl
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain8/dev_switching.yaml --quiet
name: fresh_gain8_dev_switching
teams:
  - name: GA+SW
    partners: [{name: greedy}, {population: switching}]
  - name: park+SW
    partners: [{name: park}, {population: switching}]
  - name: GA-solo+SW
    partners: [{name: greedy, params: {solo: true}}, {population: switching}]
  - name: MonTA-work-pick-i+SW
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {population: switching}
  - name: MonTA-check6gi+SW
    partners:
      - name: monta
        params: &c6 {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate,
                     switch_from: 10, max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                     check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot, park_hands: set_down,
                     check_greedy_draws: 3, still_partner_items: 20}
      - {population: switching}
  - name: MonTA-check7d+SW
    partners:
      - name: monta
        params: &c7 {<<: *c6, check_modes: [work, park, solo], check_draws: 4}
      - {population: switching}
  - name: MonTA-check8+SW
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true}
      - {population: switching}
  - name: MonTA-check8d+SW
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_draws: 4, subtask_margin: 10}
      - {population: switching}
  - name: MonTA-check8h+SW
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_draws: 4, subtask_margin: 10, subtask_horizon: 100}
      - {population: switching}
  - name: MonTA-check8c+SW
    partners:
      - name: monta
        params: {<<: *c7, subtask_check: true, subtask_confirm: 4}
      - {population: switching}
layouts:
  - monta/models/modes/kitchens/modes_low_004.yaml
  - monta/models/modes/kitchens/modes_low_008.yaml
  - monta/models/modes/kitchens/modes_low_012.yaml
  - monta/models/modes/kitchens/modes_low_016.yaml
  - monta/models/modes/kitchens/modes_mid_004.yaml
  - monta/models/modes/kitchens/modes_high_004.yaml
  - monta/models/modes/kitchens/modes_high_008.yaml
seeds: {n: 1}
clocks:
  - {mode: paused}
horizon: 400
development: true
output: runs/fresh_gain8_dev_switching/results.jsonl
