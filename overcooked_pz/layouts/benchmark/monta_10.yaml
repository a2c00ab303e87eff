name: monta_10
grid: |
  XPPXOX
  X  X X
  X    X
  X1 X X
  X  2DX
  XXSXXX
orders:
- [onion, onion, onion]
notes: MonTA benchmark layout 10. Small room split by pillars; the onion nook and the dish corner hang off single cells next to the two pots.
