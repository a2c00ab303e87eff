name: ml_train_c_021
grid: |
  XXXXXXXXXX
  X X    XXX
  X  O XXDXX
  XP   1  XX
  XX X XSXXX
  X2  XXXXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 31.58%'
