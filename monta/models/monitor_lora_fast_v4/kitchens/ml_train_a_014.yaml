name: ml_train_a_014
grid: |
  XXXXXXOXX
  XXXX X XX
  XXX1  2XX
  XS X XDXX
  XX   PXXX
  XXXP XXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 25.00%'
