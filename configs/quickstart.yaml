# The README's first sweep: how much does a partner (and its thinking time) matter, and does it
# matter more in kitchens where the players get in each other's way (low teaming fluency)?
#
#   overcooked-pz sweep configs/quickstart.yaml --workers 2
#   overcooked-pz report runs/quickstart/results.jsonl     # table, summary.csv, plots again
#   overcooked-pz replay runs/quickstart/results.jsonl --episode 0 --out episode.gif
#
# Results go to runs/quickstart/results.jsonl (a rerun resumes), the report to
# runs/quickstart/report/ (report.md, summary.csv, score_vs_fluency.png, latency_hist.png).
#
# Runs on a laptop in well under a minute: no server, no model download.
name: quickstart
teams:
  # Two greedy agents (Overcooked-AI's GreedyHumanModel-style planner).
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  # Player 0 is the same greedy agent made to think through the clock: under the realtime clock
  # each decision lands late (like a language-model agent's) and it stays while it waits.
  - name: slowGA+GA
    partners:
      - {name: greedy, deliberate: {while_thinking: stay}}
      - {name: greedy}
  - name: random+GA
    partners: [{name: random}, {name: greedy}]
  - name: stay+GA
    partners: [{name: stay}, {name: greedy}]
# Across teaming fluency (printed next to each layout in the table, most fluent first): the
# classic cramped_room and three MonTA benchmark kitchens from open (monta_07) to tight (monta_27).
# Or pick benchmark layouts by fluency: layouts: {fluency: "0.0:0.5"}
layouts: [cramped_room, monta_07, monta_19, monta_27]
seeds: {n: 3}
clocks:
  - {mode: paused}
  # 150 ms ticks; a decision costs 0.6 s +- 0.2 s, so it lands about 4 ticks after it was asked.
  - {mode: realtime, name: realtime-0.6s, tick_hz: 6.67, latency: {normal: {mean: 0.6, std: 0.2}}}
horizon: 400
record: true  # keep trajectories so 'overcooked-pz replay' can draw any episode
output: runs/quickstart/results.jsonl
