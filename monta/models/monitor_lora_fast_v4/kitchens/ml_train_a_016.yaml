name: ml_train_a_016
grid: |
  XXXXXXXXX
  D    1X X
  X X XP  X
  P       X
  X  X  XOX
  X XXX 2SX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 45.83%'
