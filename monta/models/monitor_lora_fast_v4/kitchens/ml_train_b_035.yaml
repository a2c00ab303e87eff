name: ml_train_b_035
grid: |
  XXXXXPXX
  O  X   X
  XX2XX SX
  X     1X
  XX XX XX
  XXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 33.33%'
