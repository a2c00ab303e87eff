name: ml_train_b_025
grid: |
  XOXXXXXX
  X DXXXXX
  X XXXXXX
  X P2SXXX
  X 1  XXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 25.00%'
