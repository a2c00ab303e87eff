name: pa_train_b_016
grid: |
  XXXXPXX
  XXXX  D
  XX S2XX
  XX1  XX
  X    XX
  XXXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 36.36%'
