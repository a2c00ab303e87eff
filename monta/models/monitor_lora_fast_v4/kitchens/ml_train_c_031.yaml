name: ml_train_c_031
grid: |
  XXPXXXXXXX
  XS X X  XX
  X  O  X XX
  X    X2  X
  XD X X X X
  X  X   X1X
  XXPXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 30.77%'
