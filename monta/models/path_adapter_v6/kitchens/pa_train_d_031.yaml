name: pa_train_d_031
grid: |
  XXXXXOXXX
  X  XX XSX
  X  X1 X X
  X X X   X
  X2      D
  XXXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 35.00%'
