name: ml_train_c_019
grid: |
  XXXXXXXXXX
  X XX X1XXX
  X     2 XX
  XX X XX  X
  X  D   OXX
  S X  X XXX
  XXXXXXPXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76003, 10x7): fluency 21.74%'
