name: ml_train_b_042
grid: |
  XXXXXXXX
  XX X2XXX
  X1   XXX
  X  SOXXX
  X PXXXXX
  XDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 44.44%'
