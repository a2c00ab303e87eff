name: ml_train_c_033
grid: |
  XXXXXXXXXX
  X     X XX
  D1X X    X
  X  PO XX2X
  XSXXXXXXXX
  XXXXXXXXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 25.00%'
