name: pa_train_c_007
grid: |
  XXXXXXXX
  XXXXXXXX
  XXXDXXXX
  XXX   OX
  X  2 1PX
  XX X   X
  XXXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 50.00%'
