name: ml_train_d_050
grid: |
  XXXXXDX
  XX  2 X
  XS X1 O
  XXXXXPX
  XXXXXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 14.29%'
