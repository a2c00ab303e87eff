# Cross-fitted chooser, fold 1 of 4 (written by overcooked-pz crossfit-chooser; rerun it rather than edit):
# the learned chooser evaluated on this fold's benchmark layouts, built on every other benchmark
# layout and the 5 classic ones. About 8 minutes to build the chooser on first use, then 1 s an episode.
name: paper_fluency_chooser_fold1
teams:
- name: chooser-xfit+GA
  partners:
  - name: monta
    params:
      monitor: never
      chooser:
        kind: learned
        path: runs/choosers/xfit4_fold1
        build:
          exclude:
          - monta_26
          - monta_25
          - monta_23
          - monta_14
          - monta_05
          - monta_01
          val:
          - monta_08
          - monta_17
          - monta_22
          - cramped_room
  - name: greedy
layouts:
- monta_26
- monta_25
- monta_23
- monta_14
- monta_05
- monta_01
seeds:
  n: 10
clocks:
- mode: paused
horizon: 400
output: runs/paper_fluency/results.jsonl
