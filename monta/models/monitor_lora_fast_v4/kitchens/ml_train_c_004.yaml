name: ml_train_c_004
grid: |
  XXXXXXXXXX
  XXX O X  S
  XXP  1   X
  XX X X X X
  X   2X DXX
  XPXX  XXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 33.33%'
