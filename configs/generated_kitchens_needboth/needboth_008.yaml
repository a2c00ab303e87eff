name: needboth_008
grid: |
  XXXXXXXXX
  X XXXXXXX
  X XXXXS X
  X OXXXX1X
  X2 XXXP X
  XX  X   X
  XXXDXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2801, 9x7, needs both players (handover)): fluency 0.00%'
