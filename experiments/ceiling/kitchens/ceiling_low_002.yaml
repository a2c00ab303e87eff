name: ceiling_low_002
grid: |
  XXXXXXXXX
  XX X  PXX
  X    XXXX
  XX XX X X
  X    2O X
  X X1    D
  XXXSXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2811, 9x7): fluency 31.82%'
