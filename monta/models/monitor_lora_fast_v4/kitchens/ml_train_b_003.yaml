name: ml_train_b_003
grid: |
  XXXXXXXX
  XX XXXXX
  XP X XXX
  X     2X
  X XS1  D
  XOXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 46.15%'
