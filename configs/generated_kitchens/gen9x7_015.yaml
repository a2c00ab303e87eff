name: gen9x7_015
grid: |
  XXXXXXXXX
  X     P X
  X X S X1X
  X XXX   X
  XDXXXOX X
  XXXXXX 2X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 3, 9x7): fluency 17.65%'
