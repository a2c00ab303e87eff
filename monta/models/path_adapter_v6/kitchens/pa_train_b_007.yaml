name: pa_train_b_007
grid: |
  XXXXXXX
  XXXXXXX
  XXD2  O
  XP  SXX
  XXX1  X
  XXXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 25.00%'
