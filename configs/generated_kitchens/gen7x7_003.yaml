name: gen7x7_003
grid: |
  XXXSXXX
  X    XX
  XXX2XXX
  X1X XXX
  X    XX
  XP X  O
  XXXXDXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 5, 7x7): fluency 28.57%'
