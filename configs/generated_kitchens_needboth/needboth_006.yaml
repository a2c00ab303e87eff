name: needboth_006
grid: |
  XDXXXXXXX
  P   X X X
  O1X X X X
  XXX X   X
  XX  X2X X
  XXXXS   X
  XXXXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (two_pots)): fluency 0.00%'
