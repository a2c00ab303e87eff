name: ml_train_a_030
grid: |
  XXXXXXXXX
  XXXXXX XX
  XXX XX1 X
  XPX  XX X
  X 2 X S X
  X X     O
  XXXXXXXDX
orders:
- [onion, onion, onion]
notes: 'generated (seed 76001, 9x7): fluency 27.78%'
