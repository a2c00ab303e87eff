name: ml_train_a_039
grid: |
  XXXXXPXXX
  XXXXX  XX
  XXXX  X X
  XDOXX   X
  X     XXX
  XX 12XXXX
  XXXXSXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 37.50%'
