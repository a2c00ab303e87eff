name: gen7x7_013
grid: |
  XXXXXOX
  XXX   X
  XXXXX X
  D  1  X
  XX PX2X
  XS X  X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 14.29%'
