name: ml_train_c_037
grid: |
  XXXXXXXXXX
  X X    X X
  X1  XS X X
  XX XX  X X
  XXXO X   X
  XX  2  P X
  XXXXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 28.00%'
