name: ml_train_a_048
grid: |
  XXXXXXXXX
  XXXXX  XX
  XXS X  XX
  XXO X X2X
  XD      X
  XP X 1X X
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 38.89%'
