name: monta_27
grid: |
  XXXXXXXXX
  XX  2   X
  X  X XXXX
  XXS1    X
  XD  X O X
  XXXXXXXPX
orders:
- [onion, onion, onion]
notes: 'MonTA benchmark layout 27. Two 1-wide corridors joined by a single doorway, the pot at the end of a dead-end stub: an agent that has just added an onion is shut in there by its partner bringing the next one, so two greedy agents get stuck.'
