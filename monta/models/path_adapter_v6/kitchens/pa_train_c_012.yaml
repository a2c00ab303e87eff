name: pa_train_c_012
grid: |
  XXXXXXXX
  XXXX   X
  XXXX SXX
  D XO 2XX
  X1   XXX
  X      X
  XXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 47.06%'
