name: ml_train_c_007
grid: |
  XXXXXXXXXX
  XXDXXXXXXX
  XX X XXXXX
  P  X  O  X
  XX  X    S
  X  2   1 X
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 45.45%'
