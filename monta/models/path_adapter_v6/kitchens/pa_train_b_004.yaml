name: pa_train_b_004
grid: |
  XXXXXXX
  XXXXXXX
  XXX2OXX
  XX1  PX
  XX   SX
  XXDXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 42.86%'
