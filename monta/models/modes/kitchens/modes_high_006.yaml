name: modes_high_006
grid: |
  XXXXXXXX
  X  S X X
  XX  2  X
  XP1  X D
  X      X
  XXXOXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 28903, 8x6): fluency 63.16%'
