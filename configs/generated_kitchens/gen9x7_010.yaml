name: gen9x7_010
grid: |
  XXXXXXXXX
  XXXXXOXXX
  XX  X  PX
  XXX1X XXX
  X   2 XXX
  XD X SXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 30.77%'
