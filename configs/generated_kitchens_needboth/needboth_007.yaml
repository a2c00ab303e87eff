name: needboth_007
grid: |
  XXSXXXXXX
  P 2XX  XX
  X   X   X
  X   X  XX
  XXXXX  1X
  XXXXO   X
  XXXXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (handover)): fluency 0.00%'
