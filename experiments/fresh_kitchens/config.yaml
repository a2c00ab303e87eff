# Fresh kitchens, the headline protocol: 12 kitchens generated when this config is loaded, from
# generator seeds no module of the project was built from (8 cramped ones of fluency 0.23-0.40 at
# 9x7, 4 open ones of fluency 0.50-0.67 at 8x6), each refused if it is a twin (the same kitchen up
# to mirroring) of a shipped kitchen or of anything a learned module of the sweep learned from.
# They are written to runs/fresh_kitchens/kitchens/ beside the results, which name those files.
# Greedy partner, paused clock, 400 ticks, 2 seeds. The report adds the kitchens' table and the
# adaptation-gain section (the fluency rule and the best trivial team per kitchen beside every
# non-trivial team).
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_kitchens/config.yaml
#
#   nice -n 10 overcooked-pz sweep experiments/fresh_kitchens/config.yaml --kitchen-seeds 31 32   # other kitchens
#
# About 3 minutes on a shared 2-core machine (the trivial teams 0.1 s an episode, joint 5-15 s).
# MonTA-oracle+GA (the team of experiments/upper_bounds/config.yaml) is left out: about 40 s an
# episode here, 15 minutes for 24. Add a learned team and its strategy-only ablation under
# report.gain.ablations (TEAM: ABLATION) to see its adaptation gain; the sweep then refuses any
# generated kitchen its modules learned from.
name: fresh_kitchens
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts:
  generate:
    - {seed: 28001, count: 8, fluency: "0.23:0.40", size: [9, 7], prefix: fresh_low}
    - {seed: 28002, count: 4, fluency: "0.50:0.67", size: [8, 6], prefix: fresh_high}
seeds: {n: 2}
clocks:
  - {mode: paused}
horizon: 400
output: runs/fresh_kitchens/results.jsonl
report:
  ceiling: joint
  gain:
    fluency_rule: {below: park+GA, otherwise: GA+GA, threshold: 0.45}
