name: pa_train_c_038
grid: |
  XXXXXXXX
  X1   OXX
  X  X2 PX
  XSX    X
  XXXXDXXX
  XXXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 41.67%'
