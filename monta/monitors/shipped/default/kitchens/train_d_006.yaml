name: train_d_006
grid: |
  XXXXXXX
  X 1 2OX
  XP X  X
  X X  XX
  D     X
  XXXXSXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 40004, 7x6): fluency 40.00%'
