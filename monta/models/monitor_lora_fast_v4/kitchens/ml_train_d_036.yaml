name: ml_train_d_036
grid: |
  XXXXXSX
  D1    X
  X P  XX
  X 2XXXX
  XO XXXX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 27.27%'
