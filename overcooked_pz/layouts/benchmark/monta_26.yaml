name: monta_26
grid: |
  XXXXXSTX
  O   X  P
  X X    X
  D  X1X X
  XX  X 2X
  XXXXXXXX
orders:
- [onion, onion, onion]
- [onion, tomato, tomato]
notes: MonTA benchmark layout 26. A 1-wide ring with spurs; all but three cells are bottlenecks and the pot is at the far end of the top-right arm.
