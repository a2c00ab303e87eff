name: ml_train_c_006
grid: |
  XXXXXXXXXX
  D  X1XXXXX
  XX X SXXXX
  X   2  XXX
  XXX XX XXX
  XXX XP OXX
  XXXXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 20.00%'
