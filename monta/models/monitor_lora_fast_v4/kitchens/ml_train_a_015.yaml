name: ml_train_a_015
grid: |
  XXPXXXXXX
  X 1   XXX
  X    XXXX
  XX2X  X X
  XXOX    X
  S     X D
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 43.48%'
