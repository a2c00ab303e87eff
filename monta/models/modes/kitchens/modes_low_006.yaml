name: modes_low_006
grid: |
  XXXXXXXXX
  XXXXXXXXX
  X X XOXXX
  X D1X XXX
  X     XXX
  P   X2SXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 35.71%'
