name: pa_train_c_024
grid: |
  XXXXOXXX
  X1    XX
  XXX X2 X
  XXXXXX D
  X S XX X
  X      P
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 22.22%'
