name: needboth_012
grid: |
  XXXXXXXXX
  S1 OX   X
  X   X D X
  XX PX   X
  X   X X2X
  X   X   X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (split)): fluency 0.00%'
