name: ml_train_a_002
grid: |
  XPOXDXXXX
  X  P XXXX
  X   2XXXX
  XX X  X X
  X  1X   S
  X    X XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 40.91%'
