name: ml_train_d_006
grid: |
  XXXDOXX
  XXX   X
  XX 2SPX
  XXX  XX
  XXP  1X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 50.00%'
