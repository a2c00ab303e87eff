name: pa_train_c_017
grid: |
  XDXPXXXX
  X 12   X
  X X  X O
  X     XX
  X XXXXXX
  S  XXXXX
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 44.44%'
