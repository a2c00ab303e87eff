name: ml_train_a_021
grid: |
  XXXXXXOXX
  XX XXP XX
  XX X X  X
  X    D XX
  XS X 1 XX
  X2  X XXX
  XXXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 36.84%'
