name: ml_train_d_005
grid: |
  XXXXXXX
  XX X 2D
  P    SX
  X   1XX
  X XXXXX
  XOXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 41.67%'
