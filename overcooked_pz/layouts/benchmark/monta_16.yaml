name: monta_16
grid: |
  XXXOTXX
  XXP   X
  XXXX  D
  X 2 X S
  X     X
  X   1 X
  XXXXXPX
orders:
- [onion, onion, onion]
- [onion, tomato, tomato]
notes: MonTA benchmark layout 16. Open lower room with a single-file upper-right arm leading to the dishes, serving and the second pot.
