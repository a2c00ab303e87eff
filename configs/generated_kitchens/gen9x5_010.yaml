name: gen9x5_010
grid: |
  XXXXXXXPX
  XXX X   X
  XXX   2SX
  XXX1X OXX
  XXXXXDXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2, 9x5): fluency 40.00%'
