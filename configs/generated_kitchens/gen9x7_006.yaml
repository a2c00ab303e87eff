name: gen9x7_006
grid: |
  XDXXSXXXX
  X  1  XXX
  XXP   XXX
  X   X  XX
  X X XXXXX
  XX2 OXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 29.41%'
