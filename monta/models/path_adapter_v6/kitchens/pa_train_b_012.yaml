name: pa_train_b_012
grid: |
  XSXXXDX
  O  2X X
  X1X   X
  X   X X
  X X  XX
  XXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 46.67%'
