name: pa_train_c_048
grid: |
  XXXXXSXX
  X     XX
  XX XXPXX
  X   X XX
  X 1 2  X
  D XX XXX
  XXXXOXXX
orders:
- [onion, onion, onion]
notes: 'generated (seed 71003, 8x7): fluency 33.33%'
