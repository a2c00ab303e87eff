name: pa_train_c_020
grid: |
  XXXXXXXX
  XXX    P
  XO 2X  X
  D   XX X
  P X   XX
  X X1X  X
  XSXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 30.00%'
