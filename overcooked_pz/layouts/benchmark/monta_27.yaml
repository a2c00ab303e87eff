name: monta_27
grid: |
  XXSXXXXXX
  XX    2XX
  XXXXX X X
  X X   X D
  X 1 X   X
  XXXXXXOPX
orders:
- [onion, onion, onion]
notes: 'MonTA benchmark layout 27. A 1-wide snake from the serving corner to the pot and dishes at the bottom right: tight, two greedy agents get stuck.'
