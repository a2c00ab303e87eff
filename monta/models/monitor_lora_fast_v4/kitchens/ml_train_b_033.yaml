name: ml_train_b_033
grid: |
  XXXXXXXX
  XXXXX  X
  XX   X X
  XXX1   S
  XXXO P2X
  XXXXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 41.67%'
