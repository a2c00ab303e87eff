name: pa_train_c_033
grid: |
  XXXXXXXX
  XXX X  P
  XS  X XX
  XXX X XX
  XX     D
  XX1X2X O
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 18.75%'
