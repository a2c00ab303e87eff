name: monta_11
grid: |
  XXXXXPX
  XX X  D
  X   T X
  X O   X
  X2   1X
  XXSXXXX
orders:
- [onion, onion, onion]
- [onion, tomato, tomato]
notes: MonTA benchmark layout 11. Small room with onion and tomato pillars in the middle; the pot and dishes sit in a 1-wide column on the right.
