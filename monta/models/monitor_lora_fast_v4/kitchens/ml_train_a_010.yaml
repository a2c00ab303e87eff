name: ml_train_a_010
grid: |
  XXXXXXXXX
  XX1X  XXX
  X    SDXX
  XX O   PX
  X2 X X XX
  XX  X   X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 40.00%'
