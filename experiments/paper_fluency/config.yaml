# Score against teaming fluency over all 22 benchmark layouts: the cheap teams, 10 seeds, paused.
# GA (greedy pair), the trivial teams stay+GA and park+GA (the robot stands still, or parks out of
# the partner's work routes, all game), MonTA-oracle (planning-tool oracle modules, as in
# experiments/upper_bounds/config.yaml) with a greedy partner, and the ceiling: the centralized joint planner
# controlling both players.
#   overcooked-pz sweep experiments/paper_fluency/config.yaml --workers 2
#   overcooked-pz sweep experiments/paper_fluency_models/config.yaml --workers 2    # SAA and learned MonTA, same output
#   overcooked-pz report runs/paper_fluency/results.jsonl --baseline GA+GA   # score_against_fluency.png
# These five teams have exactly the settings of the same teams in experiments/upper_bounds/config.yaml, so
# their episodes are the same episodes (the harness keys a record by team, layout, seed, clock and
# settings): after an upper_bounds sweep, copy them instead of playing them again with
#   overcooked-pz copy-episodes runs/upper_bounds/results.jsonl --config experiments/paper_fluency/config.yaml
# Size: 5 teams x 22 layouts x 10 seeds = 1100 episodes: GA, stay and park about 0.1 s each, MonTA-oracle 2-8 s
# (its strategy check plays whole games forward), joint 3-10 s; about 40 minutes with --workers 2
# on 2 idle cores.
name: paper_fluency
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
  - name: park+GA
    partners: [{name: park}, {name: greedy}]
  - name: MonTA-oracle+GA
    partners:
      - name: monta
        params:
          {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true,
           decide_every: 16, counterfactual: {horizon: 100, partner: greedy}}
      - {name: greedy}
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts: {fluency: "0.0:1.0"}
seeds: {n: 10}
clocks: [{mode: paused}]
horizon: 400
output: runs/paper_fluency/results.jsonl
