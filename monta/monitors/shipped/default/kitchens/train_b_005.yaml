name: train_b_005
grid: |
  XXXPXXXX
  X   X  X
  O X  1 X
  XS  X XX
  X  P2  D
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40002, 8x6): fluency 27.78%'
