name: ml_train_a_045
grid: |
  XXXXXXXSX
  XXX1O   D
  XX  X X X
  XXX    XX
  X   X X X
  X X X  2X
  XXXXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 31.82%'
