name: train_b_003
grid: |
  XXXXXXXX
  X21   SX
  XP X XXX
  XX XDXXX
  XO XXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 11.11%'
