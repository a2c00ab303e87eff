name: ml_train_b_039
grid: |
  XXXXXXXX
  XX     X
  X1 X POX
  XX X 2 X
  S  X X X
  XXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 25.00%'
