name: ml_train_b_020
grid: |
  XPOXXXXX
  X2   XXX
  S  XDXXX
  X1 XXXXX
  XX  XXXX
  XXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 40.00%'
