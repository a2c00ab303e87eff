name: ml_train_d_048
grid: |
  XXXXPXX
  S  2  X
  X 1O  X
  XXD  XX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 45.45%'
