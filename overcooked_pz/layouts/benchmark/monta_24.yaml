name: monta_24
grid: |
  XXXPXXXX
  XXX    S
  XX X X X
  X     OX
  X X X  D
  X1  2X X
  XXXTXXXX
orders:
- [onion, tomato]
notes: MonTA benchmark layout 24. Maze of 1-wide corridors around pillars; onions, dishes and serving cluster on the right where all routes meet.
