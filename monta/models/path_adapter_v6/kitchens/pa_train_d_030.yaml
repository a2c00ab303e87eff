name: pa_train_d_030
grid: |
  XXXXXXPXX
  X  2    X
  X X O1S X
  D  X   XX
  XX XX XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71004, 9x6): fluency 33.33%'
