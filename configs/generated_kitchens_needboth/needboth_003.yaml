name: needboth_003
grid: |
  XXSXXXXXX
  XX  XXD X
  X 2 X   O
  P   X  1X
  X   X   X
  X  XX   X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (handover)): fluency 0.00%'
