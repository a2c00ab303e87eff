# The MonTA paper's overall evaluation: each agent under test is paired with a greedy (GA)
# partner on three benchmark kitchens of falling teaming fluency, five trials each, with the game
# paused for every decision and in real time (decisions land after the time they really took).
#
#   overcooked-pz sweep configs/paper_overall.yaml --workers 2
#
# Needs the benchmark layouts (overcooked_pz/layouts/benchmark/monta_*).
name: paper_overall
teams:
  - name: GA+GA
    partners: [{name: greedy}, {name: greedy}]
  # MonTA and the single-agent adaptation baseline (SAA) join here once they are registered:
  # - name: MonTA+GA
  #   partners: [{name: monta}, {name: greedy}]
  # - name: SAA+GA
  #   partners: [{name: saa}, {name: greedy}]
layouts: [monta_07, monta_19, monta_27]
seeds: {n: 5}
clocks:
  - {mode: paused}
  - {mode: realtime, tick_hz: 6.67, latency: measured}
horizon: 400
output: runs/paper_overall/results.jsonl
