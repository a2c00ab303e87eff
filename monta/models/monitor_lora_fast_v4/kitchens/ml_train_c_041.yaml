name: ml_train_c_041
grid: |
  XXXXXXXXXX
  XX XXXXXXX
  XD X PXXXX
  X 2  XOXXX
  X  X   SXX
  XXX1 XPXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 42.86%'
