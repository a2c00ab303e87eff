name: pa_train_c_010
grid: |
  XXXXXXXX
  XX 1XXXX
  X  2   X
  X OXP XX
  X   XS X
  X      D
  XXXXXXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 45.00%'
