name: ml_train_b_031
grid: |
  XXXXXXXX
  XP2    X
  XS X 1 D
  X X  XXX
  X    XXX
  XXXXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 37.50%'
