name: ml_train_b_021
grid: |
  XXXXPXXX
  XXX  XDX
  XX X 1 X
  XO   XXX
  X  2   P
  XXXXXXSX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 33.33%'
