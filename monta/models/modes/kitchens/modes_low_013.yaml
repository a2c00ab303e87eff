name: modes_low_013
grid: |
  XXXXXXXXX
  XX2X X XX
  XX X  1 X
  XX   X XX
  X  XO  PX
  XX DXSXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28901, 9x7): fluency 29.41%'
