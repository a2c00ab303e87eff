name: ml_train_b_013
grid: |
  XXXXXXXX
  XXPXXXXX
  XO XX DX
  XX2   XX
  XXSXX1 X
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 12.50%'
