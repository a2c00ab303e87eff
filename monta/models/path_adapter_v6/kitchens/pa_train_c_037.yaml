name: pa_train_c_037
grid: |
  XXXXXXXX
  X X2X  X
  X X X XX
  P   1  X
  XD XXX X
  XX O   X
  XXXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 26.32%'
