name: ml_train_c_025
grid: |
  XXXXXXXXXX
  X2       X
  XX X X   X
  XX  S 1X X
  XXOX XX  X
  XD       P
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 32.14%'
