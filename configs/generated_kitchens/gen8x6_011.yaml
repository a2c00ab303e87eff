name: gen8x6_011
grid: |
  XXXXXXXX
  XX  X  X
  X  S X X
  XX     D
  X 2X O1X
  XPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 1, 8x6): fluency 35.29%'
