# Seventh stop, the human proxies (behaviour-cloned from the 2019 *test* games) on the five classic
# layouts, the 2019 rules, paused, 6 seeds (as fresh_gain3/human_proxy.yaml: the layouts are the paper's,
# not fresh). The check's library holds bc (learned from the *train* games) there; no member is the proxy;
# the design was chosen beside bc, never the proxies (dev_bc.yaml).
#
#   taskset -c 1 nice -n 10 overcooked-pz sweep experiments/fresh_gain7/human_proxy.yaml
#   overcooked-pz report runs/fresh_gain7_human_proxy/results.jsonl --gain --fluency-rule park+HP,GA+HP \
#     --ablation MonTA-check7+HP=MonTA-work-pick-i+HP --paired-over-layouts MonTA-check7+HP joint+HP
# MonTA-check7: the sixth stop's MonTA-check6 (first_pick: work, stay member, check_partner: posterior, check_margin: 10,
# check_horizon: 150, check_state: snapshot, park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20)
# + check_modes: [work, park, solo] (the check plays a third mode forward and may switch to it: the executor's greedy
# play planned as if the partner held and claimed nothing) + check_draws: 4 (the dev variant check7d). Its strategy-only ablation is MonTA-work-pick-i (work all
# game with the same executor, still_partner_items: 20). GA-solo: solo all game (a script, a trivial team).
# Picked on development data only (experiments/fresh_gain7/dev*.yaml: the mode model's val kitchens beside greedy, the
# humanlike and switching members; dev-only kitchens 28613/28614; bc on the classic layouts) as the variant that gained
# most beside the people-like dev partners (humanlike, bc), with its dev losses disclosed (greedy val, switching);
# frozen at the commit that adds this file, then run once. Only this proxy run was made (the fresh-kitchen runs did not fit the session).
name: fresh_gain7_human_proxy
teams:
  - name: GA+HP
    partners: [{name: greedy}, {name: human_proxy}]
  - name: stay+HP
    partners: [{name: stay}, {name: human_proxy}]
  - name: park+HP
    partners: [{name: park}, {name: human_proxy}]
  - name: joint+HP
    partners: [{name: joint}, {name: human_proxy}]
  - name: GA-solo+HP
    partners: [{name: greedy, params: {solo: true}}, {name: human_proxy}]
  - name: MonTA-check7+HP
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, switch_check: simulate, switch_from: 10,
                 max_switches: 3, first_pick: work, partner_library: [greedy, paced, slow, fast, bc, stay],
                 check_partner: posterior, check_margin: 10, check_horizon: 150, check_state: snapshot,
                 park_hands: set_down, check_greedy_draws: 3, still_partner_items: 20,
                 check_modes: [work, park, solo], check_draws: 4}
      - {name: human_proxy}
  - name: MonTA-work-pick-i+HP
    partners:
      - name: monta
        params: {strategy: modes, mode_model: {kind: modes, path: monta/models/modes}, mode_switch: false, first_pick: work,
                 still_partner_items: 20}
      - {name: human_proxy}
layouts:
  names: [cramped_room, asymmetric_advantages, coordination_ring, forced_coordination, counter_circuit_o_1order]
seeds: {n: 6}
clocks:
  - {mode: paused}
horizon: 400
old_dynamics: true
output: runs/fresh_gain7_human_proxy/results.jsonl
report:
  gain:
    fluency_rule: {below: park+HP, otherwise: GA+HP, threshold: 0.45}
    ablations: {MonTA-check7+HP: MonTA-work-pick-i+HP}
