name: ml_train_b_034
grid: |
  XXXXXXXX
  XX    1X
  XX D  2X
  XP  X  X
  XXXX   X
  XXXXSXOX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76002, 8x6): fluency 50.00%'
