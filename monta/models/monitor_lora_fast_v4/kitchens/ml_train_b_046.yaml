name: ml_train_b_046
grid: |
  XXXPXPXX
  XSX  2XX
  X   X 1X
  XX X  XX
  XX OX DX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 15.38%'
