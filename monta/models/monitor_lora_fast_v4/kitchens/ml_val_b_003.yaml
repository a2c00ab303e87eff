name: ml_val_b_003
grid: |
  XXXPXDXX
  X      X
  X1 X SXX
  X2 X XXX
  O XXXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 77002, 8x6): fluency 46.15%'
