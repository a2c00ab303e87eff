name: ceiling_low_005
grid: |
  XXXXXXXXX
  XXXXXXXXX
  XXXOP  XX
  XXD  1SXX
  XXX X X X
  XXXX2   X
  XXXXXXXPX
orders:
- [onion, onion, onion]
notes: 'generated (seed 2811, 9x7): fluency 33.33%'
