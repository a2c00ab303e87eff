name: monta_18
grid: |
  XDXXSX
  X    P
  X1 X T
  X X 2X
  XXX  X
  XXXXXX
orders:
- [tomato, tomato, tomato]
notes: MonTA benchmark layout 18. Small kitchen with a 1-wide top aisle to the pot and tomatoes; the pockets below are dead ends the agents must back out of.
