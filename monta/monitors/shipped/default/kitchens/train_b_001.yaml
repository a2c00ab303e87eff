name: train_b_001
grid: |
  XXXXXXXX
  XXX    X
  X   2X X
  X XXO 1X
  S  X  XX
  XXDXXPXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 18.75%'
