name: needboth_011
grid: |
  XXXXXXXDX
  XX  X X O
  XXX X   X
  XX  X  1X
  X   X X P
  XSX2X   X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (split)): fluency 0.00%'
