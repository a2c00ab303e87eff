name: needboth_004
grid: |
  XXXXXXPXX
  XX XXS XX
  O   X   X
  X   X  2X
  P1  XDXXX
  XX  XXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (two_pots)): fluency 0.00%'
