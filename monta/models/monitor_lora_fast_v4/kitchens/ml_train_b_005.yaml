name: ml_train_b_005
grid: |
  XXXXDXSX
  X X    X
  X   X1XX
  X XP  2X
  X  XX XX
  XOXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 31.25%'
