name: ml_train_c_003
grid: |
  XXXXXXXXXX
  XD 1 XXXXX
  X  P  XXXX
  XX XXXXXXX
  X   XOXXXX
  X X 2 XXXX
  XSXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 13.33%'
