name: ml_train_a_023
grid: |
  XXXXXXXXX
  XXP X2 SX
  XX      D
  XXXO XX X
  X  1  XXX
  XXXXXXXXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 43.75%'
