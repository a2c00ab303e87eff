name: train_a_002
grid: |
  XXXXXXXXX
  XX  X  XX
  X X   OXX
  X1  X XXX
  XX XX PXX
  X 2 XDXXX
  XXSPXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40001, 9x7): fluency 29.41%'
