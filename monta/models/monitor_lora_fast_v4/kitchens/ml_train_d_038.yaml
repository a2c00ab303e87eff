name: ml_train_d_038
grid: |
  XXXOXXX
  XX   1S
  XXX2X X
  XXD   X
  XX  X P
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
