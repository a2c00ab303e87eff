name: pa_train_c_039
grid: |
  XXXXXXXX
  X    D X
  XXX  2 X
  XX X1  X
  X    XXX
  XSX   XX
  XXXPXOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 40.00%'
