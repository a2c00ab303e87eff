name: ml_train_b_030
grid: |
  XXXXSXXX
  X     1D
  X   X  X
  XX X2X O
  X  X   X
  XXPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 36.84%'
