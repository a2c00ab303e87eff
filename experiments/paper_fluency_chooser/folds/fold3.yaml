# Cross-fitted chooser, fold 3 of 4 (written by overcooked-pz crossfit-chooser; rerun it rather than edit):
# the learned chooser evaluated on this fold's benchmark layouts, built on every other benchmark
# layout and the 5 classic ones. About 8 minutes to build the chooser on first use, then 1 s an episode.
name: paper_fluency_chooser_fold3
teams:
- name: chooser-xfit+GA
  partners:
  - name: monta
    params:
      monitor: never
      chooser:
        kind: learned
        path: runs/choosers/xfit4_fold3
        build:
          exclude:
          - monta_20
          - monta_17
          - monta_24
          - monta_16
          - monta_02
          val:
          - monta_05
          - monta_08
          - monta_22
          - monta_25
          - cramped_room
  - name: greedy
layouts:
- monta_20
- monta_17
- monta_24
- monta_16
- monta_02
seeds:
  n: 10
clocks:
- mode: paused
horizon: 400
output: runs/paper_fluency/results.jsonl
