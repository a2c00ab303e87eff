name: pa_train_c_022
grid: |
  XXXXOXXX
  X  X XXX
  XD   1 X
  XPX XXXX
  X X   XX
  S  2XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 18.75%'
