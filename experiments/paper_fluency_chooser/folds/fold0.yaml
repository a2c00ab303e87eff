# Cross-fitted chooser, fold 0 of 4 (written by overcooked-pz crossfit-chooser; rerun it rather than edit):
# the learned chooser evaluated on this fold's benchmark layouts, built on every other benchmark
# layout and the 5 classic ones. About 8 minutes to build the chooser on first use, then 1 s an episode.
name: paper_fluency_chooser_fold0
teams:
- name: chooser-xfit+GA
  partners:
  - name: monta
    params:
      monitor: never
      chooser:
        kind: learned
        path: runs/choosers/xfit4_fold0
        build:
          exclude:
          - monta_22
          - monta_15
          - monta_19
          - monta_10
          - monta_08
          - monta_06
          val:
          - monta_05
          - monta_17
          - monta_25
          - cramped_room
  - name: greedy
layouts:
- monta_22
- monta_15
- monta_19
- monta_10
- monta_08
- monta_06
seeds:
  n: 10
clocks:
- mode: paused
horizon: 400
output: runs/paper_fluency/results.jsonl
