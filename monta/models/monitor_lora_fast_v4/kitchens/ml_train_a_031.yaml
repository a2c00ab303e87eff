name: ml_train_a_031
grid: |
  XXXXSXXXX
  XXX1 PXXX
  XX  2XXXX
  X       X
  X P  XXXX
  X X OXXXX
  XDXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 47.06%'
