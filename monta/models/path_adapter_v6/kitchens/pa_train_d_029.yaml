name: pa_train_d_029
grid: |
  XXXXXXXXX
  XXXP  XXX
  X  X   SX
  XX1   XXX
  XX  D2XXX
  XXXXXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 35.71%'
