name: ml_train_c_014
grid: |
  XXXXXXXXXX
  XX 1XXXXXX
  X   XDXXXX
  XX X  XXXX
  X   2 XXXX
  X SO  PXXX
  XXXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 50.00%'
