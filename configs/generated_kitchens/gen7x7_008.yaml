name: gen7x7_008
grid: |
  XDXXXXX
  X XP 2X
  X    XX
  XX X  S
  X1X   X
  X    OX
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 33.33%'
