name: needboth_002
grid: |
  XXXXXXXXX
  XX  XXXXX
  XXX SO1 X
  X   X   X
  XP  XX  X
  XXX2X   X
  XXXXXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (handover)): fluency 0.00%'
