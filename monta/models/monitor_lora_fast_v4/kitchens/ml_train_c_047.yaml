name: ml_train_c_047
grid: |
  XDXXXXXXXX
  X XXXXXXXX
  X1XXXXXXXX
  X  XX XOXX
  XX      XX
  X  X XX2XX
  XXPXSXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 20.00%'
