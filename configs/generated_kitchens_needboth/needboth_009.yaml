name: needboth_009
grid: |
  XXXXXXXXX
  XXS XXX X
  XX 2X   X
  X X XX XX
  X   XX OX
  D X PX1XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (split)): fluency 0.00%'
