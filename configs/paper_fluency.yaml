# Score against teaming fluency over all 22 benchmark layouts: the cheap teams, 10 seeds, paused.
# GA (greedy pair), MonTA-oracle (planning-tool oracle modules) with a greedy partner, and the
# ceiling: the centralized joint planner controlling both players.
#   overcooked-pz sweep configs/paper_fluency.yaml --workers 2
#   overcooked-pz sweep configs/paper_fluency_models.yaml --workers 2    # SAA and learned MonTA, same output
#   overcooked-pz report runs/paper_fluency/results.jsonl --baseline GA+GA   # score_against_fluency.png
# Size: 3 teams x 22 layouts x 10 seeds = 660 episodes of about a second each (a few minutes with
# --workers 2 on 2 cores).
name: paper_fluency
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  - name: MonTA-oracle+GA
    partners:
      - name: monta
        params: {monitor: oracle, subtask_adapter: oracle, path_adapter: oracle, allow_oracle: true}
      - {name: greedy}
  - name: joint
    partners: [{name: joint}, {name: joint}]
layouts: {fluency: "0.0:1.0"}
seeds: {n: 10}
clocks: [{mode: paused}]
horizon: 400
output: runs/paper_fluency/results.jsonl
