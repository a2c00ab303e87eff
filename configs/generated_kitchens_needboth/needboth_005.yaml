name: needboth_005
grid: |
  XXXXXDXPX
  XXXXO   X
  XXX X1X X
  XS  X   X
  XXX X   X
  P 2 XX  X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (two_pots)): fluency 0.00%'
