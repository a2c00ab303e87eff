name: pa_train_c_019
grid: |
  XXXXXXXX
  XXXXXXXX
  XO2 XX X
  XXX    X
  XX X XSX
  X1    PX
  XPDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 28.57%'
