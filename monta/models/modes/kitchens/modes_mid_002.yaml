name: modes_mid_002
grid: |
  XXXXXPXXX
  X     P2X
  X  X X  X
  D 1 X  SX
  O     X X
  X XX    X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28902, 9x7): fluency 44.44%'
