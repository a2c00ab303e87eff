name: pa_train_c_032
grid: |
  XXXXXXXX
  XX    XX
  XXXXX  X
  XOXX  PX
  P X1 XXX
  D   2  X
  XXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 23.53%'
