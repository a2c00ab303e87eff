name: ml_train_b_019
grid: |
  XXXXXXXX
  D X  1XX
  X   P 2X
  XX XX XX
  S   XOXX
  XPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 14.29%'
