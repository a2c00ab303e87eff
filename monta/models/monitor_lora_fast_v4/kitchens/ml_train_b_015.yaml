name: ml_train_b_015
grid: |
  XXXXXXXX
  XO  2 XX
  XX X1  S
  XXX    D
  XXP XX X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 42.86%'
