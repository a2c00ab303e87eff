name: monta_21
grid: |
  XDXXXX
  S  P T
  X    O
  X XX2X
  X1 X X
  XXXXXX
orders:
- [onion, onion, onion]
- [onion, tomato, tomato]
notes: MonTA benchmark layout 21. Small kitchen with a short 2-wide top aisle and 1-wide dead-end columns below; the pot and dispensers share one aisle.
