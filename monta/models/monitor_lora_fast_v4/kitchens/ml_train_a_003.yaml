name: ml_train_a_003
grid: |
  XXXSXXXXX
  XX  X  XX
  XXO   DXX
  XX  XX XX
  X2X X   X
  X   1 P X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 28.57%'
