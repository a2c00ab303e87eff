name: ml_train_b_008
grid: |
  XXXXDXXX
  P X 12XX
  X     XX
  XX  X  S
  X    X X
  XOXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 38.89%'
