name: monta_02
grid: |
  XXXXXXXXX
  XS XX   X
  X       X
  D   2 X X
  X       X
  X   X X P
  XT X   1X
  XXXXXOXXX
orders:
- [onion, onion, tomato]
notes: MonTA benchmark layout 2. Open room with scattered pillars; the dish, tomato and pot openings are one cell wide, so both agents queue at the same doorways.
