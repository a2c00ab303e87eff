name: gen9x7_004
grid: |
  XXDXXXXXX
  X   XXXXX
  XX XX  2X
  X  1  XXX
  S X O  XX
  XXXPXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 25.00%'
