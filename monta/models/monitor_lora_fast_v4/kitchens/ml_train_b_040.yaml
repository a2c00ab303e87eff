name: ml_train_b_040
grid: |
  XXXXXXXX
  XXXXX2 X
  XXXXO  X
  XXX1  XX
  XXX D  P
  XXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 40.00%'
