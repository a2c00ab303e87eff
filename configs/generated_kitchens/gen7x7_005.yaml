name: gen7x7_005
grid: |
  XXXXXXX
  XXXXXXX
  XP  2XX
  XXO   X
  X1  XXX
  XX  DXX
  XXXSXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 36.36%'
