name: monta_25
grid: |
  XXXXXXXXX
  XX X 1X X
  X2  X X S
  X XX    X
  X    X XX
  XODPXXXXX
orders:
- [onion, onion, onion]
notes: MonTA benchmark layout 25. Winding 1-wide corridor; pot, dishes and onions sit side by side in a dead-end pocket at the bottom left, far from serving.
