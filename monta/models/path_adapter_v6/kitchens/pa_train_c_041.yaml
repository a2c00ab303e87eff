name: pa_train_c_041
grid: |
  XXXXXXXX
  O    2 X
  XP X X X
  XXX   XX
  XX X XXX
  D   1  X
  XXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 30.00%'
