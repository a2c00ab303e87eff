name: ml_train_b_016
grid: |
  XXXXXXXX
  XOX DXXX
  X  2   X
  P X  X S
  X  1XXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 50.00%'
