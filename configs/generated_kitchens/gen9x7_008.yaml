name: gen9x7_008
grid: |
  XXXXXXXSX
  XXXX    P
  XXXXXO XX
  XXXPX   X
  XXD  1X2X
  XXXXX  XX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 21.43%'
