name: pa_train_c_028
grid: |
  XXPXDOXX
  XX     X
  XXXX X1X
  X     2X
  XXXS X X
  XXX  X X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 38.89%'
