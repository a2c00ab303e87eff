name: ml_train_b_010
grid: |
  XXXDXXXX
  X 2    X
  X 1  XOX
  X X  XXX
  X X  XXX
  XXXPSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 50.00%'
