name: needboth_010
grid: |
  XDOXXXXXX
  X   XXXXX
  X   XXXXX
  X 1 X   X
  X  XX2 SX
  XX XP  XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (handover)): fluency 0.00%'
