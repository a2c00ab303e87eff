name: ml_train_b_048
grid: |
  XXDXSOPX
  X      X
  P X X XX
  XXX X12X
  XXXXXX X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 30.77%'
