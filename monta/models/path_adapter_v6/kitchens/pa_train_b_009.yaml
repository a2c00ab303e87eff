name: pa_train_b_009
grid: |
  XXXPXXX
  XXS   X
  XX1O PX
  XX  2DX
  XXXX  X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71002, 7x6): fluency 40.00%'
