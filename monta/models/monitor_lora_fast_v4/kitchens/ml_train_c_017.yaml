name: ml_train_c_017
grid: |
  XXXXXXXXXX
  X 1 XXX  X
  XD  XX  XX
  X X  O SXX
  P X X   XX
  X    2X  X
  XXPXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 28.00%'
