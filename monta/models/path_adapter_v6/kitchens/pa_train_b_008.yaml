name: pa_train_b_008
grid: |
  XOXXPXX
  D 2   X
  XX1XX P
  X   X X
  X  X  S
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 33.33%'
