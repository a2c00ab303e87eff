name: ml_train_d_025
grid: |
  XXXXSXX
  X X   O
  X  X  X
  XP 2X D
  X  1  X
  XXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76004, 7x6): fluency 31.25%'
