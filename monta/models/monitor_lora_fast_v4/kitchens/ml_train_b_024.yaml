name: ml_train_b_024
grid: |
  XXXXXXXX
  XXXXXXXX
  XXXXXXXX
  X X 2 1X
  X   ODXX
  XSXPXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 25.00%'
