name: modes_mid_006
grid: |
  XPXXXXXXX
  X 2X  X X
  X    X  X
  D1S    XX
  X  X XX O
  X       X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28902, 9x7): fluency 48.15%'
