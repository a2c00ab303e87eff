name: ml_train_b_029
grid: |
  XXXDXXXX
  X      P
  XX   XXX
  XXXO   X
  X2   S1X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 29.41%'
