# The curated live frame set scenarios/live/: moments of real games where a conflict or a deadlock
# arises (and a calm moment every 40 ticks, the negatives), labelled by the oracle, de-duplicated, balanced over label types and split by layout,
# the paper's evaluation kitchens (monta_07, monta_19, monta_27) and evaluate-modules' held-out
# ones (monta_18, monta_24) pinned to test, so that a monitor learning from the train and val
# splits stays held out from paper_overall and from the module benchmark's headline.
#   overcooked-pz scenarios harvest configs/harvest_live.yaml --replace   # (re)writes scenarios/live/ from this file
#   overcooked-pz scenarios harvest configs/harvest_live.yaml --out runs/live_full   # the same, uncurated
# Teams: the greedy pair, a noisy greedy partner (it wanders into the robot's way) and the robot
# standing aside; 3 seeds, 200 ticks, on the 12 low-fluency benchmark layouts and monta_07.
# Expected wall time on 2 CPU cores: about a minute.
name: harvest_live
teams:
  - name: GA+GA
    partners: [greedy, greedy]
  - name: GA+noisy
    partners: [greedy, {name: greedy, params: {noise: 0.2}}]
  - name: noisy+GA
    partners: [{name: greedy, params: {noise: 0.2}}, greedy]
layouts:
  names: [monta_07]
  fluency: "0.0:0.5"
seeds: {n: 3}
horizon: 200
harvest:
  out: scenarios/live
  deadlock_ticks: 8
  tolerance: 1
  split: [0.6, 0.2, 0.2]
  split_seed: 0
  test_layouts: [monta_07, monta_18, monta_19, monta_24, monta_27]
  labeller: oracle
  calm_every: 40
  max_per_type: 6
