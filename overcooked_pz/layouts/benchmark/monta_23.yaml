name: monta_23
grid: |
  XPXXXXXXX
  O   1   X
  X X   X S
  X  X DX2T
  X  X  XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
- [onion, tomato, tomato]
notes: MonTA benchmark layout 23. A long 1-wide top corridor with dead-end spurs down to the dishes and the tomato/serving corner; both agents share every route.
