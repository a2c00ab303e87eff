name: ml_train_d_018
grid: |
  XXXOXXX
  P   XXX
  D1  XXX
  X X XXX
  X2 SXXX
  XXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
