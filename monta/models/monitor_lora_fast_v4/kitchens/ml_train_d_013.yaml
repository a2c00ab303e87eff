name: ml_train_d_013
grid: |
  XDXXXXX
  X   1XX
  X 2O XX
  P   X X
  X     S
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
