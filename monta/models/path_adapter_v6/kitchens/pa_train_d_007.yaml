name: pa_train_d_007
grid: |
  XOXXXXSXX
  X P     X
  X  X  X X
  XX    2 X
  XXX1D X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 50.00%'
