name: pa_train_b_023
grid: |
  XXXXXXX
  XX    O
  X  2X1X
  XX X  P
  X   X X
  XSXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 33.33%'
