name: pa_train_c_034
grid: |
  XXXXXXXX
  X  1X XX
  XX     X
  XX  X XX
  X XX   P
  S 2  X O
  XDXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 38.10%'
