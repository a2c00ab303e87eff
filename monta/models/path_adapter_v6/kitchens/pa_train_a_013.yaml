name: pa_train_a_013
grid: |
  XXXSXX
  X  1XX
  X 2XXX
  P DXXX
  XOXXXX
  XXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71001, 6x6): fluency 33.33%'
