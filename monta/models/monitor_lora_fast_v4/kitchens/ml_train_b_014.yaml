name: ml_train_b_014
grid: |
  XXXXXXXX
  XOXXXXXX
  X  1  XX
  XX   2SX
  XXPXDXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 44.44%'
