name: pa_train_c_021
grid: |
  XXPDXXXX
  X     XX
  XS X1  X
  XXX 2OXX
  XXXX XXX
  XXXXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 50.00%'
