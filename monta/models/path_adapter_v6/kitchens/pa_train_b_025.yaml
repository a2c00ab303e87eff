name: pa_train_b_025
grid: |
  XDXOXXX
  X   2XX
  XX1  XX
  X  X SX
  X   XXX
  XXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 30.77%'
