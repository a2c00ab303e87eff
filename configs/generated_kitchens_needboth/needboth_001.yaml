name: needboth_001
grid: |
  XXXXXOXXX
  X   X1  X
  X   SX  X
  X2 PXXX D
  XX  XXXXX
  X   XXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (handover)): fluency 0.00%'
