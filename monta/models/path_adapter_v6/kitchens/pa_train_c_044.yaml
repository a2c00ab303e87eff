name: pa_train_c_044
grid: |
  XXXXXXXX
  X PXXXXX
  X  1XXXX
  X X XXXX
  S  XXXXX
  P 2  DXX
  XXXXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 33.33%'
