name: pa_train_c_005
grid: |
  XXXXXXXX
  XXX S  X
  XXX  X D
  XX 1 X X
  XXXP 2 X
  XXO  XXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 26.67%'
