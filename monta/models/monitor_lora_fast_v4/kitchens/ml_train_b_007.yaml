name: ml_train_b_007
grid: |
  XXXXXXXX
  XXXXXXXX
  X  XXXXX
  O X1DSXX
  P2    XX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 22.22%'
