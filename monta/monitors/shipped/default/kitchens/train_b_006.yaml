name: train_b_006
grid: |
  XOXXXXXX
  X      X
  X X X XX
  S  X2X X
  XX   1 X
  XXXXPXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 27.78%'
