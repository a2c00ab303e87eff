name: train_b_002
grid: |
  XXXXXXXX
  XXXX   X
  XXXX  2X
  XXXX1X X
  XXX   PX
  XXXSDOXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 45.45%'
