name: monta_08
grid: |
  XXXSXXXX
  X    2XX
  X  X  XX
  X    XXX
  P   X TX
  X1    DX
  XXXPOXXX
orders:
- [onion, tomato]
notes: MonTA benchmark layout 8. Room around a pillar; the dish/tomato corner at the bottom right is a 1-wide strip both agents must enter to finish an order.
