name: ml_train_b_022
grid: |
  XXXXXXXX
  XXO1XXXX
  XX  2  P
  XXXXX  X
  XXXXXDSX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 25.00%'
