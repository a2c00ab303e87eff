name: pa_train_b_031
grid: |
  XXXXXXX
  XXXXP X
  X 2D  X
  X X  1S
  X   XPX
  XOXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 25.00%'
