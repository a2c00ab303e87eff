name: ml_train_c_016
grid: |
  XXXDXXXXXX
  X X     PX
  X   X X2XX
  X1X  XXOXX
  X XX    SX
  XXX  XXPXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 23.81%'
