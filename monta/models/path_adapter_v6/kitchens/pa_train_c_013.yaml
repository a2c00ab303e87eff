name: pa_train_c_013
grid: |
  XOXXXXXX
  X  X   X
  X2X D XX
  X      X
  X S X XX
  X X X1 X
  XPXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 33.33%'
