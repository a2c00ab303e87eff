name: gen9x7_013
grid: |
  XXXXXXXXX
  X 1X XXXX
  XX   2OXX
  X  XXDXXX
  X XXXXXXX
  P  SXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 16.67%'
